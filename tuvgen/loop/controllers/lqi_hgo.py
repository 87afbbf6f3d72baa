"""Controller A (chapter 7): LQI with the high-gain observer."""
from tuvgen.loop.controllers.registry import LQI, Controller, register
from tuvgen.loop.observers import HighGainObserver

register(Controller("lqi-hgo", "controller A: LQI with the high-gain observer", HighGainObserver(), LQI()))
