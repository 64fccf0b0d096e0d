"""config_resolved.yaml written a key at a time (validate.run.config_yaml) is the text of
``yaml.safe_dump(to_plain(cfg), sort_keys=False)``, byte for byte, cached or not."""

from __future__ import annotations

import copy

import pytest
import yaml
from hydra import compose, initialize_config_module
from omegaconf import OmegaConf

from validate import schema
from validate.config_tools import to_plain
from validate.run import config_yaml


def _reference(cfg) -> str:
    return yaml.safe_dump(to_plain(cfg), sort_keys=False)


@pytest.fixture(scope="module")
def composed():
    schema.register()
    with initialize_config_module("validate.conf", version_base="1.3"):
        cfg = compose("config", overrides=["+case=parametric", "tracking=off"])
    return cfg


def test_composed_config_same_text(composed):
    plain = to_plain(composed)
    assert config_yaml(plain) == _reference(plain)
    assert config_yaml(plain) == _reference(plain)  # the second time from the kept texts
    assert config_yaml(composed) == _reference(composed)  # an OmegaConf config, whole


def test_changed_values_are_not_taken_from_the_kept_texts(composed):
    plain = to_plain(composed)
    config_yaml(plain)
    other = copy.deepcopy(plain)
    other["speed_kmh"] = 61.0
    other["road"]["seed"] = 7
    other["case"]["seeds"] = [1, 2]
    assert config_yaml(other) == _reference(other)
    assert config_yaml(other) != config_yaml(plain)


@pytest.mark.parametrize(
    "cfg",
    [
        {},
        {"hydra": {"run": 1}},
        {"a": 1, "b": 1.0, "c": True, "d": None, "e": [1, (2, 3)], "f": {"x": {}, "y": []}},
        {"g": "multi\nline", "h": float("nan"), "i": "  lead", "j": {1: 2}, "k": "", "l": "yes"},
        {"m": [[{"a": [1]}]], "n": float("inf"), "o": -0.0, "p": "x" * 200 + " y" * 50},
        {"shared": [1, 2], "again": {"deep": {"er": [None, "~"]}}},
    ],
)
def test_odd_values_same_text(cfg):
    assert config_yaml(cfg) == _reference(cfg)
    assert config_yaml(cfg) == _reference(cfg)


def test_int_float_bool_told_apart():
    texts = {config_yaml({"v": value}) for value in (1, 1.0, True)}
    assert len(texts) == 3


def test_omegaconf_values_inside_a_dict():
    node = OmegaConf.create({"a": 1, "b": "${a}"})
    cfg = {"node": node, "x": 2}
    assert config_yaml(cfg) == _reference(cfg)
