"""Structured config schemas (registered in Hydra's ConfigStore) and physical range checks.

Types are enforced by the schemas at composition (``speed_kmh=abc`` is refused before anything
runs); :func:`check_config` then refuses what composition lets through (keys added with
``+key=``, instantiation keys, environment interpolations) and calls :func:`check_ranges`,
which checks the resolved values: physical ranges, NaN/Inf anywhere, the keys a road type
takes, and the limits that protect memory and time. Every check reports one line naming the
key, the value and the allowed range (:mod:`validate.errors`). The app runs
:func:`check_config` from a Hydra callback before the run directory exists
(:mod:`validate.preflight`); :func:`check_command_line` before Hydra composes.

Modules: :mod:`~validate.schema.schemas` (the dataclasses and :func:`register`),
:mod:`~validate.schema.ranges` (physical ranges, road keys), :mod:`~validate.schema.composition`
(undeclared and instantiation keys, environment interpolations, tracking URI, command line),
:mod:`~validate.schema.limits` (memory and time), :mod:`~validate.schema.files` (input files).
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
