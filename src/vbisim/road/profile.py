"""Two-track road profiles.

A :class:`RoadProfile` holds the elevation of the left and the right wheel path sampled on a
common, strictly increasing abscissa ``x`` [m]. Elevation ``r`` is positive **upward**; it
enters the paper's contact relation ``Z0 = w - r`` (Eq. 16) with ``w`` the downward-positive
deflection of the surface, so a bump (``r > 0``) compresses the tyre.

Between samples a *sampled* profile (a measured file, ISO 8608 synthesis) is linear; its slope
is taken from central differences of the samples (``numpy.gradient``) and interpolated
linearly too, so that the rate input ``dr/dt = v dr/dx`` seen by a tyre damper is continuous.

A deterministic shape (:mod:`vbisim.road.shapes`: sine, ramp, step, bump) also carries its
closed form as ``shape``, an :class:`ExactShape`; :meth:`RoadProfile.elevation` and
:meth:`RoadProfile.slope` then evaluate it exactly at any ``x`` instead of interpolating the
samples, which stay for plots, spectra and files. Resampling gives a sampled profile.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np

SIDES = ("left", "right")


@runtime_checkable
class ExactShape(Protocol):
    """Closed-form elevation of a road's two tracks."""

    def elevation(self, x: np.ndarray, side: str) -> np.ndarray:
        """Elevation r(x) [m] (up +) of track ``side`` at road positions ``x`` [m]."""

    def slope(self, x: np.ndarray, side: str) -> np.ndarray:
        """Slope dr/dx [-] of track ``side`` at ``x`` [m]."""


@dataclass(frozen=True)
class ShiftedShape:
    """``base`` moved along the road by ``dx_m`` [m]: r(x) = r_base(x - dx_m)."""

    base: ExactShape
    dx_m: float

    def elevation(self, x, side: str) -> np.ndarray:
        return self.base.elevation(np.asarray(x, dtype=float) - self.dx_m, side)

    def slope(self, x, side: str) -> np.ndarray:
        return self.base.slope(np.asarray(x, dtype=float) - self.dx_m, side)


def grid_size(x_min: float, x_max: float, dx: float) -> tuple[int, float]:
    """``(points, spacing [m])`` of the uniform grid from ``x_min`` to ``x_max`` [m] with a
    spacing of at most ``dx`` [m] (:meth:`RoadProfile.resampled`)."""
    step = float(dx)
    if not step > 0:
        raise ValueError(f"dx must be > 0 m, got {dx}")
    n = int(np.ceil((x_max - x_min) / step - 1e-9)) + 1
    return n, (x_max - x_min) / (n - 1)


@dataclass(frozen=True, eq=False)
class RoadProfile:
    """Elevation of two wheel tracks on a common abscissa.

    Parameters
    ----------
    x : array (n,)
        Longitudinal road coordinate [m], strictly increasing. ``x = 0`` is the bridge
        entrance (or the start of the evaluation window on a rigid surface).
    left, right : array (n,)
        Elevation of the left and right wheel path [m], positive upward.
    name : str
        Label used in plots and logs.
    meta : dict
        Free-form provenance (generator, seed, class, source file ...).
    shape : ExactShape or None
        Closed form of a deterministic profile; when given, :meth:`elevation` and
        :meth:`slope` evaluate it instead of the samples (which it must have produced).
    """

    x: np.ndarray
    left: np.ndarray
    right: np.ndarray
    name: str = ""
    meta: dict = field(default_factory=dict)
    shape: ExactShape | None = None

    def __post_init__(self):
        x = np.asarray(self.x, dtype=float)
        left = np.asarray(self.left, dtype=float)
        right = np.asarray(self.right, dtype=float)
        if x.ndim != 1 or x.size < 2:
            raise ValueError("road profile needs at least two samples of x")
        if left.shape != x.shape or right.shape != x.shape:
            raise ValueError(
                f"road profile tracks must match x: x {x.shape}, left {left.shape}, "
                f"right {right.shape}"
            )
        if not np.all(np.isfinite(x)) or not np.all(np.diff(x) > 0):
            raise ValueError("road profile x must be finite and strictly increasing")
        if not (np.all(np.isfinite(left)) and np.all(np.isfinite(right))):
            raise ValueError("road profile elevations must be finite")
        object.__setattr__(self, "x", x)
        object.__setattr__(self, "left", left)
        object.__setattr__(self, "right", right)
        object.__setattr__(self, "_slopes", {s: np.gradient(self.track(s), x) for s in SIDES})

    # -- geometry --------------------------------------------------------------------------
    @property
    def x_min(self) -> float:
        """First abscissa [m]."""
        return float(self.x[0])

    @property
    def x_max(self) -> float:
        """Last abscissa [m]."""
        return float(self.x[-1])

    @property
    def length(self) -> float:
        """Covered length [m]."""
        return self.x_max - self.x_min

    @property
    def dx(self) -> float:
        """Mean sample spacing [m]."""
        return self.length / (self.x.size - 1)

    def track(self, side: str) -> np.ndarray:
        """Samples of one track [m]; ``side`` is ``"left"`` or ``"right"``."""
        if side == "left":
            return self.left
        if side == "right":
            return self.right
        raise ValueError(f"side must be 'left' or 'right', got {side!r}")

    def require(self, x_from: float, x_to: float, what: str = "the run") -> None:
        """Raise ``ValueError`` unless the profile covers ``[x_from, x_to]`` [m]."""
        tol = 1e-9 * max(1.0, abs(x_from), abs(x_to))
        if x_from < self.x_min - tol or x_to > self.x_max + tol:
            raise ValueError(
                f"road profile {self.name or ''} covers x = {self.x_min:.3f}..{self.x_max:.3f} m "
                f"but {what} needs {x_from:.3f}..{x_to:.3f} m"
            )

    # -- evaluation ------------------------------------------------------------------------
    def elevation(self, x, side: str) -> np.ndarray:
        """Elevation r(x) [m] of one track: the closed form of :attr:`shape` if there is
        one, else linear between samples. It enters Z0 = w - r, Eq. (16)."""
        x = np.asarray(x, dtype=float)
        self.require(float(np.min(x)), float(np.max(x)))
        if self.shape is not None:
            self.track(side)  # validates ``side``
            return np.asarray(self.shape.elevation(x, side), dtype=float)
        return np.interp(x, self.x, self.track(side))

    def slope(self, x, side: str) -> np.ndarray:
        """Slope dr/dx [-] of one track: the closed form of :attr:`shape` if there is one,
        else central differences of the samples, linear between them. Gives the rate
        input dr/dt = v dr/dx of Eqs. (18)-(19)."""
        x = np.asarray(x, dtype=float)
        self.require(float(np.min(x)), float(np.max(x)))
        if self.shape is not None:
            self.track(side)
            return np.asarray(self.shape.slope(x, side), dtype=float)
        return np.interp(x, self.x, self._slopes[side])

    def is_uniform(self, rtol: float = 1e-6) -> bool:
        """True if the sample spacing is constant to within ``rtol`` of the mean spacing."""
        steps = np.diff(self.x)
        return bool(np.max(np.abs(steps - self.dx)) <= rtol * self.dx)

    def resampled(self, dx: float | None = None) -> RoadProfile:
        """The profile linearly interpolated onto a uniform grid of spacing <= ``dx`` [m]
        (default: the mean spacing) from ``x_min`` to ``x_max``; ``self`` if already uniform
        at that spacing. A resampled profile is a sampled one (no :attr:`shape`)."""
        n, step = grid_size(self.x_min, self.x_max, self.dx if dx is None else dx)
        if n == self.x.size and self.is_uniform():
            return self
        x = np.linspace(self.x_min, self.x_max, n)
        meta = {**self.meta, "resampled_dx_m": step}
        return RoadProfile(
            x, np.interp(x, self.x, self.left), np.interp(x, self.x, self.right), self.name, meta
        )

    def shifted(self, dx: float) -> RoadProfile:
        """The same profile with its abscissa moved by ``dx`` [m]."""
        shape = None if self.shape is None else ShiftedShape(self.shape, float(dx))
        return RoadProfile(self.x + dx, self.left, self.right, self.name, dict(self.meta), shape)

    def __repr__(self) -> str:
        return (
            f"RoadProfile(name={self.name!r}, x={self.x_min:.2f}..{self.x_max:.2f} m, "
            f"n={self.x.size}, dx={self.dx:.4f} m{', exact' if self.shape is not None else ''})"
        )
