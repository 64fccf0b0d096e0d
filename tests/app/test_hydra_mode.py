"""Hydra's mode is known without a second composition of the config (validate/hydra_mode.py)."""

from __future__ import annotations

from pathlib import Path

import pytest
from hydra._internal.hydra import Hydra
from hydra._internal.utils import create_config_search_path
from hydra.core.config_search_path import SearchPathQuery
from hydra.core.global_hydra import GlobalHydra
from hydra.types import RunMode

import validate
from validate import hydra_mode, schema

CONF = Path(validate.__file__).parent / "conf"
CASES = sorted(p.stem for p in (CONF / "case").glob("*.yaml"))


@pytest.fixture
def hydra_app():
    """Hydra as ``python -m validate`` makes it, with Hydra's own ``get_mode``."""
    schema.register()
    hydra_mode.install()
    GlobalHydra.instance().clear()
    app = Hydra.create_main_hydra2(
        task_name="validate", config_search_path=create_config_search_path("pkg://validate/conf")
    )
    yield app
    GlobalHydra.instance().clear()


def hydras_own(app, overrides):
    return hydra_mode._original(app, "config", list(overrides))


def test_installed_in_place_of_hydras_get_mode():
    assert hydra_mode.install()
    assert Hydra.get_mode is hydra_mode.quick_get_mode
    assert hydra_mode._original is not None


@pytest.mark.parametrize("overrides", [[], *([f"+case={c}"] for c in CASES)])
def test_no_config_of_ours_sets_the_mode(hydra_app, overrides):
    """The defaults and every case (the configs that can write the ``hydra`` node): Hydra's
    own composition finds no ``hydra.mode``, which is what the quick answer assumes."""
    assert CASES  # the cases were found
    assert hydras_own(hydra_app, overrides) is None
    assert hydra_mode.quick_get_mode(hydra_app, "config", overrides) is None


@pytest.mark.parametrize(
    ("overrides", "mode"),
    [
        (["hydra.mode=MULTIRUN"], RunMode.MULTIRUN),
        (["speed_kmh=50", "+hydra.mode=RUN"], RunMode.RUN),
        (["hydra/launcher=basic"], None),
    ],
)
def test_an_override_of_hydra_is_left_to_hydra(hydra_app, overrides, mode, monkeypatch):
    calls = []
    original = hydra_mode._original

    def counted(self, config_name, ov):
        calls.append(ov)
        return original(self, config_name, ov)

    monkeypatch.setattr(hydra_mode, "_original", counted)
    assert hydra_mode.quick_get_mode(hydra_app, "config", overrides) == mode
    assert calls == [overrides]


def test_a_config_dir_of_the_users_is_left_to_hydra(tmp_path):
    """``--config-dir``: a case of the user's may set the mode; Hydra's own answer."""
    (tmp_path / "case").mkdir()
    (tmp_path / "case" / "mine.yaml").write_text("# @package _global_\nhydra:\n  mode: MULTIRUN\n")
    schema.register()
    hydra_mode.install()
    GlobalHydra.instance().clear()
    search_path = create_config_search_path("pkg://validate/conf")
    search_path.prepend(  # as Hydra's --config-dir does (hydra/_internal/utils.py)
        provider="command-line", path=f"file://{tmp_path}", anchor=SearchPathQuery("schema")
    )
    app = Hydra.create_main_hydra2(task_name="validate", config_search_path=search_path)
    try:
        assert hydra_mode.quick_get_mode(app, "config", ["+case=mine"]) == RunMode.MULTIRUN
    finally:
        GlobalHydra.instance().clear()


@pytest.mark.parametrize(
    ("override", "touches"),
    [
        ("hydra.mode=MULTIRUN", True),
        ("++hydra.job.chdir=true", True),
        ("~hydra.callbacks.preflight", True),
        ("hydra/launcher=joblib", True),
        ("hydra=x", True),
        ("speed_kmh=50", False),
        ("+case=tno", False),
        ("vehicle.hydraulic=1", False),
        ("hydrant=1", False),
    ],
)
def test_which_overrides_touch_hydra(override, touches):
    assert hydra_mode.touches_hydra(override) is touches
