"""Structured config schemas (registered in Hydra's ConfigStore) and physical range checks.

Types are enforced by the schemas at composition (``speed_kmh=abc`` is refused before anything
runs); physical ranges by :func:`check_ranges`, which walks the composed config against
:data:`RULES`. Both report one line naming the key, the value and the allowed range
(:mod:`validate.errors`).

Each config group option names its schema in its defaults list, e.g. ``vehicle/tno_7dof.yaml``
starts with ``defaults: [truck_schema, _self_]``.
"""

from __future__ import annotations

import fnmatch
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from hydra.core.config_store import ConfigStore
from omegaconf import MISSING

from validate.errors import ConfigError

# --------------------------------------------------------------------------------- schemas


@dataclass
class TruckConfig:
    """The paper's trucks (Table 2); see ``vbisim.vehicle.presets.truck``."""

    model: str = "truck"
    name: str = MISSING
    rear_axle: str = "single"
    mass_kg: dict[str, float] = MISSING
    geometry_m: dict[str, float] = MISSING
    suspension_stiffness_N_m: dict[str, float] = MISSING
    suspension_damping_Ns_m: dict[str, float] = MISSING
    tyre_stiffness_N_m: dict[str, float] = MISSING
    tyre_damping_Ns_m: dict[str, float] = field(default_factory=dict)


@dataclass
class QuarterCarConfig:
    model: str = "quarter_car"
    name: str = "quarter_car"
    body_mass_kg: float = MISSING
    wheel_mass_kg: float = MISSING
    suspension_stiffness_N_m: float = MISSING
    suspension_damping_Ns_m: float = 0.0
    tyre_stiffness_N_m: float = MISSING
    tyre_damping_Ns_m: float = 0.0


@dataclass
class SprungMassConfig:
    model: str = "sprung_mass"
    name: str = "sprung_mass"
    mass_kg: float = MISSING
    stiffness_N_m: float = MISSING
    damping_Ns_m: float = 0.0


@dataclass
class MovingForceConfig:
    model: str = "moving_force"
    name: str = "moving_force"
    force_N: float = MISSING


@dataclass
class RoadConfig:
    """Any road source of ``vbisim.road.make_profile``; unused keys stay ``None``.

    One schema serves every road type (the dispatcher refuses keys a type does not take), so
    that a user can switch ``road=...`` and override any key from the command line.
    """

    type: str = MISSING
    name: str | None = None
    dx_m: float | None = None
    description: str | None = None
    # sine
    amplitude_m: float | None = None
    wavelength_m: float | None = None
    phase_right_rad: float | None = None
    phase_left_rad: float | None = None
    # ramp / step / bump
    height_m: float | None = None
    start_m: float | None = None
    end_m: float | None = None
    position_m: float | None = None
    rise_m: float | None = None
    length_m: float | None = None
    sides: str | None = None
    # iso8608
    gd_n0_m3: float | None = None
    iso_class: str | None = None
    seed: int | None = None
    waviness: float | None = None
    n_min: float | None = None
    n_max: float | None = None
    coherence: Any = None
    track_width_m: float | None = None
    period_m: float | None = None
    # file
    path: str | None = None
    format: str | None = None
    offset_m: float | None = None
    left_channel: str | None = None
    right_channel: str | None = None


@dataclass
class RigidBridgeConfig:
    """No bridge: the road surface only."""

    model: str = "rigid"
    name: str = "rigid"


@dataclass
class SimpleBeamConfig:
    """Single Euler-Bernoulli span (``vbisim.bridge`` simple_beam)."""

    model: str = "simple_beam"
    name: str = "simple_beam"
    span_m: float = MISSING
    EI_Nm2: float = MISSING
    mass_per_m_kg: float = MISSING
    damping_ratio: float = 0.0
    n_modes: int = 10
    method: str = "sine"
    n_elements: int | None = None
    bottom_fibre_m: float | None = None


@dataclass
class GirderBridgeConfig:
    """A girder bridge of the ``vbisim.bridge`` generator: top-level keys typed, the
    sections (materials, girders, deck ...) as documented in docs/bridge.md and checked by
    the generator."""

    model: str = "girder"
    name: str = MISSING
    span_m: float = MISSING
    n_modes: int = 30
    materials: dict[str, Any] = field(default_factory=dict)
    girders: dict[str, Any] = field(default_factory=dict)
    deck: dict[str, Any] = field(default_factory=dict)
    non_structural: dict[str, Any] = field(default_factory=dict)
    cross_beams: dict[str, Any] = field(default_factory=dict)
    bracing: dict[str, Any] = field(default_factory=dict)
    supports: dict[str, Any] = field(default_factory=dict)
    calibration: dict[str, Any] = field(default_factory=dict)
    damping: dict[str, Any] = field(default_factory=dict)
    mesh: dict[str, Any] = field(default_factory=dict)


@dataclass
class SolverConfig:
    """Newmark-beta (Section 2); default average acceleration."""

    dt_s: Any = "auto"  # [s], or "auto" (vbisim.solve.timestep.auto_time_step)
    beta: float = 0.25
    gamma: float = 0.5
    min_steps_per_period: float = 20.0
    auto_bridge_cutoff_hz: float = 30.0


@dataclass
class ScenarioConfig:
    """The crossing; see ``vbisim.solve.Scenario``."""

    approach_m: float = 50.0
    run_m: float = 40.0
    exit_m: float = 0.0
    lateral_offset_m: float = 0.0
    initial_state: str = "road"


@dataclass
class OutputConfig:
    """What a run directory keeps."""

    # Per-run plots: null (default) draws them for a single run and not for the jobs of a
    # multirun (-m), where they would cost more than the simulation; true/false forces it.
    # A case's simulations never draw them (the case draws its own figures: case.plots).
    plots: bool | None = None
    record_before_m: float = 20.0  # approach kept in timeseries.parquet before x = 0 [m]
    timeseries: bool = True  # write timeseries.parquet (false: summary and config only)
    psd: bool = False  # write psd.npz (wheel-load and girder PSDs up to 30 Hz)
    timeseries_dtype: str = "float64"  # channels of timeseries.parquet: float64 | float32


@dataclass
class RootConfig:
    speed_kmh: float = 60.0
    vehicle: Any = MISSING
    bridge: Any = MISSING
    road: Any = MISSING
    solver: SolverConfig = field(default_factory=SolverConfig)
    scenario: ScenarioConfig = field(default_factory=ScenarioConfig)
    tracking: Any = MISSING
    output: OutputConfig = field(default_factory=OutputConfig)
    case: Any = None


def register() -> None:
    """Register the schemas in Hydra's ConfigStore (idempotent)."""
    cs = ConfigStore.instance()
    cs.store(name="config_schema", node=RootConfig)
    cs.store(group="vehicle", name="truck_schema", node=TruckConfig)
    cs.store(group="vehicle", name="quarter_car_schema", node=QuarterCarConfig)
    cs.store(group="vehicle", name="sprung_mass_schema", node=SprungMassConfig)
    cs.store(group="vehicle", name="moving_force_schema", node=MovingForceConfig)
    cs.store(group="road", name="road_schema", node=RoadConfig)
    cs.store(group="bridge", name="rigid_schema", node=RigidBridgeConfig)
    cs.store(group="bridge", name="simple_beam_schema", node=SimpleBeamConfig)
    cs.store(group="bridge", name="girder_schema", node=GirderBridgeConfig)
    cs.store(group="solver", name="newmark_schema", node=SolverConfig)
    cs.store(group="scenario", name="scenario_schema", node=ScenarioConfig)


# ----------------------------------------------------------------------------- range rules


@dataclass(frozen=True)
class Rule:
    """A physical range: keys matching ``pattern`` (fnmatch) must satisfy ``ok``."""

    pattern: str
    ok: Callable[[float], bool]
    allowed: str


def _gt(lo):
    return lambda v: v > lo


def _ge(lo):
    return lambda v: v >= lo


def _between(lo, hi, lo_open=False, hi_open=False):
    def ok(v):
        return (v > lo if lo_open else v >= lo) and (v < hi if hi_open else v <= hi)

    return ok


RULES: tuple[Rule, ...] = (
    Rule("speed_kmh", _between(0, 300, lo_open=True), "0 < speed_kmh <= 300 [km/h]"),
    Rule("solver.dt_s", _between(0, 0.05, lo_open=True), "auto, or 0 < dt_s <= 0.05 [s]"),
    Rule("solver.beta", _between(0, 0.5, lo_open=True), "0 < beta <= 0.5"),
    Rule("solver.gamma", _between(0.5, 1.0), "0.5 <= gamma <= 1"),
    Rule("solver.min_steps_per_period", _between(0, 1000), "0 (no advice) .. 1000"),
    Rule("solver.auto_bridge_cutoff_hz", _gt(0), "> 0 [Hz]"),
    Rule("scenario.approach_m", _ge(0), ">= 0 [m]"),
    Rule("scenario.run_m", _gt(0), "> 0 [m]"),
    Rule("scenario.exit_m", _ge(0), ">= 0 [m]"),
    Rule("output.record_before_m", _ge(0), ">= 0 [m]"),
    Rule("vehicle.mass_kg*", _gt(0), "> 0 [kg]"),
    Rule("vehicle.*_mass_kg", _gt(0), "> 0 [kg]"),
    Rule("vehicle.geometry_m.lambda_x3", _ge(0), ">= 0 [m]"),
    Rule("vehicle.geometry_m.*", _gt(0), "> 0 [m]"),
    Rule("vehicle.tyre_stiffness_N_m*", _gt(0), "> 0 [N/m]"),
    Rule("vehicle.*stiffness_N_m*", _ge(0), ">= 0 [N/m]"),
    Rule("vehicle.*damping_Ns_m*", _ge(0), ">= 0 [N s/m]"),
    Rule("vehicle.force_N", _gt(0), "> 0 [N]"),
    Rule("road.amplitude_m", _ge(0), ">= 0 [m]"),
    Rule("road.height_m", lambda v: math.isfinite(v), "finite [m]"),
    Rule("road.wavelength_m", _gt(0), "> 0 [m]"),
    Rule("road.length_m", _gt(0), "> 0 [m]"),
    Rule("road.gd_n0_m3", _gt(0), "> 0 [m^3]"),
    Rule("road.dx_m", _between(0, 1.0, lo_open=True), "0 < dx_m <= 1 [m]"),
    Rule("road.n_min", _gt(0), "> 0 [cycle/m]"),
    Rule("road.n_max", _gt(0), "> 0 [cycle/m]"),
    Rule("road.track_width_m", _gt(0), "> 0 [m]"),
    Rule("road.waviness", _between(0.5, 4.0), "0.5 <= waviness <= 4"),
    Rule("road.coherence", _between(0.0, 1.0), "0 <= coherence <= 1"),
    Rule("road.seed", _ge(0), "integer >= 0"),
    Rule("bridge.span_m", _gt(0), "> 0 [m]"),
    Rule("bridge.EI_Nm2", _gt(0), "> 0 [N m^2]"),
    Rule("bridge.mass_per_m_kg", _gt(0), "> 0 [kg/m]"),
    Rule("bridge.damping_ratio", _between(0, 1, hi_open=True), "0 <= damping_ratio < 1"),
    Rule("bridge.n_modes", _between(1, 500), "1 <= n_modes <= 500"),
)


#: Keys that take one of a few words: key -> the allowed values.
CHOICES: dict[str, tuple[str, ...]] = {
    "output.timeseries_dtype": ("float64", "float32"),
}


def allowed_range(key: str) -> str | None:
    """The allowed-range text of the first rule matching ``key``."""
    if key in CHOICES:
        return " | ".join(CHOICES[key])
    for rule in RULES:
        if fnmatch.fnmatchcase(key, rule.pattern):
            return rule.allowed
    return None


def _leaves(node: Any, prefix: str = ""):
    if isinstance(node, Mapping):
        for k, v in node.items():
            yield from _leaves(v, f"{prefix}.{k}" if prefix else str(k))
    else:
        yield prefix, node


def check_ranges(cfg: Mapping) -> None:
    """Raise :class:`ConfigError` for the first numeric value outside its allowed range.

    ``cfg`` is the resolved config as plain containers (``OmegaConf.to_container``).
    """
    for key, value in _leaves({k: v for k, v in cfg.items() if k not in ("hydra", "case")}):
        if key == "solver.dt_s" and isinstance(value, str):
            if value.strip().lower() != "auto":
                raise ConfigError(key, value, "auto, or 0 < dt_s <= 0.05 [s]")
            continue
        if key in CHOICES and value not in CHOICES[key]:
            raise ConfigError(key, value, " | ".join(CHOICES[key]))
        if isinstance(value, bool) or not isinstance(value, int | float):
            continue
        for rule in RULES:
            if fnmatch.fnmatchcase(key, rule.pattern):
                if not (math.isfinite(value) and rule.ok(value)):
                    raise ConfigError(key, value, rule.allowed)
                break
