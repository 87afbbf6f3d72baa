import pytest

from tuvgen.studies.published import published


@pytest.fixture(scope="session")
def calibration():
    """Published C2 values of Minowa (2018), as printed, from tuvgen/data/published.json (each with its
    table or chapter under "sources")."""
    return published()
