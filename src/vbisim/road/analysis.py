"""Profile statistics: displacement PSD per track (Welch) and the International Roughness
Index.

PSD
---
:func:`profile_psd` estimates the one-sided displacement PSD Gd(n) [m^3] of each track and
the left/right coherence with Welch's method (``scipy.signal.welch``/``csd``): Hann window,
50 % overlap, a linear trend removed per segment (measured profiles carry grade). Non-uniform
profiles are first interpolated linearly onto their mean spacing. The lowest bins (n below
two cycles per segment) are biased low by the per-segment detrending and are not used by the
ISO 8608 fit. The paper compares its SCR/UER profiles with ISO classes the same way (Figs.
7-8), against the 1971 draft rather than ISO 8608.

IRI
---
:func:`iri` is the International Roughness Index of each track [m/km]: the average
rectified suspension-stroke rate of the "golden car" quarter car (Sayers 1986, ASTM E1926)
run at 80 km/h over the profile, divided by the speed. Per unit sprung mass the golden car
has tyre stiffness k1 = 653 s^-2, suspension stiffness k2 = 63.3 s^-2, suspension damping
c = 6.0 s^-1 and unsprung/sprung mass ratio mu = 0.15. As in ASTM E1926 the profile is
first smoothed by a 250 mm moving average (skipped for spacings above 0.25 m), the model is
driven by the slope of the smoothed profile through the exact state-transition matrix of
each sample interval, and it starts with both masses moving with the mean slope of the
first 11 m (so a constant grade gives IRI = 0).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from vbisim.road.profile import SIDES, RoadProfile
from vbisim.road.roughness import (
    DEFAULT_N_MAX,
    DEFAULT_N_MIN,
    DEFAULT_WAVINESS,
    N0_CYCLE_M,
    iso8608_class,
)
from vbisim.units import kmh_to_ms

# -- PSD -----------------------------------------------------------------------------------


@dataclass(frozen=True)
class ProfilePSD:
    """Welch estimate of the displacement PSD of both tracks.

    Attributes
    ----------
    n : spatial frequency [cycle/m] (the zero bin is dropped)
    left, right : one-sided displacement PSD Gd(n) [m^3] of each track
    coherence : squared left/right coherence [-] (NaN where a track has no power)
    segment_length_m : Welch segment length [m]; the frequency resolution is its inverse
    n_segments : number of (50 % overlapping) segments averaged
    dx_m : sample spacing used [m]
    """

    n: np.ndarray
    left: np.ndarray
    right: np.ndarray
    coherence: np.ndarray
    segment_length_m: float
    n_segments: int
    dx_m: float
    meta: dict = field(default_factory=dict)

    def track(self, side: str) -> np.ndarray:
        """Gd(n) [m^3] of ``side`` (``"left"`` or ``"right"``)."""
        if side not in SIDES:
            raise ValueError(f"side must be 'left' or 'right', got {side!r}")
        return self.left if side == "left" else self.right

    def gd_n0(
        self,
        side: str,
        waviness: float = DEFAULT_WAVINESS,
        n_min: float = DEFAULT_N_MIN,
        n_max: float = DEFAULT_N_MAX,
    ) -> float:
        """ISO 8608 level Gd(n0) [m^3] fitted to one track with the waviness held fixed.

        Each bin in [n_min, n_max] [cycle/m] (and above two cycles per segment) gives
        Gd(n_i)(n_i/n0)^w; they are averaged with weights 1/n_i, i.e. equally per
        logarithmic frequency interval as on the ISO 8608 log-log chart.
        """
        lo = max(n_min, 2.0 / self.segment_length_m)
        use = (self.n >= lo) & (self.n <= n_max)
        if not np.any(use):
            raise ValueError(
                f"no PSD bins in [{lo:.4g}, {n_max:.4g}] cycle/m: the profile is too short "
                f"(segment {self.segment_length_m:.1f} m) or too coarse (dx {self.dx_m} m)"
            )
        n = self.n[use]
        normalised = self.track(side)[use] * (n / N0_CYCLE_M) ** waviness
        weight = 1.0 / n
        return float(np.sum(weight * normalised) / np.sum(weight))

    def iso_class(self, side: str, **fit) -> str:
        """ISO 8608 class letter of one track (``fit`` as for :meth:`gd_n0`)."""
        return iso8608_class(self.gd_n0(side, **fit))


def profile_psd(profile: RoadProfile, segment_length_m: float | None = None) -> ProfilePSD:
    """Displacement PSD Gd(n) [m^3] of both tracks vs n [cycle/m], and their coherence.

    ``segment_length_m``: Welch segment length [m] (default: the largest power-of-two number
    of samples not above an eighth of the profile, at least 256 samples or the whole profile).
    """
    uniform = profile.resampled()
    dx = uniform.dx
    n_samples = uniform.x.size
    if segment_length_m is None:
        nperseg = 2 ** int(np.floor(np.log2(max(n_samples / 8.0, 1.0))))
        nperseg = min(n_samples, max(nperseg, 256))
    else:
        nperseg = int(round(segment_length_m / dx))
        if not 8 <= nperseg <= n_samples:
            raise ValueError(
                f"segment of {segment_length_m} m = {nperseg} samples; need 8 .. {n_samples}"
            )
    opts = {
        "fs": 1.0 / dx,
        "window": "hann",
        "nperseg": nperseg,
        "noverlap": nperseg // 2,
        "detrend": "linear",
    }
    from scipy import signal  # imported here: a simulation never needs it (slow import)

    n, g_left = signal.welch(uniform.left, **opts)
    _, g_right = signal.welch(uniform.right, **opts)
    _, g_cross = signal.csd(uniform.left, uniform.right, **opts)
    denom = g_left * g_right
    with np.errstate(invalid="ignore", divide="ignore"):
        coherence = np.where(denom > 0, np.abs(g_cross) ** 2 / denom, np.nan)
    n_segments = 1 + (n_samples - nperseg) // (nperseg - nperseg // 2)
    keep = slice(1, None)
    return ProfilePSD(
        n=n[keep],
        left=g_left[keep],
        right=g_right[keep],
        coherence=coherence[keep],
        segment_length_m=nperseg * dx,
        n_segments=n_segments,
        dx_m=dx,
        meta={"profile": profile.name, "window": "hann", "overlap": 0.5, "detrend": "linear"},
    )


# -- IRI -----------------------------------------------------------------------------------
GOLDEN_CAR = {"k1": 653.0, "k2": 63.3, "c": 6.0, "mu": 0.15}
"""Sayers' golden-car parameters per unit sprung mass: tyre stiffness k1 [s^-2],
suspension stiffness k2 [s^-2], suspension damping c [s^-1], mass ratio mu [-]."""

IRI_SPEED_KMH = 80.0
"""Simulated speed of the IRI quarter car [km/h]."""

IRI_BASE_LENGTH_M = 0.25
"""Base length of the moving average applied to the profile before the quarter car [m]."""

IRI_INIT_LENGTH_M = 11.0
"""Length whose mean slope initialises the quarter car [m] (0.5 s at 80 km/h)."""


def golden_car_matrices(dt_s: float) -> tuple[np.ndarray, np.ndarray]:
    """State-transition matrix and slope-input vector of the golden car over ``dt_s`` [s].

    State (sprung, sprung rate, unsprung, unsprung rate) in the slope formulation of ASTM
    E1926; ``z_next = ST z + PR * slope``.
    """
    k1, k2, c, mu = (GOLDEN_CAR[key] for key in ("k1", "k2", "c", "mu"))
    a = np.array(
        [
            [0.0, 1.0, 0.0, 0.0],
            [-k2, -c, k2, c],
            [0.0, 0.0, 0.0, 1.0],
            [k2 / mu, c / mu, -(k1 + k2) / mu, -c / mu],
        ]
    )
    b = np.array([0.0, 0.0, 0.0, k1 / mu])
    from scipy import linalg  # only here: not with vbisim.road (a run's preflight imports it)

    st = linalg.expm(a * dt_s)
    pr = np.linalg.solve(a, (st - np.eye(4)) @ b)
    return st, pr


def iri_of_track(elevation_m, dx_m: float) -> float:
    """IRI [m/km] of one uniformly sampled track (elevations [m], spacing ``dx_m`` [m])."""
    y = np.asarray(elevation_m, dtype=float)
    if y.size * dx_m <= IRI_INIT_LENGTH_M:
        raise ValueError(
            f"IRI needs more than {IRI_INIT_LENGTH_M} m of profile, got {y.size * dx_m:.2f} m"
        )
    base = 1 if dx_m > IRI_BASE_LENGTH_M else max(1, int(round(IRI_BASE_LENGTH_M / dx_m)))
    slope = (y[base:] - y[:-base]) / (base * dx_m)
    i_init = int(round(IRI_INIT_LENGTH_M / dx_m))
    s0 = (y[i_init] - y[0]) / (i_init * dx_m)
    st, pr = golden_car_matrices(dx_m / kmh_to_ms(IRI_SPEED_KMH))
    (a11, a12, a13, a14), (a21, a22, a23, a24), (a31, a32, a33, a34), (a41, a42, a43, a44) = (
        st.tolist()
    )
    p1, p2, p3, p4 = pr.tolist()
    z1, z2, z3, z4 = s0, 0.0, s0, 0.0
    total = 0.0
    for s in slope.tolist():
        z1, z2, z3, z4 = (
            a11 * z1 + a12 * z2 + a13 * z3 + a14 * z4 + p1 * s,
            a21 * z1 + a22 * z2 + a23 * z3 + a24 * z4 + p2 * s,
            a31 * z1 + a32 * z2 + a33 * z3 + a34 * z4 + p3 * s,
            a41 * z1 + a42 * z2 + a43 * z3 + a44 * z4 + p4 * s,
        )
        total += abs(z1 - z3)
    return float(1000.0 * total / slope.size)


@dataclass(frozen=True)
class IRISummary:
    """IRI of both tracks [m/km] over ``length_m`` [m]."""

    left_m_km: float
    right_m_km: float
    length_m: float

    @property
    def mean_m_km(self) -> float:
        """Mean of the two tracks' IRI [m/km]."""
        return 0.5 * (self.left_m_km + self.right_m_km)


def iri(profile: RoadProfile) -> IRISummary:
    """International Roughness Index of each track [m/km] (module docstring).

    Non-uniform profiles are interpolated onto their mean spacing first.
    """
    uniform = profile.resampled()
    return IRISummary(
        left_m_km=iri_of_track(uniform.left, uniform.dx),
        right_m_km=iri_of_track(uniform.right, uniform.dx),
        length_m=uniform.length,
    )
