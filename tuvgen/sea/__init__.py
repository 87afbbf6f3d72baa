"""Sea conditions as data: a depth-varying current, slow gusts of it, an irregular sea (JONSWAP) or a regular
swell, and the ship's heave at the tow point through its response amplitude operator (RAO)."""
from tuvgen.sea.conditions import Conditions, SeaState, load_conditions_file, load_sea_state
from tuvgen.sea.current import Current, fit_current
from tuvgen.sea.gusts import Gusts
from tuvgen.sea.waves import Heave, jonswap, realise_sea, regular_heave

__all__ = ["Conditions", "SeaState", "load_conditions_file", "load_sea_state", "Current", "fit_current", "Gusts", "Heave", "jonswap", "realise_sea",
           "regular_heave"]
