"""Shared fixtures: the project's preset data (conf/ options as plain dicts)."""

import pytest

from validate.presets import load_preset


@pytest.fixture(scope="session")
def tno_params():
    return load_preset("vehicle", "tno_7dof")


@pytest.fixture(scope="session")
def dump_params():
    return load_preset("vehicle", "dump_8dof")


@pytest.fixture(scope="session")
def preset():
    """``preset(group, name)``: a conf/ group option as a plain dict."""
    return load_preset
