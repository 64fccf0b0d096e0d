"""The crossing: speed, distances, time step and initial state of one simulation.

Road coordinate ``x`` [m]: 0 at the bridge entrance (on a rigid surface: at the start of the
evaluation window). The first axle starts at ``x = -approach_m``; the run ends when the last
axle reaches ``run_m + exit_m`` (on a bridge ``run_m`` is the span). Every wheel therefore
crosses the whole window ``[0, run_m]``.

Initial state (docs/architecture.md, Solver: the vehicle "starts in static equilibrium on an
approach road"):

- ``"road"`` (default): static equilibrium on the road elevations under the wheels at the
  start, at rest. No initial spring force is out of balance, so the only start transient is
  the one the road's slope and the speed impose.
- ``"flat"``: static equilibrium of a flat road (all DOFs zero), at rest; on a rough road this
  starts with the tyres pre-deflected by the local elevation, a larger transient.

With the 7-DOF truck's ~0.3 % body damping the start transient decays slowly (a time
constant of about ``1 / (zeta omega) ~ 28 s`` at 1.9 Hz), so the approach length matters:
report it with every result.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

INITIAL_STATES = ("road", "flat")


@dataclass(frozen=True)
class Scenario:
    """Parameters of one crossing (SI).

    Parameters
    ----------
    speed_m_s : vehicle speed [m/s], > 0
    approach_m : road before the window / bridge [m], >= 0
    run_m : evaluation window length [m] (on a bridge: its span), > 0
    exit_m : road after the window that the last axle still covers [m], >= 0
    lateral_offset_m : vehicle centreline from the deck centreline [m] (left +)
    dt_s : time step [s], > 0
    beta, gamma : Newmark parameters
    initial_state : ``"road"`` or ``"flat"`` (module docstring)
    """

    speed_m_s: float
    approach_m: float = 50.0
    run_m: float = 40.0
    exit_m: float = 0.0
    lateral_offset_m: float = 0.0
    dt_s: float = 1e-3
    beta: float = 0.25
    gamma: float = 0.5
    initial_state: str = "road"

    def __post_init__(self):
        checks = [
            ("speed_m_s", self.speed_m_s > 0, "> 0"),
            ("approach_m", self.approach_m >= 0, ">= 0"),
            ("run_m", self.run_m > 0, "> 0"),
            ("exit_m", self.exit_m >= 0, ">= 0"),
            ("dt_s", self.dt_s > 0, "> 0"),
            ("beta", self.beta > 0, "> 0"),
            ("gamma", self.gamma >= 0.5, ">= 0.5"),
        ]
        for name, ok, rng in checks:
            value = getattr(self, name)
            if not (math.isfinite(value) and ok):
                raise ValueError(f"{name} must be {rng}, got {value}")
        if self.initial_state not in INITIAL_STATES:
            raise ValueError(
                f"initial_state must be one of {INITIAL_STATES}, got {self.initial_state!r}"
            )

    def front_axle_path(self, vehicle_length_m: float) -> np.ndarray:
        """Road positions of the first axle at each step [m]."""
        x0 = -self.approach_m
        x1 = self.run_m + self.exit_m + vehicle_length_m
        n_steps = int(math.ceil((x1 - x0) / (self.speed_m_s * self.dt_s) - 1e-9))
        return x0 + self.speed_m_s * self.dt_s * np.arange(n_steps + 1)

    def road_range(self, vehicle_length_m: float) -> tuple[float, float]:
        """Road interval every wheel covers during the run [m]."""
        x = self.front_axle_path(vehicle_length_m)
        return float(x[0] - vehicle_length_m), float(x[-1])
