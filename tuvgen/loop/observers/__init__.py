"""What the controller knows of the plant: the measured state, the high-gain observer, the Kalman filter.

Every observer produces the n = 1 controller model's state estimate x_hat (4,) from which the
feedback law computes its input; observers with states integrate them in the loop.
"""
from tuvgen.loop.observers.base import LoopContext, Observer
from tuvgen.loop.observers.hgo import HighGainObserver
from tuvgen.loop.observers.kalman import KalmanObserver
from tuvgen.loop.observers.state import StateMeasurement

__all__ = ["Observer", "LoopContext", "StateMeasurement", "HighGainObserver", "KalmanObserver"]
