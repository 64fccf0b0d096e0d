"""Composed config -> vbisim model objects, with every input problem reported as ConfigError."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from validate.errors import ConfigError
from vbisim.road.profile import RoadProfile
from vbisim.solve import Scenario
from vbisim.units import kmh_to_ms
from vbisim.vehicle import BUILDERS, Vehicle, build_vehicle, vehicle_modes
from vbisim.vehicle.modal import VehicleModes

STEPS_PER_PERIOD = 20
"""Default minimum time steps per period of the highest retained frequency
(``solver.min_steps_per_period``; Newmark's period error is about (omega dt)^2 / 12, i.e.
< 1 % at 20 steps per period)."""


@dataclass
class Models:
    """Everything one simulation needs, built from the config."""

    vehicle: Vehicle
    modes: VehicleModes
    road: RoadProfile
    bridge: Any
    scenario: Scenario


def _vehicle(cfg: Mapping) -> Vehicle:
    params = dict(cfg["vehicle"])
    params.pop("defaults", None)
    model = params.get("model")
    if model not in BUILDERS:
        raise ConfigError("vehicle.model", model, f"one of {sorted(BUILDERS)}")
    try:
        return build_vehicle(params)
    except ValueError as exc:
        raise ConfigError(
            "vehicle", params.get("name", model), "physical parameters", str(exc)
        ) from None


def _bridge(cfg: Mapping):
    params = dict(cfg["bridge"])
    params.pop("defaults", None)
    if params.get("model", "rigid") == "rigid":
        return None
    from vbisim.bridge import build_bridge

    # Only the builder's own parameter checks (ValueError) are bad input; anything else
    # (KeyError, IndexError ...) is a defect and reaches the command line as an internal error.
    try:
        return build_bridge(params)
    except ValueError as exc:
        raise ConfigError(
            "bridge", params.get("name", params.get("model")), "a valid bridge", str(exc)
        ) from None


def _scenario(cfg: Mapping, bridge) -> Scenario:
    sc = dict(cfg["scenario"])
    solver = cfg["solver"]
    run_m = float(sc["run_m"])
    if bridge is not None:
        run_m = float(bridge.span_m)  # on a bridge the evaluation window is the span
    try:
        return Scenario(
            speed_m_s=kmh_to_ms(float(cfg["speed_kmh"])),
            approach_m=float(sc["approach_m"]),
            run_m=run_m,
            exit_m=float(sc["exit_m"]),
            lateral_offset_m=float(sc["lateral_offset_m"]),
            dt_s=float(solver["dt_s"]),
            beta=float(solver["beta"]),
            gamma=float(solver["gamma"]),
            initial_state=str(sc["initial_state"]),
        )
    except ValueError as exc:
        raise ConfigError("scenario", sc, "a valid crossing", str(exc)) from None


def _road(cfg: Mapping, x_from: float, x_to: float, vehicle: Vehicle) -> RoadProfile:
    from vbisim.road import ProfileFileError, make_profile

    params = dict(cfg["road"])
    params.pop("defaults", None)
    if params.get("type") == "iso8608" and params.get("track_width_m") is None:
        # The coherence of the two wheel paths depends on their distance: the vehicle's track.
        params["track_width_m"] = vehicle_track_m(vehicle)
    if params.get("type") == "file":
        path = params.get("path")
        if not path:
            raise ConfigError("road.path", path, "an existing CSV or ERD profile file")
        p = Path(str(path)).expanduser()
        if not p.is_file():
            raise ConfigError(
                "road.path", str(path), "an existing CSV or ERD profile file", "file not found"
            )
        params["path"] = str(p.resolve())
    try:
        return make_profile(params, x_from, x_to)
    except ProfileFileError as exc:
        raise ConfigError(
            "road.path", params.get("path"), "a well-formed profile file", str(exc)
        ) from None
    except ValueError as exc:
        if params.get("type") == "file":
            raise ConfigError(
                "road.path", params.get("path"), "a profile covering the run", str(exc)
            ) from None
        raise ConfigError("road", params.get("type"), "a valid road", str(exc)) from None


def vehicle_track_m(vehicle: Vehicle) -> float:
    """Mean distance between the left and right wheel paths [m] (2.0 m if single-track)."""
    y = vehicle.wheel_y_m
    left, right = y[y > 0], y[y < 0]
    if left.size and right.size:
        return float(left.mean() - right.mean())
    return 2.0


def check_on_deck(vehicle: Vehicle, bridge, lateral_offset_m: float) -> None:
    """Refuse a lateral position that puts a wheel off the deck."""
    lo, hi = bridge.deck_y_range_m
    y = vehicle.wheel_y_m + lateral_offset_m
    if y.size and (y.min() < lo or y.max() > hi):
        half = float(np.max(np.abs(vehicle.wheel_y_m))) if y.size else 0.0
        raise ConfigError(
            "scenario.lateral_offset_m",
            lateral_offset_m,
            f"{lo + half:.3f} .. {hi - half:.3f} m",
            f"keeps every wheel of {vehicle.name} on the deck of {bridge.name} "
            f"(y = {lo:.2f} .. {hi:.2f} m)",
        )


def check_time_step(
    dt_s: float, modes: VehicleModes, bridge, steps_per_period: float = STEPS_PER_PERIOD
) -> None:
    """Refuse a step too coarse for the highest retained frequency (0 disables the check)."""
    if steps_per_period <= 0:
        return
    freqs = list(modes.freq_hz)
    if bridge is not None:
        freqs += list(bridge.freq_hz)
    if not freqs:
        return
    f_max = max(freqs)
    limit = 1.0 / (steps_per_period * f_max)
    if dt_s > limit * (1 + 1e-12):
        raise ConfigError(
            "solver.dt_s",
            dt_s,
            f"0 < dt_s <= {limit:.3g} s",
            f"solver.min_steps_per_period = {steps_per_period:g} steps per period of the "
            f"highest retained frequency, {f_max:.1f} Hz",
        )


def build_models(cfg: Mapping) -> Models:
    """Build vehicle, bridge, road and scenario; raise ConfigError on any bad input."""
    vehicle = _vehicle(cfg)
    modes = vehicle_modes(vehicle)
    bridge = _bridge(cfg)
    scenario = _scenario(cfg, bridge)
    if bridge is not None:
        check_on_deck(vehicle, bridge, scenario.lateral_offset_m)
    check_time_step(
        scenario.dt_s,
        modes,
        bridge,
        float(cfg["solver"].get("min_steps_per_period", STEPS_PER_PERIOD)),
    )
    x_from, x_to = scenario.road_range(vehicle.length_m)
    road = _road(cfg, x_from, x_to, vehicle)
    return Models(vehicle, modes, road, bridge, scenario)
