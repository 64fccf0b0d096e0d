"""Units: the one home of every conversion factor of the project. Everything inside is SI.

The library works in SI (m, s, kg, N, rad, Hz); a value in another unit appears only at the
edges (a config's ``speed_kmh``, a report's kN, the paper's printed units in the reference
catalogue), and its conversion goes through this module: the km/h factor
:data:`KMH_PER_M_S`, the helpers :func:`kmh_to_ms` / :func:`ms_to_kmh` / :func:`n_to_kn`, and
:func:`convert` between the units the reference catalogue and digitised curves use
(docs/architecture.md, Conventions).

Examples
--------
>>> kmh_to_ms(36.0)
10.0
>>> ms_to_kmh(25.0)
90.0
>>> convert(4760.0, "kN/m", "N/m")
4760000.0
>>> convert(1.0, "kN", "m")
Traceback (most recent call last):
...
ValueError: cannot convert 'kN' to 'm': different dimensions
"""

from __future__ import annotations

G = 9.81
"""Gravitational acceleration [m/s^2] (the value used by the paper's peers, VBI-2D)."""

KMH_PER_M_S = 3.6
"""Kilometres per hour in one metre per second [km/h per m/s]."""


def kmh_to_ms(speed_kmh: float) -> float:
    """Convert a speed in [km/h] to [m/s]."""
    return speed_kmh / KMH_PER_M_S


def ms_to_kmh(speed_ms: float) -> float:
    """Convert a speed in [m/s] to [km/h]."""
    return speed_ms * KMH_PER_M_S


def n_to_kn(force_n):
    """Convert a force in [N] to [kN]."""
    return force_n / 1000.0


#: Factor from each unit to its SI counterpart (value_SI = value * factor).
UNIT_TO_SI = {
    "1": 1.0,
    "": 1.0,
    "N": 1.0,
    "kN": 1e3,
    "kg": 1.0,
    "t": 1e3,
    "m": 1.0,
    "mm": 1e-3,
    "s": 1.0,
    "ms": 1e-3,
    "Hz": 1.0,
    "km/h": 1.0 / KMH_PER_M_S,
    "m/s": 1.0,
    "N/m": 1.0,
    "kN/m": 1e3,
    "N s/m": 1.0,
    "kN s/m": 1e3,
    "m/s^2": 1.0,
    "gal": 1e-2,
    "m^3": 1.0,
    "cycle/m": 1.0,
    "N^2/Hz": 1.0,
    "kN^2/Hz": 1e6,
    "kN^2": 1e6,
    "N^2": 1.0,
    "m^2/Hz": 1.0,
    "mm^2/Hz": 1e-6,
    "m^2": 1.0,
    "mm^2": 1e-6,
    "strain": 1.0,
    "microstrain": 1e-6,
}
#: Units of the same physical dimension (only conversions within a group are allowed).
UNIT_GROUPS = (
    {"N", "kN"},
    {"kg", "t"},
    {"m", "mm"},
    {"s", "ms"},
    {"km/h", "m/s"},
    {"N/m", "kN/m"},
    {"N s/m", "kN s/m"},
    {"m/s^2", "gal"},
    {"N^2/Hz", "kN^2/Hz"},
    {"N^2", "kN^2"},
    {"m^2/Hz", "mm^2/Hz"},
    {"m^2", "mm^2"},
    {"strain", "microstrain"},
    {"1", ""},
)


#: Catalogue units that mean "dimensionless": shown as no unit at all, never as ``-``.
DIMENSIONLESS = ("1", "-", "")


def unit_label(unit: str | None) -> str:
    """The unit as shown after a number: ``""`` for a dimensionless quantity.

    >>> unit_label("Hz"), unit_label("-"), unit_label(None)
    ('Hz', '', '')
    """
    unit = (unit or "").strip()
    return "" if unit in DIMENSIONLESS else unit


def convert(value, from_unit: str, to_unit: str):
    """Convert ``value`` [from_unit] to [to_unit] (scalars or arrays).

    Only the units of :data:`UNIT_TO_SI` are known (kN, km/h, kN/m, kN s/m, mm,
    microstrain, kN^2/Hz ...); an unknown unit, or two units of different dimensions,
    raises ``ValueError``.

    Examples
    --------
    >>> round(convert(90.0, "km/h", "m/s"), 12)
    25.0
    >>> convert([1.0, 2.5], "kN", "N").tolist()
    [1000.0, 2500.0]
    """
    import numpy as np  # here, so that importing the unit module costs nothing at start-up

    if from_unit == to_unit:
        return value
    for unit in (from_unit, to_unit):
        if unit not in UNIT_TO_SI:
            raise ValueError(f"unknown unit {unit!r}; known: {sorted(UNIT_TO_SI)}")
    if not any(from_unit in group and to_unit in group for group in UNIT_GROUPS):
        raise ValueError(f"cannot convert {from_unit!r} to {to_unit!r}: different dimensions")
    factor = UNIT_TO_SI[from_unit] / UNIT_TO_SI[to_unit]
    return np.asarray(value, dtype=float) * factor if np.ndim(value) else float(value) * factor
