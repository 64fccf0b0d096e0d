"""Structured config schemas (registered in Hydra's ConfigStore) and the checks of a config.

The schemas type the keys at composition (``speed_kmh=abc`` is refused before anything runs);
:func:`check_config` refuses what composition lets through and checks the resolved values
(:func:`check_ranges`), each refusal one line naming the key, the value and the allowed range.
Submodules: ``schemas`` (the dataclasses), ``composition`` (undeclared keys, instantiation
keys, environment interpolations, tracking URI, command line), ``ranges`` (physical ranges,
road keys), ``limits`` (memory and time), ``files`` (input files).
"""

from validate.schema.composition import UNTYPED_KEYS, check_command_line, check_config
from validate.schema.limits import estimate_memory, estimate_steps
from validate.schema.ranges import allowed_range, check_ranges
from validate.schema.schemas import (
    GatesConfig,
    GirderBridgeConfig,
    RootConfig,
    ScenarioConfig,
    SimpleBeamConfig,
    SolverConfig,
    register,
)

__all__ = [
    "UNTYPED_KEYS",
    "GatesConfig",
    "GirderBridgeConfig",
    "RootConfig",
    "ScenarioConfig",
    "SimpleBeamConfig",
    "SolverConfig",
    "allowed_range",
    "check_command_line",
    "check_config",
    "check_ranges",
    "estimate_memory",
    "estimate_steps",
    "register",
]
