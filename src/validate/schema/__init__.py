"""Structured config schemas (registered in Hydra's ConfigStore) and physical range checks.

Types are enforced by the schemas at composition (``speed_kmh=abc`` is refused before anything
runs); :func:`check_config` then refuses what composition lets through (keys added with
``+key=``, instantiation keys, environment interpolations) and calls :func:`check_ranges`,
which checks the resolved values: physical ranges (:data:`RULES`), NaN/Inf anywhere, the keys
a road type takes, and the limits that protect memory and time (:func:`check_limits`). Every
check reports one line naming the key, the value and the allowed range
(:mod:`validate.errors`). The app runs :func:`check_config` from a Hydra callback before the
run directory exists (:mod:`validate.callbacks`).

Each config group option names its schema in its defaults list, e.g. ``vehicle/tno_7dof.yaml``
starts with ``defaults: [truck_schema, _self_]``.

Modules: :mod:`~validate.schema.schemas` (the dataclasses and :func:`register`),
:mod:`~validate.schema.ranges` (physical ranges, road keys), :mod:`~validate.schema.composition`
(undeclared and instantiation keys, environment interpolations, tracking URI, command line),
:mod:`~validate.schema.limits` (memory and time), :mod:`~validate.schema.files` (input files).
Import from the package.
"""

from validate.schema.composition import (
    CASE_KEYS,
    ENV_FREE,
    INSTANTIATION_KEYS,
    TRACKING_KEYS,
    UNTYPED_KEYS,
    check_command_line,
    check_config,
    check_known_keys,
    check_tracking_uri,
)
from validate.schema.files import MAX_TEXT_FILE_BYTES, check_files, check_text_file
from validate.schema.limits import (
    MAX_RESULT_BYTES,
    MAX_STEPS,
    check_limits,
    estimate_memory,
    estimate_steps,
)
from validate.schema.ranges import (
    CHOICES,
    RULES,
    Rule,
    allowed_range,
    check_ranges,
    check_road_keys,
)
from validate.schema.schemas import (
    GatesConfig,
    GirderBridgeConfig,
    MovingForceConfig,
    OutputConfig,
    QuarterCarConfig,
    RigidBridgeConfig,
    RoadConfig,
    RootConfig,
    ScenarioConfig,
    SimpleBeamConfig,
    SolverConfig,
    SprungMassConfig,
    TruckConfig,
    register,
)

__all__ = [
    "CASE_KEYS",
    "CHOICES",
    "ENV_FREE",
    "INSTANTIATION_KEYS",
    "MAX_RESULT_BYTES",
    "MAX_STEPS",
    "MAX_TEXT_FILE_BYTES",
    "RULES",
    "TRACKING_KEYS",
    "UNTYPED_KEYS",
    "GatesConfig",
    "GirderBridgeConfig",
    "MovingForceConfig",
    "OutputConfig",
    "QuarterCarConfig",
    "RigidBridgeConfig",
    "RoadConfig",
    "RootConfig",
    "Rule",
    "ScenarioConfig",
    "SimpleBeamConfig",
    "SolverConfig",
    "SprungMassConfig",
    "TruckConfig",
    "allowed_range",
    "check_command_line",
    "check_config",
    "check_files",
    "check_known_keys",
    "check_limits",
    "check_ranges",
    "check_road_keys",
    "check_text_file",
    "check_tracking_uri",
    "estimate_memory",
    "estimate_steps",
    "register",
]
