"""Shared fixtures: certifications are expensive, so each is computed once per session."""
from pathlib import Path

import pytest

DESIGNS = Path(__file__).parent / "designs"


@pytest.fixture(scope="session")
def small_loop_design():
    from relcheck.io.loader import load_design
    return load_design(str(DESIGNS / "small_loop.toml"))


@pytest.fixture(scope="session")
def small_loop_cert(small_loop_design):
    from relcheck.pipeline.certify import certify
    return certify(small_loop_design, tightest=False)


@pytest.fixture(scope="session")
def paper_cert():
    """The embedded paper design, certified once (about a minute)."""
    from relcheck.pipeline.certify import certify
    from relcheck.io.loader import load_design
    return certify(load_design(), tightest=True)
