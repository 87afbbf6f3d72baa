"""LQ state feedback (chapter 3): v = -K (x - x*)."""
from tuvgen.loop.controllers.registry import LQ, Controller, register
from tuvgen.loop.observers import StateMeasurement

register(Controller("lq-state", "LQ state feedback", StateMeasurement(), LQ()))
