"""What tests of validate's run and case modules share: a composed config as plain data."""

from __future__ import annotations

from hydra import compose, initialize_config_module
from omegaconf import OmegaConf

from validate import schema


def composed(*overrides: str) -> dict:
    """The app's config with ``overrides``, resolved, as plain containers, without ``hydra``."""
    schema.register()
    with initialize_config_module("validate.conf", version_base="1.3"):
        cfg = compose("config", overrides=list(overrides))
    plain = OmegaConf.to_container(cfg, resolve=True)
    plain.pop("hydra", None)
    return plain


#: A small case: a quarter car on an ISO road, three speeds x two seeds.
SMALL = (
    "vehicle=quarter_car",
    "road=iso8608",
    "road.iso_class=B",
    "scenario.approach_m=5",
    "scenario.run_m=20",
    "tracking=off",
    "+case.name=small",
    "+case.speeds_kmh=[40,60,80]",
    "+case.seeds=[1,2]",
)
