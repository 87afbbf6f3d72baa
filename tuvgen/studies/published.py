"""The dissertation's published values (tuvgen/data/published.json, each entry with its source)."""
from __future__ import annotations

import json
from functools import lru_cache
from importlib import resources


@lru_cache(maxsize=None)
def published() -> dict:
    """Published C2 values of Minowa (2018) as printed; ``published()["sources"][key]`` names the table."""
    with resources.files("tuvgen.data").joinpath("published.json").open("rb") as fh:
        return json.load(fh)
