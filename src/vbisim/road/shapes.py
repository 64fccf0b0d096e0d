"""Deterministic road shapes: smooth, sine, ramp, step and (1 - cos) bump.

Each generator returns a :class:`RoadProfile` that carries its closed form
(:class:`SineShape`, :class:`RampShape`, :class:`BumpShape`) as ``shape``: the elevation and
the slope under a wheel (:meth:`RoadProfile.elevation`, :meth:`RoadProfile.slope`) are
evaluated exactly at any ``x``, not interpolated. A sampled, linearly interpolated sine with
central-difference slopes of 0.05 m spacing would lose about 1 % of the rate input
``v dr/dx`` at a 0.9 m wavelength. The profile also holds samples at a spacing of at most
``dx`` [m] on [x_start, x_end] [m] (end points and the kinks of a ramp, step or bump
included) for plots, spectra and files. Elevations are positive upward [m]; ``sides``
selects the track(s) that carry a ramp, step or bump (``"both"``, ``"left"`` or
``"right"``), so that a one-sided obstacle excites roll.

Slopes at a kink (the ends of a ramp or a step, where the exact slope jumps) take the value
on the road ahead of it (the right derivative).

These shapes are the verification inputs of docs/architecture.md, Verification benchmarks
(sine road for the quarter car and the trucks, ramp for VBI-2D's sprung mass); the paper
itself uses only measured profiles.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from vbisim.road.profile import RoadProfile
from vbisim.road.roughness import DEFAULT_DX_M

SIDE_CHOICES = ("both", "left", "right")


def _carries(sides: str, side: str) -> bool:
    if side not in ("left", "right"):
        raise ValueError(f"side must be 'left' or 'right', got {side!r}")
    return sides == "both" or sides == side


@dataclass(frozen=True)
class SineShape:
    """r = a sin(2 pi x / lambda + phi_left (+ phi_right on the right track)) [m]."""

    amplitude_m: float
    wavelength_m: float
    phase_left_rad: float = 0.0
    phase_right_rad: float = 0.0

    def _phase(self, x, side: str):
        _carries("both", side)
        extra = self.phase_right_rad if side == "right" else 0.0
        k = 2.0 * np.pi / self.wavelength_m
        return k * np.asarray(x, dtype=float) + self.phase_left_rad + extra

    def elevation(self, x, side: str) -> np.ndarray:
        """a sin(k x + phi) [m]."""
        return self.amplitude_m * np.sin(self._phase(x, side))

    def slope(self, x, side: str) -> np.ndarray:
        """a k cos(k x + phi) [-], k = 2 pi / lambda."""
        k = 2.0 * np.pi / self.wavelength_m
        return self.amplitude_m * k * np.cos(self._phase(x, side))


@dataclass(frozen=True)
class RampShape:
    """0 before ``start_m``, linear to ``height_m`` at ``end_m``, then ``height_m`` [m]."""

    height_m: float
    start_m: float
    end_m: float
    sides: str = "both"

    def elevation(self, x, side: str) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        if not _carries(self.sides, side):
            return np.zeros_like(x)
        return self.height_m * np.clip((x - self.start_m) / (self.end_m - self.start_m), 0, 1)

    def slope(self, x, side: str) -> np.ndarray:
        """h / (end - start) on [start, end), 0 elsewhere [-]."""
        x = np.asarray(x, dtype=float)
        if not _carries(self.sides, side):
            return np.zeros_like(x)
        on = (x >= self.start_m) & (x < self.end_m)
        return np.where(on, self.height_m / (self.end_m - self.start_m), 0.0)


@dataclass(frozen=True)
class BumpShape:
    """r = h/2 (1 - cos(2 pi (x - s) / l)) on [s, s + l], 0 elsewhere [m]."""

    height_m: float
    length_m: float
    start_m: float
    sides: str = "both"

    def _inside(self, x):
        return (x >= self.start_m) & (x <= self.start_m + self.length_m)

    def elevation(self, x, side: str) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        if not _carries(self.sides, side):
            return np.zeros_like(x)
        arg = 2.0 * np.pi * (x - self.start_m) / self.length_m
        return np.where(self._inside(x), 0.5 * self.height_m * (1.0 - np.cos(arg)), 0.0)

    def slope(self, x, side: str) -> np.ndarray:
        """h pi / l sin(2 pi (x - s) / l) inside, 0 outside [-] (continuous)."""
        x = np.asarray(x, dtype=float)
        if not _carries(self.sides, side):
            return np.zeros_like(x)
        k = 2.0 * np.pi / self.length_m
        return np.where(
            self._inside(x), 0.5 * self.height_m * k * np.sin(k * (x - self.start_m)), 0.0
        )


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
    shape,
    breakpoints: Iterable[float],
    name: str | None,
    meta: dict,
) -> RoadProfile:
    """A profile sampled from ``shape`` (an ExactShape) that keeps ``shape`` for evaluation."""
    x = sample_grid(x_start, x_end, dx, breakpoints)
    left = shape.elevation(x, "left")
    right = shape.elevation(x, "right")
    return RoadProfile(
        x, left, right, name or kind, {"generator": kind, "dx_m": dx, **meta}, shape=shape
    )


def _check_sides(sides: str) -> str:
    if sides not in SIDE_CHOICES:
        raise ValueError(f"sides must be one of {SIDE_CHOICES}, got {sides!r}")
    return sides


def smooth(
    x_start: float, x_end: float, *, dx: float = DEFAULT_DX_M, name: str | None = None
) -> RoadProfile:
    """A perfectly smooth road: zero elevation on both tracks over [x_start, x_end] [m]
    (sampled: linear interpolation of zeros is exact)."""
    x = sample_grid(x_start, x_end, dx)
    zero = np.zeros_like(x)
    return RoadProfile(x, zero, zero.copy(), name or "smooth", {"generator": "smooth", "dx_m": dx})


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
    shape = SineShape(amplitude_m, wavelength_m, phase_left_rad, phase_right_rad)
    meta = {
        "amplitude_m": amplitude_m,
        "wavelength_m": wavelength_m,
        "phase_left_rad": phase_left_rad,
        "phase_right_rad": phase_right_rad,
    }
    return _two_track("sine", x_start, x_end, dx, shape, (), name, meta)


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
    shape = RampShape(height_m, start_m, end_m, _check_sides(sides))
    meta = {"height_m": height_m, "start_m": start_m, "end_m": end_m, "sides": sides}
    return _two_track("ramp", x_start, x_end, dx, shape, (start_m, end_m), name, meta)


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
    ``dx``). A true jump would give the tyre damper an infinite rate input (a force impulse
    ``c h``); the short ramp keeps it finite (``c h v / rise_m`` over ``rise_m / v``)."""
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
    return RoadProfile(p.x, p.left, p.right, p.name, meta, shape=p.shape)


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
    shape = BumpShape(height_m, length_m, start_m, _check_sides(sides))
    meta = {"height_m": height_m, "length_m": length_m, "start_m": start_m, "sides": sides}
    corners = (start_m, start_m + length_m)
    return _two_track("bump", x_start, x_end, dx, shape, corners, name, meta)
