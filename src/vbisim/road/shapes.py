"""Deterministic road shapes: smooth, sine, ramp, step and (1 - cos) bump.

Each generator returns a :class:`RoadProfile` sampled at a spacing of at most ``dx`` [m] on
[x_start, x_end] [m] (end points included). The kinks of a shape (start and end of a ramp, a
step or a bump) are inserted into the grid exactly, so that the linear interpolation of
:meth:`RoadProfile.elevation` reproduces a ramp without rounding its corners. Elevations are
positive upward [m]; ``sides`` selects the track(s) that carry a ramp, step or bump
(``"both"``, ``"left"`` or ``"right"``), so that a one-sided obstacle excites roll.

These shapes are the verification inputs of docs/architecture.md, Verification benchmarks
(sine road for the quarter car and the trucks, ramp for VBI-2D's sprung mass); the paper
itself uses only measured profiles.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable

import numpy as np

from vbisim.road.profile import RoadProfile
from vbisim.road.roughness import DEFAULT_DX_M

SIDE_CHOICES = ("both", "left", "right")


def sample_grid(
    x_start: float, x_end: float, dx: float, breakpoints: Iterable[float] = ()
) -> np.ndarray:
    """Abscissae [m] from ``x_start`` to ``x_end`` at a spacing of at most ``dx`` [m], with
    the ``breakpoints`` inside the range inserted."""
    if not x_end > x_start:
        raise ValueError(f"need x_end > x_start, got {x_start}, {x_end}")
    if not (dx > 0 and math.isfinite(dx)):
        raise ValueError(f"dx must be > 0 m, got {dx}")
    n = math.ceil((x_end - x_start) / dx - 1e-9) + 1
    x = np.linspace(x_start, x_end, max(n, 2))
    inside = [b for b in breakpoints if x_start < b < x_end]
    if inside:
        tol = 1e-9 * max(1.0, abs(x_start), abs(x_end))
        extra = [b for b in inside if np.min(np.abs(x - b)) > tol]
        x = np.unique(np.concatenate([x, extra]))
    return x


def _two_track(
    kind: str,
    x_start: float,
    x_end: float,
    dx: float,
    shape: Callable[[np.ndarray], np.ndarray],
    sides: str,
    breakpoints: Iterable[float],
    name: str | None,
    meta: dict,
) -> RoadProfile:
    if sides not in SIDE_CHOICES:
        raise ValueError(f"sides must be one of {SIDE_CHOICES}, got {sides!r}")
    x = sample_grid(x_start, x_end, dx, breakpoints)
    r = shape(x)
    zero = np.zeros_like(r)
    left = r if sides in ("both", "left") else zero
    right = r if sides in ("both", "right") else zero
    return RoadProfile(x, left, right, name or kind, {"generator": kind, "dx_m": dx, **meta})


def smooth(
    x_start: float, x_end: float, *, dx: float = DEFAULT_DX_M, name: str | None = None
) -> RoadProfile:
    """A perfectly smooth road: zero elevation on both tracks over [x_start, x_end] [m]."""
    return _two_track("smooth", x_start, x_end, dx, np.zeros_like, "both", (), name, {})


def sine(
    x_start: float,
    x_end: float,
    *,
    amplitude_m: float,
    wavelength_m: float,
    phase_right_rad: float = 0.0,
    phase_left_rad: float = 0.0,
    dx: float = DEFAULT_DX_M,
    name: str | None = None,
) -> RoadProfile:
    """Sinusoidal road r = a sin(2 pi x / lambda + phi) [m].

    ``amplitude_m`` a [m] (half the peak-to-peak height), ``wavelength_m`` lambda [m],
    ``phase_left_rad`` phi of the left track [rad] at x = 0, ``phase_right_rad`` the phase of
    the right track relative to the left [rad] (0: in phase, pi: anti-phase, pure roll).
    """
    if not wavelength_m > 0:
        raise ValueError(f"wavelength must be > 0 m, got {wavelength_m}")
    k = 2.0 * np.pi / wavelength_m
    x = sample_grid(x_start, x_end, dx)
    left = amplitude_m * np.sin(k * x + phase_left_rad)
    right = amplitude_m * np.sin(k * x + phase_left_rad + phase_right_rad)
    meta = {
        "generator": "sine",
        "dx_m": dx,
        "amplitude_m": amplitude_m,
        "wavelength_m": wavelength_m,
        "phase_left_rad": phase_left_rad,
        "phase_right_rad": phase_right_rad,
    }
    return RoadProfile(x, left, right, name or "sine", meta)


def ramp(
    x_start: float,
    x_end: float,
    *,
    height_m: float,
    start_m: float,
    end_m: float,
    sides: str = "both",
    dx: float = DEFAULT_DX_M,
    name: str | None = None,
) -> RoadProfile:
    """Level at 0 before ``start_m``, rising linearly to ``height_m`` [m] at ``end_m`` [m],
    then level at ``height_m``."""
    if not end_m > start_m:
        raise ValueError(f"ramp needs end_m > start_m, got {start_m}, {end_m}")

    def shape(x):
        return height_m * np.clip((x - start_m) / (end_m - start_m), 0.0, 1.0)

    meta = {"height_m": height_m, "start_m": start_m, "end_m": end_m, "sides": sides}
    return _two_track("ramp", x_start, x_end, dx, shape, sides, (start_m, end_m), name, meta)


def step(
    x_start: float,
    x_end: float,
    *,
    height_m: float,
    position_m: float,
    rise_m: float | None = None,
    sides: str = "both",
    dx: float = DEFAULT_DX_M,
    name: str | None = None,
) -> RoadProfile:
    """A step of ``height_m`` [m] at ``position_m`` [m]: a ramp over ``rise_m`` [m] (default
    ``dx``), since a sampled, linearly interpolated profile cannot jump."""
    rise = dx if rise_m is None else rise_m
    if not rise > 0:
        raise ValueError(f"step needs rise_m > 0 m, got {rise}")
    p = ramp(
        x_start,
        x_end,
        height_m=height_m,
        start_m=position_m,
        end_m=position_m + rise,
        sides=sides,
        dx=dx,
        name=name or "step",
    )
    meta = {
        "generator": "step",
        "dx_m": dx,
        "height_m": height_m,
        "position_m": position_m,
        "rise_m": rise,
        "sides": sides,
    }
    return RoadProfile(p.x, p.left, p.right, p.name, meta)


def bump(
    x_start: float,
    x_end: float,
    *,
    height_m: float,
    length_m: float,
    start_m: float,
    sides: str = "both",
    dx: float = DEFAULT_DX_M,
    name: str | None = None,
) -> RoadProfile:
    """A (1 - cos) bump r = h/2 (1 - cos(2 pi (x - s)/l)) on [s, s + l], zero elsewhere.

    ``height_m`` h [m] (negative for a dip), ``length_m`` l [m], ``start_m`` s [m].
    """
    if not length_m > 0:
        raise ValueError(f"bump length must be > 0 m, got {length_m}")

    def shape(x):
        inside = (x >= start_m) & (x <= start_m + length_m)
        return np.where(
            inside, 0.5 * height_m * (1.0 - np.cos(2.0 * np.pi * (x - start_m) / length_m)), 0.0
        )

    meta = {"height_m": height_m, "length_m": length_m, "start_m": start_m, "sides": sides}
    corners = (start_m, start_m + length_m)
    return _two_track("bump", x_start, x_end, dx, shape, sides, corners, name, meta)
