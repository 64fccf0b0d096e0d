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
"""

from __future__ import annotations

import dataclasses
import fnmatch
import math
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from hydra.core.config_store import ConfigStore
from omegaconf import MISSING, DictConfig, ListConfig, OmegaConf

from validate.errors import ConfigError, UnknownKeyError
from vbisim.units import kmh_to_ms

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
    Rule("bridge.span_m", _between(0, 1000, lo_open=True), "0 < span_m <= 1000 [m]"),
    Rule("bridge.EI_Nm2", _gt(0), "> 0 [N m^2]"),
    Rule("bridge.mass_per_m_kg", _gt(0), "> 0 [kg/m]"),
    Rule("bridge.damping_ratio", _between(0, 1, hi_open=True), "0 <= damping_ratio < 1"),
    Rule("bridge.n_modes", _between(1, 500), "1 <= n_modes <= 500"),
    Rule("bridge.n_elements", _between(2, 20000), "2 <= n_elements <= 20000"),
    Rule("bridge.mesh.element_length_m", _between(0.05, 10), "0.05 <= element_length_m <= 10 [m]"),
    Rule("scenario.lateral_offset_m", _between(-20, 20), "-20 <= lateral_offset_m <= 20 [m]"),
    Rule("scenario.approach_m", _between(0, 20000), "0 <= approach_m <= 20000 [m]"),
    Rule("scenario.run_m", _between(0, 20000, lo_open=True), "0 < run_m <= 20000 [m]"),
    Rule("scenario.exit_m", _between(0, 20000), "0 <= exit_m <= 20000 [m]"),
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


def _leaves(node: Any, prefix: str = "", lists: bool = False):
    """``(dotted key, value)`` of every leaf; with ``lists`` also inside lists (the key of an
    element is its list's key)."""
    if isinstance(node, Mapping):
        for k, v in node.items():
            yield from _leaves(v, f"{prefix}.{k}" if prefix else str(k), lists)
    elif lists and isinstance(node, list | tuple):
        for v in node:
            yield from _leaves(v, prefix, lists)
    else:
        yield prefix, node


def check_ranges(cfg: Mapping) -> None:
    """Raise :class:`ConfigError` for the first value of the resolved config that is refused.

    ``cfg`` is the resolved config as plain containers (``OmegaConf.to_container``). Checks,
    in order: no number anywhere is NaN or infinite (the ``case`` node included); each
    numeric value satisfies the first rule of :data:`RULES` matching its key; the road keys
    that are set apply to ``road.type``; the memory and time the simulation needs are
    within :data:`MAX_RESULT_BYTES` and :data:`MAX_STEPS` (:func:`check_limits`).
    """
    for key, value in _leaves({k: v for k, v in cfg.items() if k != "hydra"}, lists=True):
        if isinstance(value, bool) or not isinstance(value, int | float):
            continue
        if not math.isfinite(value):
            raise ConfigError(key, value, allowed_range(key) or "a finite number")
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
                if not rule.ok(value):
                    raise ConfigError(key, value, rule.allowed)
                break
    case = cfg.get("case")
    if isinstance(case, Mapping):
        _check_case_lists(case)
    check_road_keys(cfg.get("road") or {})
    check_limits(cfg)


def _check_case_lists(case: Mapping) -> None:
    """``case.speeds_kmh`` within the range of ``speed_kmh``; ``case.seeds`` integers >= 0."""
    speeds = case.get("speeds_kmh")
    for value in speeds if isinstance(speeds, list | tuple) else []:
        if isinstance(value, bool) or not isinstance(value, int | float) or not 0 < value <= 300:
            raise ConfigError("case.speeds_kmh", speeds, "speeds 0 < v <= 300 [km/h]")
    seeds = case.get("seeds")
    for value in seeds if isinstance(seeds, list | tuple) else []:
        if isinstance(value, bool) or not isinstance(value, int) or value < 0:
            raise ConfigError("case.seeds", seeds, "integers >= 0")


# ------------------------------------------------------------------- keys composition lets in

#: Hydra's instantiation keys: a config of this app is data and never names code to run.
INSTANTIATION_KEYS = ("_target_", "_args_", "_recursive_", "_convert_", "_partial_")
#: Keys of the untyped groups (``tracking``, ``case``); ``case.n_jobs``, ``resume``,
#: ``cache_dir``, ``keep_results``, ``executor``, ``dask_address`` belong to the case runner
#: (validate/cases/runner.py); ``study``, ``rigid_twins``, ``approach_s`` to the planner.
TRACKING_KEYS = ("enabled", "uri", "experiment")
CASE_KEYS = (
    "name",
    "suite",
    "description",
    "speeds_kmh",
    "seeds",
    "plots",
    "items",
    "gates",
    "weights",
    "runs",
    "run_groups",
    "catalogue_dir",
    "digitised_dir",
    "n_jobs",
    "resume",
    "cache_dir",
    "keep_results",
    "executor",
    "dask_address",
    "study",
    "study_plots",
    "rigid_twins",
    "approach_s",
)
#: Groups where an interpolation may not read the environment (``${oc.env:...}``): the model
#: and the case must be reproducible from the logged config alone.
ENV_FREE = ("speed_kmh", "vehicle", "bridge", "road", "solver", "scenario", "output", "case")
_ENV_INTERPOLATION = re.compile(r"\$\{\s*oc\.env\s*:")


def check_config(cfg: DictConfig, check_tracking: bool = True) -> None:
    """Every check of a composed config that needs no model; raise :class:`ConfigError`.

    ``cfg`` is the config Hydra composed (with or without its ``hydra`` node). Refuses keys
    that no schema declares (``+solver.dts=0.001``, ``+foo=1``: composition adds them), any
    instantiation key (:data:`INSTANTIATION_KEYS`) outside ``hydra``, ``${oc.env:...}`` in
    :data:`ENV_FREE` groups, then resolves and runs :func:`check_ranges` and
    :func:`check_files`, and (``check_tracking``) :func:`check_tracking_uri`.
    """
    raw = {k: v for k, v in OmegaConf.to_container(cfg, resolve=False).items() if k != "hydra"}
    for key, value in _leaves(raw):
        if any(part in INSTANTIATION_KEYS for part in key.split(".")):
            part = next(p for p in key.split(".") if p in INSTANTIATION_KEYS)
            where = key[: key.index(part) + len(part)]
            raise ConfigError(
                where, value, "no instantiation keys", f"{part} would name code to run"
            )
        if key.split(".", 1)[0] in ENV_FREE and isinstance(value, str):
            if _ENV_INTERPOLATION.search(value):
                raise ConfigError(
                    key,
                    value,
                    "a literal value",
                    "${oc.env:...} reads the environment, so the logged config would not "
                    "reproduce the run",
                )
    check_known_keys(cfg)
    plain = {}
    for key in cfg:
        if key == "hydra":
            continue
        try:
            node = cfg._get_node(key)
            plain[key] = (
                OmegaConf.to_container(node, resolve=True)
                if isinstance(node, DictConfig | ListConfig)
                else cfg[key]
            )
        except Exception as exc:  # noqa: BLE001 - an interpolation that cannot resolve
            where = getattr(exc, "full_key", None) or str(key)
            raise ConfigError(where, None, "a resolvable value", _first_line(exc)) from None
    check_ranges(plain)
    check_files(plain)
    if check_tracking:
        check_tracking_uri(plain)


def check_tracking_uri(cfg: Mapping) -> None:
    """Refuse an unusable ``tracking.uri`` when tracking is on (``validate.tracking.check_uri``:
    scheme, in-memory or file stores, a server or database that does not answer)."""
    node = cfg.get("tracking") or {}
    if not node.get("enabled"):
        return
    from validate.tracking import TrackingURIError, check_uri

    uri = node.get("uri")
    try:
        check_uri(uri)
    except TrackingURIError as exc:
        detail = re.sub(r"^tracking\.uri=.*?(: | is )", "", str(exc), count=1)
        raise ConfigError(
            "tracking.uri",
            uri,
            "sqlite:////abs/path/mlflow.db, an MLflow server http(s)://host:port, a database "
            "URI, or unset (the embedded store)",
            detail,
        ) from None


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    return " ".join(text[0].split()) if text else type(exc).__name__


def check_command_line(args: list[str]) -> None:
    """Checks of the raw command line that must come before Hydra composes anything.

    Refuses any override whose key or value holds an instantiation key (Hydra instantiates
    ``hydra.callbacks`` and launchers before any check of the app can run, so
    ``+hydra.callbacks.x._target_=os.system`` must be stopped here), and config files under
    ``--config-dir`` / ``hydra.searchpath`` that are not UTF-8 text (Hydra would fail with a
    bare ``UnicodeDecodeError`` naming no file). Arguments Hydra itself will refuse pass.
    """
    from hydra._internal.utils import get_args_parser

    try:
        ns = get_args_parser().parse_args(args)
    except SystemExit:
        return
    folders = [ns.config_dir] if ns.config_dir else []
    for override in ns.overrides or []:
        key, _, value = override.partition("=")
        key = key.lstrip("+~")
        for name in INSTANTIATION_KEYS:
            if name in re.split(r"[./@]", key) or name in value:
                raise ConfigError(
                    key, value, "no instantiation keys", f"{name} would name code to run"
                )
        if key == "hydra.searchpath":
            for entry in value.strip("[]").split(","):
                entry = entry.strip().strip("'\"")
                if entry.startswith("file://"):
                    folders.append(entry.removeprefix("file://"))
    for folder in folders:
        root = Path(folder).expanduser()
        if root.is_dir():
            for f in sorted(root.rglob("*.yaml")):
                check_text_file("--config-dir" if folder == ns.config_dir else key, f)


def check_known_keys(cfg: DictConfig) -> None:
    """Refuse keys no schema declares: typed nodes against their dataclass's fields, the
    ``tracking`` and ``case`` groups against :data:`TRACKING_KEYS` and :data:`CASE_KEYS`.
    Free-form mappings inside a schema (``vehicle.mass_kg``, the girder sections) are checked
    by the vbisim builders."""

    def walk(node: Any, prefix: str) -> None:
        if not isinstance(node, DictConfig):
            return
        schema = OmegaConf.get_type(node)
        if isinstance(schema, type) and dataclasses.is_dataclass(schema):
            allowed = [f.name for f in dataclasses.fields(schema)]
            for key in node.keys():
                if key == "hydra" and not prefix:
                    continue
                if key not in allowed:
                    raise UnknownKeyError(f"{prefix}{key}", allowed)
            for f in dataclasses.fields(schema):
                if f.name in node and not (f.name == "hydra" and not prefix):
                    walk(node._get_node(f.name), f"{prefix}{f.name}.")

    walk(cfg, "")
    for group, allowed in (("tracking", TRACKING_KEYS), ("case", CASE_KEYS)):
        node = cfg.get(group) if isinstance(cfg, DictConfig) else None
        if isinstance(node, DictConfig):
            for key in node.keys():
                if key not in allowed:
                    raise UnknownKeyError(f"{group}.{key}", allowed)


def check_road_keys(road: Mapping) -> None:
    """Refuse a road key that is set but does not apply to ``road.type`` (``road.seed`` on the
    smooth road), naming the key and the road types that take it."""
    from vbisim.road.dispatch import COMMON_KEYS, IGNORED_KEYS, ROAD_TYPES, road_keys

    kind = road.get("type")
    if kind not in ROAD_TYPES:
        raise ConfigError("road.type", kind, f"one of {', '.join(ROAD_TYPES)}")
    required, optional = road_keys(kind)
    takes = set(COMMON_KEYS) | set(IGNORED_KEYS) | set(required) | set(optional)
    for key, value in road.items():
        if value is None or key in takes or key == "defaults":
            continue
        others = [t for t in ROAD_TYPES if key in sum(road_keys(t), ())]
        hint = f"road={'|'.join(others)} takes it" if others else "no road type takes it"
        raise ConfigError(
            f"road.{key}",
            value,
            f"unset for road={road.get('name') or kind}",
            f"road type {kind!r} takes {', '.join(sorted(takes - {'type'})) or 'no keys'}; {hint}",
        )
    missing = [k for k in required if road.get(k) is None]
    if missing:
        raise ConfigError(f"road.{missing[0]}", None, f"a value (road type {kind!r} needs it)")


# ---------------------------------------------------------------------- memory and time limits

MAX_RESULT_BYTES = 4 * 2**30
"""Largest estimated memory of one simulation's arrays [bytes] (see :func:`estimate_memory`)."""
MAX_STEPS = 20_000_000
"""Most time steps one simulation may take (about ten minutes of the coupled kernel)."""
_VEHICLE_SIZE = {  # (DOFs, wheels) of each vehicle model
    ("truck", "single"): (7, 4),
    ("truck", "tandem"): (8, 6),
    ("quarter_car", None): (2, 1),
    ("sprung_mass", None): (1, 1),
    ("moving_force", None): (0, 1),
}


def estimate_steps(cfg: Mapping) -> int:
    """Time steps of the slowest crossing the config asks for (``case.speeds_kmh`` included).

    Distance = approach + window (the span on a bridge) + exit + vehicle length [m].
    """
    sc = cfg.get("scenario") or {}
    bridge = cfg.get("bridge") or {}
    vehicle = cfg.get("vehicle") or {}
    geom = vehicle.get("geometry_m") or {}
    length = sum(float(geom.get(k) or 0.0) for k in ("lambda_x1", "lambda_x2", "lambda_x3"))
    run = bridge.get("span_m") if bridge.get("model", "rigid") != "rigid" else sc.get("run_m")
    distance = (
        float(sc.get("approach_m", 0.0)) + float(run or 0.0) + float(sc.get("exit_m", 0.0)) + length
    )
    speeds = [cfg.get("speed_kmh", 60.0)]
    case = cfg.get("case") or {}
    if isinstance(case, Mapping) and case.get("speeds_kmh"):
        speeds = list(case["speeds_kmh"])
    try:
        speed = kmh_to_ms(min(float(v) for v in speeds))
        dt = _step_estimate(cfg, speed)
    except (TypeError, ValueError):
        return 0  # not numbers: the range checks name the key
    if not (speed > 0 and dt > 0):
        return 0
    return int(math.ceil(distance / (speed * dt))) + 1


def _step_estimate(cfg: Mapping, speed_m_s: float) -> float:
    """The time step [s]: ``solver.dt_s``, or for ``auto`` (chosen later from the models, see
    :func:`vbisim.solve.timestep.auto_time_step`) a lower bound from what the config says:
    the bridge cut-off frequency, 25 Hz for the vehicles' axle modes, and the road's content
    at the speed (``v n_max``, ``v / wavelength``)."""
    solver = cfg.get("solver") or {}
    dt = solver.get("dt_s", 1e-3)
    if not (isinstance(dt, str) and dt.strip().lower() == "auto"):
        return float(dt)
    from vbisim.solve.timestep import AUTO_MAX_DT_S, STEPS_PER_PERIOD

    road = cfg.get("road") or {}
    f_hz = max(float(solver.get("auto_bridge_cutoff_hz") or 30.0), 25.0)
    if road.get("n_max"):
        f_hz = max(f_hz, speed_m_s * float(road["n_max"]))
    if road.get("wavelength_m"):
        f_hz = max(f_hz, speed_m_s / float(road["wavelength_m"]))
    steps = float(solver.get("min_steps_per_period") or STEPS_PER_PERIOD)
    return min(AUTO_MAX_DT_S, 1.0 / (steps * f_hz))


def estimate_memory(cfg: Mapping, steps: int | None = None) -> tuple[int, int]:
    """``(bytes, channels)``: memory of one simulation's time histories [bytes].

    Channels per step: the vehicle's DOFs (displacement, velocity, acceleration), the bridge's
    modal coordinates (the same three), per wheel its road input, slope, contact force and
    load with their copies (12), modal vectors along every wheel's path (2 x wheels x modes,
    the coupled solver's largest array), the girders' midspan responses. Doubled for the
    copies made by post-processing. ``benchmarks/bench_memory_estimate.py`` compares it with
    the peak a simulation allocates (estimate/peak 0.8-1.9 on the configurations it runs).
    """
    steps = estimate_steps(cfg) if steps is None else steps
    vehicle = cfg.get("vehicle") or {}
    model = vehicle.get("model")
    rear = vehicle.get("rear_axle", "single") if model == "truck" else None
    n_dof, n_wheels = _VEHICLE_SIZE.get((model, rear), (8, 6))
    bridge = cfg.get("bridge") or {}
    n_modes = 0 if bridge.get("model", "rigid") == "rigid" else int(bridge.get("n_modes") or 0)
    girders = bridge.get("girders") if isinstance(bridge.get("girders"), Mapping) else {}
    n_girders = int(girders.get("count", 1) or 1) if n_modes else 0
    channels = 3 * n_dof + 3 * n_modes + 12 * n_wheels + 2 * n_wheels * n_modes + 4 * n_girders + 8
    return 2 * 8 * steps * channels, channels


def check_limits(cfg: Mapping) -> None:
    """Refuse a simulation whose steps or memory exceed :data:`MAX_STEPS` /
    :data:`MAX_RESULT_BYTES`, before anything runs; the message gives the estimate."""
    steps = estimate_steps(cfg)
    nbytes, channels = estimate_memory(cfg, steps)
    if steps <= MAX_STEPS and nbytes <= MAX_RESULT_BYTES:
        return
    dt = (cfg.get("solver") or {}).get("dt_s")
    raise ConfigError(
        "solver.dt_s",
        dt,
        f"a step giving <= {MAX_STEPS:.3g} steps and <= {MAX_RESULT_BYTES / 2**30:g} GiB",
        f"this crossing needs {steps:.3g} steps x {channels} channels, about "
        f"{nbytes / 2**30:.3g} GiB; use a coarser solver.dt_s or a shorter "
        "scenario.approach_m / exit_m",
    )


# ------------------------------------------------------------------------------ input files


def check_files(cfg: Mapping) -> None:
    """Refuse input files that are missing, not UTF-8 text, or binary, naming the key and file
    (the road profile of ``road=file``, the reference directories of a case)."""
    road = cfg.get("road") or {}
    if road.get("type") == "file":
        path = road.get("path")
        if not path:
            raise ConfigError("road.path", path, "an existing CSV or ERD profile file")
        p = Path(str(path)).expanduser()
        if not p.is_file():
            why = "is a directory" if p.is_dir() else "file not found"
            raise ConfigError("road.path", str(path), "an existing CSV or ERD profile file", why)
        check_text_file("road.path", p)
    case = cfg.get("case") or {}
    if isinstance(case, Mapping):
        for key in ("catalogue_dir", "digitised_dir"):
            folder = case.get(key)
            if folder in (None, ""):
                continue
            p = Path(str(folder)).expanduser()
            if not p.is_absolute() and key == "catalogue_dir":
                from validate.reference import catalogue_dir

                p = catalogue_dir() / p
            if not p.is_dir():
                raise ConfigError(f"case.{key}", str(folder), "an existing directory")
            for f in sorted(p.rglob("*")):
                if f.is_file() and f.suffix.lower() in (".yaml", ".yml", ".csv", ".md", ".txt"):
                    check_text_file(f"case.{key}", f)


MAX_TEXT_FILE_BYTES = 512 * 2**20
"""Largest input text file read [bytes]."""


def check_text_file(key: str, path: Path) -> None:
    """Refuse ``path`` unless it is UTF-8 text (see ``vbisim.road.profile_io.decode_text``);
    the message names the key and the file and never echoes its bytes."""
    from vbisim.road.profile_io import ProfileFileError, decode_text

    try:
        size = path.stat().st_size
        if size > MAX_TEXT_FILE_BYTES:
            raise ConfigError(
                key,
                str(path),
                f"a text file <= {MAX_TEXT_FILE_BYTES / 2**20:g} MiB",
                f"{size / 2**20:.1f} MiB",
            )
        decode_text(path, path.read_bytes())
    except ProfileFileError as exc:
        raise ConfigError(key, str(path), "a UTF-8 text file", exc.problem) from None
    except OSError as exc:
        raise ConfigError(key, str(path), "a readable file", exc.strerror or str(exc)) from None
