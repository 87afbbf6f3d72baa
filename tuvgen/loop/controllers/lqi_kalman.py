"""Controller B (chapter 7): LQI with the Kalman filter."""
from tuvgen.loop.controllers.registry import LQI, Controller, register
from tuvgen.loop.observers import KalmanObserver

register(Controller("lqi-kalman", "controller B: LQI with the Kalman filter", KalmanObserver(), LQI()))
