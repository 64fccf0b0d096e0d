"""ISO 8608 road roughness: PSD law, classes, left/right coherence and synthesis.

The paper (Kawatani & Kim 2001, Section 3) drives its models with two measured profiles, SCR
and UER, and classifies them by comparing their PSD curves with an ISO proposal of 1971
(Figs. 7-8, "very smooth" and "smooth"). Those profiles are not available, so this module
synthesises two-track profiles with the displacement PSD of ISO 8608::

    Gd(n) = Gd(n0) (n / n0)^(-w),    n0 = 0.1 cycle/m,  w = 2 (default)

Gd is the one-sided displacement PSD [m^3] (m^2 per cycle/m), n the spatial frequency
[cycle/m]. The classes A..H are given by their geometric-mean Gd(n0) values (A = 16e-6 m^3,
x4 per class); a class spans a factor 2 either side of its mean (A < 32e-6 <= B < 128e-6 ...).
The paper's 1971 ISO draft used other class names and limits; no conversion is attempted.

Synthesis
---------
Random-phase harmonic superposition with deterministic amplitudes (Shinozuka's spectral
representation, as used for road profiles by e.g. Cebon 1999)::

    r(x) = sum_k A_k cos(2 pi n_k x + phi_k),   n_k = k / L_p,  A_k^2 / 2 = integral of Gd
                                                                 over the bin of n_k

The harmonics lie on the grid of a fixed period ``L_p`` (``period_m``, default 4096 m) and
only those inside the band [n_min, n_max] carry power; each bin's power is the exact integral
of Gd(n) over the part of the bin inside the band, so the variance of a full period equals
the theoretical variance Gd(n0) n0^w * integral n^-w dn to round-off. The phases come from
``numpy.random.default_rng(seed)`` in a fixed order (left phases, then the left/right phase
differences), so a seed defines one road as a function of the absolute abscissa x: the same
seed gives the same elevations whatever the sample spacing or the requested window (as long
as the window is shorter than ``L_p``; a longer window doubles ``L_p`` until it fits, which
changes the realisation and is recorded in ``meta``). Sampling is one inverse FFT over the
period; if ``L_p / dx`` is not an integer the spacing is reduced to ``L_p / ceil(L_p / dx)``
(a relative change below dx / L_p, recorded as ``meta["dx_m"]``).

Deterministic amplitudes make every realisation carry the target variance exactly; the price
is that the profile is Gaussian only in the limit of many harmonics (the amplitude of each
harmonic does not fluctuate from seed to seed as a Gaussian process would).

Left/right coherence
--------------------
Both tracks use the same amplitudes A_k, so each keeps the target PSD exactly. The right
track's phase is ``phi_k + delta_k`` with ``delta_k`` uniform on ``[-a_k, a_k]`` and
``sin(a_k) / a_k = rho_k = sqrt(c(n_k))``. Then the expected cross-spectrum is
``rho(n) Gd(n)`` (real: no mean phase shift) and the coherence |S_lr|^2 / (S_ll S_rr) is
``c(n)``. Limits: ``c = 1`` gives ``a = 0``, identical tracks; ``c = 0`` gives ``a = pi``,
independent uniform phases, i.e. independent tracks. ``c`` may be a constant, a function of
n, or ``"isotropic"``: the coherence of two parallel lines a track width B apart on a
homogeneous isotropic surface whose profiles have the ISO 8608 PSD (Dodds & Robson 1973)::

    rho(n) = 2 / Gamma(w/2) * (z/2)^(w/2) * K_{w/2}(z),   z = 2 pi n B,   c = rho^2

(for w = 2, rho = z K_1(z)). It follows from the 2-D spectrum S(kappa) ~ kappa^-(w+1) whose
line integral is Gd(n) ~ n^-w; ``tests/road`` checks it against that integral numerically.
Long wavelengths are then almost identical on both tracks and short ones independent.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import lru_cache

import numpy as np

from vbisim.road.profile import RoadProfile

N0_CYCLE_M = 0.1
"""ISO 8608 reference spatial frequency n0 [cycle/m]."""

DEFAULT_WAVINESS = 2.0
"""ISO 8608 waviness w [-] of the simplified PSD law."""

DEFAULT_N_MIN = 0.011
"""Default lower band edge [cycle/m] (ISO 8608 classification range, 90 m wavelength)."""

DEFAULT_N_MAX = 2.83
"""Default upper band edge [cycle/m] (ISO 8608 classification range, 0.35 m wavelength)."""

DEFAULT_DX_M = 0.05
"""Default sample spacing of generated profiles [m] (Nyquist 10 cycle/m)."""

DEFAULT_PERIOD_M = 4096.0
"""Default synthesis period L_p [m]: the realisation repeats after this distance."""

DEFAULT_TRACK_WIDTH_M = 2.0
"""Default distance between the wheel tracks [m] for the isotropic coherence model (the
paper's trucks have 2 lambda_y = 2.08 m (7-DOF) and 1.80 m (8-DOF), Table 2)."""

CLASS_LETTERS = "ABCDEFGH"

ISO8608_CLASSES: dict[str, tuple[float, float, float]] = {
    letter: (
        0.0 if i == 0 else 16e-6 * 4.0**i / 2.0,
        16e-6 * 4.0**i,
        math.inf if letter == "H" else 16e-6 * 4.0**i * 2.0,
    )
    for i, letter in enumerate(CLASS_LETTERS)
}
"""ISO 8608 classes: letter -> (lower limit, geometric mean, upper limit) of Gd(n0) [m^3]
at n0 = 0.1 cycle/m. A = 16e-6 m^3, x4 per class; limits a factor 2 from the mean; A starts
at 0 and H is open-ended."""


# -- PSD law and classes ---------------------------------------------------------------------
def iso8608_psd(n, gd_n0_m3: float, waviness: float = DEFAULT_WAVINESS) -> np.ndarray:
    """Displacement PSD Gd(n) = Gd(n0) (n/n0)^-w [m^3] at spatial frequency ``n`` [cycle/m]."""
    n = np.asarray(n, dtype=float)
    return gd_n0_m3 * (n / N0_CYCLE_M) ** (-waviness)


def iso8608_gd_n0(iso_class: str) -> float:
    """Geometric-mean Gd(n0) [m^3] of an ISO 8608 class letter ``"A"`` .. ``"H"``."""
    key = str(iso_class).strip().upper()
    if key not in ISO8608_CLASSES:
        raise ValueError(f"ISO 8608 class must be one of {CLASS_LETTERS}, got {iso_class!r}")
    return ISO8608_CLASSES[key][1]


def iso8608_class(gd_n0_m3: float) -> str:
    """ISO 8608 class letter of a roughness level Gd(n0) [m^3] (lower limit inclusive).

    To classify a profile, fit its level first: ``profile_psd(p).iso_class("left")``.
    """
    g = float(gd_n0_m3)
    if not math.isfinite(g) or g < 0.0:
        raise ValueError(f"Gd(n0) must be finite and >= 0 m^3, got {gd_n0_m3!r}")
    for letter in CLASS_LETTERS:
        if g < ISO8608_CLASSES[letter][2]:
            return letter
    return "H"


def band_integral(n_lo, n_hi, gd_n0_m3: float, waviness: float = DEFAULT_WAVINESS) -> np.ndarray:
    """Integral of Gd(n) from ``n_lo`` to ``n_hi`` [m^2] (closed form of the power law)."""
    n_lo = np.asarray(n_lo, dtype=float)
    n_hi = np.asarray(n_hi, dtype=float)
    scale = gd_n0_m3 * N0_CYCLE_M**waviness
    if abs(waviness - 1.0) < 1e-12:
        return scale * np.log(n_hi / n_lo)
    p = 1.0 - waviness
    return scale * (n_hi**p - n_lo**p) / p


def iso8608_variance(
    gd_n0_m3: float,
    waviness: float = DEFAULT_WAVINESS,
    n_min: float = DEFAULT_N_MIN,
    n_max: float = DEFAULT_N_MAX,
) -> float:
    """Theoretical variance [m^2] of one track over the band [n_min, n_max] [cycle/m]:
    Gd(n0) n0^w * integral n^-w dn; for w = 2, Gd(n0) n0^2 (1/n_min - 1/n_max)."""
    return float(band_integral(n_min, n_max, gd_n0_m3, waviness))


# -- coherence ------------------------------------------------------------------------------
CoherenceSpec = float | str | Callable[[np.ndarray], np.ndarray]


def isotropic_coherency(n, track_width_m: float, waviness: float = DEFAULT_WAVINESS) -> np.ndarray:
    """Left/right coherency rho(n) [-] of an isotropic surface (Dodds & Robson 1973).

    ``rho = 2/Gamma(w/2) (z/2)^(w/2) K_{w/2}(z)`` with ``z = 2 pi n B``; the coherence is
    ``rho**2``. ``n`` [cycle/m], ``track_width_m`` = B [m], ``waviness`` = w > 0.
    """
    if waviness <= 0:
        raise ValueError("the isotropic coherence model needs waviness w > 0")
    if track_width_m < 0:
        raise ValueError(f"track width must be >= 0 m, got {track_width_m}")
    z = 2.0 * np.pi * np.asarray(n, dtype=float) * track_width_m
    nu = 0.5 * waviness
    rho = np.ones_like(z)
    pos = z > 0
    from scipy import special  # imported by the synthesis only, not with vbisim.road

    with np.errstate(under="ignore"):
        rho[pos] = 2.0 / special.gamma(nu) * (0.5 * z[pos]) ** nu * special.kv(nu, z[pos])
    return np.clip(np.nan_to_num(rho, nan=0.0), 0.0, 1.0)


def coherence_function(
    coherence: CoherenceSpec,
    track_width_m: float = DEFAULT_TRACK_WIDTH_M,
    waviness: float = DEFAULT_WAVINESS,
) -> Callable[[np.ndarray], np.ndarray]:
    """The squared left/right coherence c(n) [-] as a function of n [cycle/m].

    ``coherence``: a constant in [0, 1], ``"isotropic"`` (uses ``track_width_m`` [m] and
    ``waviness``), ``"identical"`` (1) / ``"independent"`` (0), or a callable n -> c(n).
    """
    if isinstance(coherence, str):
        key = coherence.strip().lower()
        try:
            number = float(key)
        except ValueError:
            number = None
        if number is not None:
            return coherence_function(number, track_width_m, waviness)
        if key == "isotropic":
            return lambda n: isotropic_coherency(n, track_width_m, waviness) ** 2
        if key == "identical":
            return lambda n: np.ones_like(np.asarray(n, dtype=float))
        if key == "independent":
            return lambda n: np.zeros_like(np.asarray(n, dtype=float))
        raise ValueError(
            "coherence must be a number in [0, 1], 'isotropic', 'identical', 'independent' "
            f"or a function of n, got {coherence!r}"
        )
    if callable(coherence):
        return coherence
    c = float(coherence)
    if not 0.0 <= c <= 1.0:
        raise ValueError(f"coherence must lie in [0, 1], got {coherence!r}")
    return lambda n: np.full_like(np.asarray(n, dtype=float), c)


_A_GRID = np.linspace(0.0, np.pi, 200_001)
_SINC_GRID = np.sinc(_A_GRID / np.pi)  # sin(a)/a, decreasing from 1 to 0


def phase_spread_for_coherency(rho) -> np.ndarray:
    """Half-width a [rad] of the uniform phase difference with E[cos delta] = sin(a)/a = rho.

    ``rho`` in [0, 1]; rho = 1 gives a = 0 (identical), rho = 0 gives a = pi (independent).
    """
    rho = np.clip(np.asarray(rho, dtype=float), 0.0, 1.0)
    return np.interp(rho, _SINC_GRID[::-1], _A_GRID[::-1])


# -- synthesis ------------------------------------------------------------------------------
def _resolve_level(iso_class: str | None, gd_n0_m3: float | None) -> float:
    if (iso_class is None) == (gd_n0_m3 is None):
        raise ValueError("give exactly one of iso_class (letter) or gd_n0_m3 (Gd(n0) in m^3)")
    if iso_class is not None:
        return iso8608_gd_n0(iso_class)
    g = float(gd_n0_m3)
    if not math.isfinite(g) or g < 0.0:
        raise ValueError(f"gd_n0_m3 must be finite and >= 0, got {gd_n0_m3!r}")
    return g


def _harmonics(
    period_m: float, n_min: float, n_max: float, gd_n0_m3: float, waviness: float
) -> tuple[np.ndarray, np.ndarray]:
    """Indices k and amplitudes A_k [m] of the band's harmonics on the grid n_k = k/period."""
    dn = 1.0 / period_m
    k = np.arange(max(1, math.floor(n_min / dn + 0.5)), math.floor(n_max / dn + 0.5) + 1)
    lo = np.maximum((k - 0.5) * dn, n_min)
    hi = np.minimum((k + 0.5) * dn, n_max)
    power = np.where(hi > lo, band_integral(lo, np.maximum(hi, lo), gd_n0_m3, waviness), 0.0)
    return k, np.sqrt(2.0 * power)


def _seedless(
    period: float,
    n_min: float,
    n_max: float,
    gd_n0_m3: float,
    waviness: float,
    coherence: CoherenceSpec,
    track_width_m: float,
    cached: bool = True,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(k, A_k, a_k)``: the harmonics' indices and amplitudes [m] (:func:`_harmonics`) and
    the half-widths a_k [rad] of their left/right phase differences (module docstring), the
    part of a realisation that does not depend on the seed.

    ``cached``: kept per process for a coherence given by name or number (the Bessel
    functions of the isotropic model cost more than the rest of a realisation); a callable
    coherence is evaluated every time. The arrays are read-only.
    """
    if cached and not callable(coherence):
        try:
            return _seedless_cached(
                period, n_min, n_max, gd_n0_m3, waviness, coherence, track_width_m
            )
        except TypeError:  # an unhashable argument: computed below, not kept
            pass
    c_of_n = coherence_function(coherence, track_width_m, waviness)
    k, amplitude = _harmonics(period, n_min, n_max, gd_n0_m3, waviness)
    c = np.clip(np.asarray(c_of_n(k / period), dtype=float), 0.0, 1.0)
    spread = phase_spread_for_coherency(np.sqrt(c))
    for a in (k, amplitude, spread):
        a.setflags(write=False)
    return k, amplitude, spread


@lru_cache(maxsize=32, typed=True)
def _seedless_cached(period, n_min, n_max, gd_n0_m3, waviness, coherence, track_width_m):
    return _seedless(
        period, n_min, n_max, gd_n0_m3, waviness, coherence, track_width_m, cached=False
    )


def _sum_harmonics(
    i_grid: np.ndarray, n_fft: int, k: np.ndarray, amplitude: np.ndarray, phase: np.ndarray
) -> np.ndarray:
    """sum_k A_k cos(2 pi k i / n_fft + phase_k) at the integers ``i_grid`` (one inverse FFT
    of the period, sampled with wrap-around)."""
    spectrum = np.zeros(n_fft // 2 + 1, dtype=complex)
    spectrum[k] = 0.5 * n_fft * amplitude * np.exp(1j * phase)
    from scipy import fft as sp_fft  # imported by the synthesis only, not with vbisim.road

    one_period = sp_fft.irfft(spectrum, n=n_fft)
    return one_period[np.mod(i_grid, n_fft)]


def iso8608(
    x_start: float,
    x_end: float,
    *,
    iso_class: str | None = None,
    gd_n0_m3: float | None = None,
    waviness: float = DEFAULT_WAVINESS,
    n_min: float = DEFAULT_N_MIN,
    n_max: float = DEFAULT_N_MAX,
    dx: float = DEFAULT_DX_M,
    seed: int = 0,
    coherence: CoherenceSpec = "isotropic",
    track_width_m: float = DEFAULT_TRACK_WIDTH_M,
    period_m: float = DEFAULT_PERIOD_M,
    name: str | None = None,
) -> RoadProfile:
    """Two-track ISO 8608 random profile covering [x_start, x_end] [m].

    Parameters
    ----------
    x_start, x_end : covered range [m]; samples lie on multiples of ``dx`` (absolute grid),
        the first at or before ``x_start`` and the last at or after ``x_end``.
    iso_class, gd_n0_m3 : roughness level, exactly one of: a class letter (its geometric
        mean, A = 16e-6 m^3) or Gd(n0) [m^3] at n0 = 0.1 cycle/m.
    waviness : w [-] in Gd(n) = Gd(n0)(n/n0)^-w.
    n_min, n_max : band [cycle/m]; no power outside it. ``n_max`` must lie below the Nyquist
        frequency 1/(2 dx).
    dx : sample spacing [m]; reduced to ``period_m / ceil(period_m / dx)`` if it does not
        divide the period.
    seed : seed of ``numpy.random.default_rng``; same seed and parameters, same road.
    coherence : squared left/right coherence c(n): number in [0, 1], ``"isotropic"``,
        ``"identical"``, ``"independent"`` or a callable of n (module docstring).
    track_width_m : wheel-track distance B [m] of the isotropic model.
    period_m : synthesis period L_p [m] (harmonic spacing 1/L_p cycle/m).

    Implements the ISO 8608 PSD law; the paper's measured SCR/UER profiles (Figs. 5-8) are
    not available, which is why a synthetic stand-in is needed at all.

    References
    ----------
    .. [1] ISO 8608:2016, Mechanical vibration - Road surface profiles - Reporting of measured
       data. International Organization for Standardization, Geneva.
    .. [2] M. Shinozuka and C.-M. Jan, "Digital simulation of random processes and its
       applications", Journal of Sound and Vibration 25(1):111-128 (1972).
    .. [3] D. Cebon, Handbook of Vehicle-Road Interaction, Swets & Zeitlinger, Lisse (1999).
    .. [4] C. J. Dodds and J. D. Robson, "The description of road surface roughness", Journal
       of Sound and Vibration 31(2):175-183 (1973) (the isotropic left/right coherence).
    """
    gd = _resolve_level(iso_class, gd_n0_m3)
    if not (dx > 0 and math.isfinite(dx)):
        raise ValueError(f"dx must be > 0 m, got {dx}")
    if not 0 < n_min < n_max:
        raise ValueError(f"need 0 < n_min < n_max [cycle/m], got {n_min}, {n_max}")
    nyquist = 0.5 / dx
    if n_max >= nyquist:
        raise ValueError(
            f"dx = {dx} m resolves n up to {nyquist:.4g} cycle/m, below n_max = {n_max} "
            f"cycle/m; use dx < {0.5 / n_max:.4g} m or a lower n_max"
        )
    if not x_end > x_start:
        raise ValueError(f"need x_end > x_start, got {x_start}, {x_end}")
    period = float(period_m)
    n_fft = math.ceil(period / dx - 1e-9)
    dx = period / n_fft
    i_lo = math.floor(x_start / dx + 1e-9)
    i_hi = math.ceil(x_end / dx - 1e-9)
    while i_hi - i_lo >= n_fft:
        period, n_fft = 2.0 * period, 2 * n_fft
    k, amplitude, spread = _seedless(
        period, n_min, n_max, gd, waviness, coherence, track_width_m, cached=True
    )
    rng = np.random.default_rng(seed)
    phase_left = rng.uniform(0.0, 2.0 * np.pi, k.size)
    unit = rng.uniform(-1.0, 1.0, k.size)
    phase_right = phase_left + spread * unit

    i_grid = np.arange(i_lo, i_hi + 1)
    left = _sum_harmonics(i_grid, n_fft, k, amplitude, phase_left)
    right = _sum_harmonics(i_grid, n_fft, k, amplitude, phase_right)
    level = iso8608_class(gd)
    coherence_label = coherence if isinstance(coherence, (str, int, float)) else "callable"
    meta = {
        "generator": "iso8608",
        "method": "random-phase harmonic superposition, deterministic bin-integrated amplitudes",
        "gd_n0_m3": gd,
        "iso_class": level,
        "iso_class_given": iso_class is not None,
        "waviness": waviness,
        "n0_cycle_m": N0_CYCLE_M,
        "n_min_cycle_m": n_min,
        "n_max_cycle_m": n_max,
        "dx_m": dx,
        "seed": seed,
        "coherence": coherence_label,
        "track_width_m": track_width_m,
        "period_m": period,
        "n_harmonics": int(k.size),
        "variance_theory_m2": iso8608_variance(gd, waviness, n_min, n_max),
    }
    return RoadProfile(i_grid * dx, left, right, name or f"iso8608-{level}-seed{seed}", meta)
