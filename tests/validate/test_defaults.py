"""Defaults written once: the app's solver, scenario and speed defaults live in the YAML of
``conf/``; the schema dataclasses only type them; vbisim's own library defaults (``Scenario``,
``vbisim.solve.timestep``) agree with the YAML where a notebook user and a command-line user
must get the same crossing."""

import dataclasses
from pathlib import Path

import pytest
import yaml
from hydra import compose, initialize_config_module
from hydra.core.global_hydra import GlobalHydra
from omegaconf import MISSING

from validate import schema
from validate.config_tools import to_plain
from vbisim.solve import Scenario
from vbisim.solve.timestep import AUTO_BRIDGE_CUTOFF_HZ, STEPS_PER_PERIOD

CONF = Path(schema.__file__).resolve().parents[1] / "conf"


def group_yaml(path: str) -> dict:
    data = yaml.safe_load((CONF / path).read_text(encoding="utf-8"))
    data.pop("defaults", None)
    return data


@pytest.fixture(scope="module")
def composed():
    schema.register()
    GlobalHydra.instance().clear()
    with initialize_config_module("validate.conf", version_base="1.3"):
        cfg = compose(config_name="config", overrides=["tracking=off"])
    GlobalHydra.instance().clear()
    return to_plain(cfg)


@pytest.mark.parametrize(
    ("node", "path"),
    [
        (schema.SolverConfig, "solver/newmark.yaml"),
        (schema.ScenarioConfig, "scenario/default.yaml"),
    ],
)
def test_the_schema_types_the_yaml_values_and_restates_none(node, path):
    values = group_yaml(path)
    fields = {f.name: f for f in dataclasses.fields(node)}
    assert set(values) == set(fields), "the YAML and the schema list different keys"
    restated = [n for n, f in fields.items() if f.default is not MISSING]
    assert restated == [], f"{node.__name__} restates the YAML's default of {restated}"


def test_speed_is_written_once():
    speed = next(f for f in dataclasses.fields(schema.RootConfig) if f.name == "speed_kmh")
    assert speed.default is MISSING
    assert group_yaml("config.yaml")["speed_kmh"] > 0


def test_composition_takes_the_yaml_values(composed):
    assert composed["solver"] == group_yaml("solver/newmark.yaml")
    assert composed["scenario"] == group_yaml("scenario/default.yaml")
    assert composed["speed_kmh"] == group_yaml("config.yaml")["speed_kmh"]


def test_the_library_defaults_agree_with_the_app():
    library = {f.name: f.default for f in dataclasses.fields(Scenario)}
    scenario = group_yaml("scenario/default.yaml")
    solver = group_yaml("solver/newmark.yaml")
    for key in ("approach_m", "run_m", "exit_m", "lateral_offset_m", "initial_state"):
        assert library[key] == scenario[key], f"Scenario.{key} != scenario.{key}"
    for key in ("beta", "gamma"):
        assert library[key] == solver[key], f"Scenario.{key} != solver.{key}"
    assert solver["min_steps_per_period"] == STEPS_PER_PERIOD
    assert solver["auto_bridge_cutoff_hz"] == AUTO_BRIDGE_CUTOFF_HZ
