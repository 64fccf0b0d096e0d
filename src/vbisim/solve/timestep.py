"""The time step: advice on a given step, and a step chosen from the frequencies that matter.

Newmark-beta (Section 2 of the paper; ``vbisim.solve.newmark``) with ``gamma >= 1/2`` and
``2 beta >= gamma`` is unconditionally stable: any step gives a bounded solution, and a step
that is coarse for a high retained mode costs accuracy in that mode only (its period is
lengthened by about ``(omega dt)^2 / 12`` for the average-acceleration rule, and it is barely
excited when its period is shorter than the time the load takes to change). So a coarse step
is *advice*, never a refusal: :func:`time_step_advice` names the under-resolved modes and how
much of the bridge's static midspan response they carry. Only a conditionally stable choice
(``2 beta < gamma``) beyond its stability limit ``omega dt <= 1 / sqrt(gamma / 2 - beta)``
(undamped) is refused, because there the whole solution diverges.

:func:`auto_time_step` picks a step from the frequencies a crossing actually excites: every
vehicle mode, the bridge modes up to a cut-off, and the highest frequency at which the road
profile has content at the crossing speed (``v n_max`` for a band-limited random road,
``v / wavelength`` for a sine, the profile's sampling Nyquist ``v / (2 dx)`` otherwise).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

#: Default minimum steps per period of the highest frequency that matters. Newmark's period
#: error is about (omega dt)^2 / 12: 0.8 % at 20 steps per period.
STEPS_PER_PERIOD = 20.0
#: Default cut-off [Hz] above which bridge modes do not set the automatic step (the paper's
#: spectra, Figs. 24-29, end below 25 Hz; girder modes above ~30 Hz carry a small share of the
#: midspan response of these bridges: see the advice's static share).
AUTO_BRIDGE_CUTOFF_HZ = 30.0
#: The automatic step is never coarser than this [s].
AUTO_MAX_DT_S = 5e-3


class TimeStepError(ValueError):
    """A conditionally stable Newmark rule with a step beyond its stability limit."""


@dataclass(frozen=True)
class TimeStepAdvice:
    """What a time step resolves.

    Attributes
    ----------
    dt_s : float
        The step [s].
    auto : bool
        True when the step was chosen by :func:`auto_time_step`.
    limit_hz : float
        Highest frequency resolved with ``steps_per_period`` steps per period [Hz].
    under_resolved : list of (str, float)
        ``(label, frequency [Hz])`` of retained modes above ``limit_hz`` (``bridge mode 31``,
        ``vehicle front_hop``).
    static_share : float
        Share of the bridge's static midspan deflection (deck centre line, a unit load at
        midspan) carried by the under-resolved bridge modes [-]; 0 without a bridge.
    reason : str
        For an automatic step: which frequency set it.
    """

    dt_s: float
    auto: bool
    limit_hz: float
    under_resolved: list = field(default_factory=list)
    static_share: float = 0.0
    reason: str = ""

    @property
    def message(self) -> str:
        """One line for the user ('' when every retained mode is resolved)."""
        if not self.under_resolved:
            return ""
        names = ", ".join(f"{label} {f:.1f} Hz" for label, f in self.under_resolved[:4])
        more = len(self.under_resolved) - 4
        names += f" and {more} more" if more > 0 else ""
        return (
            f"time step {self.dt_s:.3g} s resolves frequencies up to {self.limit_hz:.1f} Hz; "
            f"{len(self.under_resolved)} retained mode(s) above it ({names}) lose accuracy "
            f"(unconditionally stable, so only those modes); they carry "
            f"{100 * self.static_share:.2f} % of the static midspan response"
        )


def is_unconditionally_stable(beta: float, gamma: float) -> bool:
    """Newmark-beta is unconditionally stable for ``gamma >= 1/2`` and ``2 beta >= gamma``."""
    return gamma >= 0.5 and 2.0 * beta >= gamma - 1e-15


def stability_limit_s(beta: float, gamma: float, f_max_hz: float) -> float:
    """Largest stable step [s] of a conditionally stable rule for the frequency ``f_max_hz``
    (undamped: ``omega dt <= 1 / sqrt(gamma / 2 - beta)``); ``inf`` if unconditionally stable."""
    if is_unconditionally_stable(beta, gamma):
        return math.inf
    return 1.0 / (math.sqrt(gamma / 2.0 - beta) * 2.0 * math.pi * f_max_hz)


def _bridge_static_shares(bridge) -> np.ndarray:
    """Per-mode share of the static midspan deflection under a unit midspan load [-]."""
    lo, hi = bridge.deck_y_range_m if hasattr(bridge, "deck_y_range_m") else (0.0, 0.0)
    y = 0.5 * (lo + hi)
    phi = np.asarray(bridge.modal_load(np.array([0.5 * bridge.span_m]), y), dtype=float)[0]
    flex = phi**2 / np.asarray(bridge.omega_rad_s, dtype=float) ** 2
    total = flex.sum()
    return flex / total if total > 0 else np.zeros_like(flex)


def _retained(vehicle_freq_hz, vehicle_labels, bridge):
    modes = [
        (f"vehicle {label}", float(f))
        for label, f in zip(vehicle_labels, vehicle_freq_hz, strict=True)
    ]
    if bridge is not None:
        modes += [(f"bridge mode {k + 1}", float(f)) for k, f in enumerate(bridge.freq_hz)]
    return modes


def time_step_advice(
    dt_s: float,
    vehicle_freq_hz,
    vehicle_labels,
    bridge=None,
    beta: float = 0.25,
    gamma: float = 0.5,
    steps_per_period: float = STEPS_PER_PERIOD,
    auto: bool = False,
    reason: str = "",
) -> TimeStepAdvice:
    """Advise on ``dt_s`` [s]; raise :class:`TimeStepError` only when it is unstable.

    Parameters
    ----------
    dt_s : float
        The step [s].
    vehicle_freq_hz, vehicle_labels : sequences
        The vehicle's natural frequencies [Hz] and their labels.
    bridge : modal bridge or None
        Supplies ``freq_hz``, ``omega_rad_s``, ``span_m`` and ``modal_load`` (Eq. 17).
    beta, gamma : float
        Newmark parameters.
    steps_per_period : float
        Steps per period that count as resolved (0: no advice, only the stability check).
    """
    if not (dt_s > 0 and math.isfinite(dt_s)):
        raise TimeStepError(f"time step must be a finite number > 0 s, got {dt_s}")
    modes = _retained(vehicle_freq_hz, vehicle_labels, bridge)
    if modes and not is_unconditionally_stable(beta, gamma):
        f_max = max(f for _, f in modes)
        limit = stability_limit_s(beta, gamma, f_max)
        if dt_s > limit:
            raise TimeStepError(
                f"Newmark beta={beta:g}, gamma={gamma:g} is only conditionally stable "
                f"(2 beta < gamma): dt_s <= {limit:.3g} s for the highest retained frequency "
                f"{f_max:.1f} Hz, got {dt_s:.3g} s (beta = 1/4, gamma = 1/2 is stable for any step)"
            )
    if steps_per_period <= 0 or not modes:
        return TimeStepAdvice(dt_s, auto, math.inf, [], 0.0, reason)
    limit_hz = 1.0 / (steps_per_period * dt_s)
    under = [(label, f) for label, f in modes if f > limit_hz * (1 + 1e-12)]
    share = 0.0
    if bridge is not None and any(label.startswith("bridge") for label, _ in under):
        shares = _bridge_static_shares(bridge)
        idx = [int(label.rsplit(" ", 1)[1]) - 1 for label, _ in under if label.startswith("bridge")]
        share = float(shares[idx].sum())
    return TimeStepAdvice(dt_s, auto, limit_hz, under, share, reason)


def road_content_hz(road, speed_m_s: float) -> tuple[float, str]:
    """Highest frequency [Hz] at which the road profile excites a wheel at ``speed_m_s``.

    Band-limited random roads (``meta["n_max_cycle_m"]``): ``v n_max``; a sine
    (``meta["wavelength_m"]``): ``v / wavelength``; a flat road: 0; any other sampled profile:
    the sampling Nyquist ``v / (2 dx)``.
    """
    meta = getattr(road, "meta", {}) or {}
    if meta.get("n_max_cycle_m"):
        return speed_m_s * float(meta["n_max_cycle_m"]), "road band n_max"
    if meta.get("wavelength_m"):
        return speed_m_s / float(meta["wavelength_m"]), "sine wavelength"
    left, right = np.asarray(road.left), np.asarray(road.right)
    if not (np.ptp(left) > 0 or np.ptp(right) > 0):
        return 0.0, "flat road"
    dx = float(np.median(np.diff(road.x)))
    return speed_m_s / (2.0 * dx), "profile sampling"


#: Mantissas of the automatic step (round numbers, at most 25 % apart).
NICE_MANTISSAS = (8.0, 6.0, 5.0, 4.0, 3.0, 2.5, 2.0, 1.5, 1.2, 1.0)


def _nice_floor(dt: float) -> float:
    """The largest of :data:`NICE_MANTISSAS` x 10^k not above ``dt``."""
    exp = math.floor(math.log10(dt))
    for mant in NICE_MANTISSAS:
        value = mant * 10.0**exp
        if value <= dt * (1 + 1e-12):
            return value
    return 10.0 ** (exp - 1) * NICE_MANTISSAS[0]  # pragma: no cover - unreachable


def auto_time_step(
    vehicle_freq_hz,
    bridge,
    road,
    speed_m_s: float,
    steps_per_period: float = STEPS_PER_PERIOD,
    bridge_cutoff_hz: float = AUTO_BRIDGE_CUTOFF_HZ,
    max_dt_s: float = AUTO_MAX_DT_S,
) -> tuple[float, str]:
    """A step [s] resolving every frequency that matters, and why.

    ``steps_per_period`` steps per period of the highest of: the vehicle's modes, the bridge's
    modes up to ``bridge_cutoff_hz`` [Hz], and :func:`road_content_hz`; rounded down to a round
    number (:data:`NICE_MANTISSAS` x 10^k s) and at most ``max_dt_s``.
    """
    steps = steps_per_period if steps_per_period > 0 else STEPS_PER_PERIOD
    candidates = [(float(f), "vehicle modes") for f in vehicle_freq_hz]
    if bridge is not None:
        kept = [float(f) for f in bridge.freq_hz if f <= bridge_cutoff_hz]
        candidates += [(f, f"bridge modes <= {bridge_cutoff_hz:g} Hz") for f in kept]
    f_road, why = road_content_hz(road, speed_m_s)
    candidates.append((f_road, why))
    f_max, reason = max(candidates, key=lambda c: c[0]) if candidates else (0.0, "")
    if f_max <= 0:
        return max_dt_s, "nothing to resolve"
    dt = min(max_dt_s, _nice_floor(1.0 / (steps * f_max)))
    return dt, f"{reason} ({f_max:.1f} Hz, {steps:g} steps per period)"


__all__ = [
    "AUTO_BRIDGE_CUTOFF_HZ",
    "STEPS_PER_PERIOD",
    "TimeStepAdvice",
    "TimeStepError",
    "auto_time_step",
    "is_unconditionally_stable",
    "road_content_hz",
    "stability_limit_s",
    "time_step_advice",
]
