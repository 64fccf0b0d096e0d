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
