"""LQ output feedback with the high-gain observer (chapter 3)."""
from tuvgen.loop.controllers.registry import LQ, Controller, register
from tuvgen.loop.observers import HighGainObserver

register(Controller("lq-hgo", "LQ with the high-gain observer", HighGainObserver(), LQ()))
