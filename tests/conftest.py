import json
from pathlib import Path

import pytest

SHARED = Path(__file__).resolve().parent.parent.parent / "shared"


@pytest.fixture(scope="session")
def calibration():
    """Published C2 values (Minowa 2018) from ../shared/spec/calibration.json."""
    path = SHARED / "spec" / "calibration.json"
    if not path.is_file():
        pytest.fail(f"{path} not found: the shared/ folder must sit beside the repository")
    return json.loads(path.read_text())
