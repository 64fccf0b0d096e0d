"""What a score is made of: statuses, :class:`Seeds`, :class:`ItemResult`, and the texts of
reference and simulated values that every report form shows, each with its unit (none for a
dimensionless quantity; docs/validation.md, Outputs)."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from validate.reference import Curve, ReferenceItem
from vbisim.units import unit_label

SCORED = "scored"
INVALID = "invalid"
NO_SIMULATED = "no simulated value"
NO_REFERENCE = "no reference data"
#: A seed-spread item whose seeds' central interval is wider than its own acceptance band
#: (2 x tolerance): the simulation cannot tell agreement from disagreement. Not counted.
INCONCLUSIVE = "inconclusive"
#: An item the case's inputs were fitted to (``role: calibration``): shown, never counted.
CALIBRATION = "calibration"
COUNTED = (SCORED, INVALID)


@dataclass(frozen=True)
class Seeds:
    """Simulated values of one quantity over several roughness seeds (one entry per seed)."""

    values: tuple

    def __init__(self, values: Iterable):
        object.__setattr__(self, "values", tuple(values))
        if not self.values:
            raise ValueError("Seeds needs at least one value")

    def __len__(self) -> int:
        return len(self.values)


@dataclass(frozen=True)
class ItemResult:
    """The score of one item: ``score`` in [0, 1] (None when not scored), with details.

    ``reference`` and ``simulated`` are display texts with units; ``unit`` is the item's unit
    as a label (``""`` when dimensionless); ``tolerance`` the acceptance band as text.
    """

    item_id: str
    kind: str
    role: str
    rule: str
    status: str
    score: float | None
    weight: float
    reference: str
    simulated: str
    detail: Mapping[str, Any] = field(default_factory=dict)
    message: str = ""
    source: str = ""
    quantity: str = ""
    unit: str = ""
    tolerance: str = ""

    @property
    def counted(self) -> bool:
        return self.status in COUNTED


# ----------------------------------------------------------------------------- texts


def with_unit(text: str, unit: str | None) -> str:
    label = unit_label(unit)
    return f"{text} {label}" if label and text else text


def _g(x: float | None, digits: int = 4) -> str:
    return "?" if x is None else f"{float(x):.{digits}g}"


def tolerance_text(item: ReferenceItem, detail: Mapping[str, Any] | None = None) -> str:
    """The acceptance band as text (``+-0.05 Hz``, ``+-10 %``), or ``""`` when the rule has
    none. The absolute band the score used (``detail["tolerance"]``) wins when present."""
    used = (detail or {}).get("tolerance")
    if isinstance(used, int | float):
        return "exact" if used == 0 else with_unit(f"+-{_g(used, 3)}", item.unit)
    tol, params = item.scoring.tolerance, item.scoring.params
    if tol is None:
        margin = item.scoring.rule == "comparison" and "margin" in params
        return f"margin {params['margin']:g}" if margin else ""
    parts = []
    if tol.abs is not None:
        parts.append(with_unit(f"+-{tol.abs:g}", item.unit))
    if tol.rel is not None:
        parts.append(f"+-{100 * tol.rel:g} %")
    if tol.resolution_multiple is not None and item.resolution is not None:
        parts.append(with_unit(f"+-{tol.resolution_multiple * item.resolution:g}", item.unit))
    return " or ".join(parts)


def _array_text(array: np.ndarray, unit: str, n_seeds: int | None = None) -> str:
    over = f" over {n_seeds} seeds" if n_seeds else f" ({array.size} values)"
    return with_unit(f"[{_g(array.min(), 3)}, {_g(array.max(), 3)}]", unit) + over


def _extent(y: np.ndarray, unit: str) -> str:
    return with_unit(f"[{_g(np.nanmin(y), 3)}, {_g(np.nanmax(y), 3)}]", unit)


def _is_number(value) -> bool:
    return isinstance(value, int | float | np.floating | np.integer)


def _is_xy(value) -> bool:
    return isinstance(value, tuple | list) and len(value) == 2 and np.ndim(value[0]) == 1


def _curve_y(value) -> np.ndarray:
    """The y values of a curve (a Curve or an (x, y) pair); TypeError for anything else."""
    if isinstance(value, Curve):
        return value.y
    if _is_xy(value):
        return np.asarray(value[1], dtype=float)
    raise TypeError("not a curve")


def _curve_text(y, unit: str) -> str:
    y = np.asarray(y, dtype=float)
    return f"curve ({y.size} points, y in {_extent(y, unit)})" if y.size else "curve (0 points)"


def describe_value(value: Any, unit: str | None = "", detail: Mapping | None = None) -> str:
    """A short text for a simulated value with its unit (reports); never raises.

    ``detail`` (the score's) adds what the score rests on: a trend's statistic, a range
    item's seed interval."""
    try:
        return _describe(value, unit_label(unit), detail or {})
    except (TypeError, ValueError, IndexError):
        return type(value).__name__


def _describe(value: Any, unit: str, detail: Mapping) -> str:
    if value is None:
        return ""
    if isinstance(detail.get("statistic"), str) and isinstance(detail.get("value"), float):
        seeds = f" (mean over {len(value)} seeds)" if isinstance(value, Seeds) else ""
        return f"{detail['statistic']} {_g(detail['value'], 3)}{seeds}"
    if isinstance(value, Seeds):
        return _describe_seeds(value, unit, detail)
    if isinstance(value, Curve):
        return _curve_text(value.y, unit)
    if isinstance(value, Mapping):
        return "; ".join(f"{k}: {_describe(v, unit, {})}" for k, v in value.items())
    if _is_number(value):
        return with_unit(_g(value), unit)
    if (
        isinstance(value, tuple)
        and len(value) == 2
        and all(isinstance(v, Seeds) or np.ndim(v) == 0 for v in value)
    ):
        return f"a = {_describe(value[0], unit, {})}, b = {_describe(value[1], unit, {})}"
    if _is_xy(value):
        return _curve_text(value[1], unit)
    array = np.ravel(np.asarray(value, dtype=float))
    return _array_text(array, unit) if array.size else "0 values"


def _describe_seeds(value: Seeds, unit: str, detail: Mapping) -> str:
    n = len(value)
    if "seed_interval" in detail and "seed_mean" not in detail:  # a range item
        lo, hi = detail["seed_interval"]
        return with_unit(f"[{_g(lo, 3)}, {_g(hi, 3)}]", unit) + f" (central interval of {n} seeds)"
    first = value.values[0]
    if all(_is_number(v) for v in value.values):
        array = np.asarray(value.values, dtype=float)
        return (
            with_unit(f"{_g(array.mean())} +- {_g(array.std(ddof=0), 2)}", unit)
            + f" ({n} seeds, range [{_g(array.min(), 3)}, {_g(array.max(), 3)}])"
        )
    if isinstance(first, Curve) or _is_xy(first):
        return f"{n} seeds of " + _describe(first, unit, {}) + " (first seed)"
    if isinstance(first, tuple) and len(first) == 2:
        a = Seeds([v[0] for v in value.values])
        b = Seeds([v[1] for v in value.values])
        return f"a = {_describe(a, unit, {})}; b = {_describe(b, unit, {})}"
    if isinstance(first, Mapping):
        channels = ", ".join(map(str, first))
        try:  # curves per channel: their pooled extent over seeds and channels
            ys = [_curve_y(c) for v in value.values for c in v.values()]
            points = {y.size for y in ys}
            size = f"{points.pop()} points" if len(points) == 1 else "curves"
            extent = _extent(np.concatenate(ys), unit)
            return f"{n} seeds x {len(first)} channels ({channels}), {size}, y in {extent}"
        except (TypeError, ValueError, IndexError):
            return f"{n} seeds of {{{channels}}}"
    array = np.concatenate([np.ravel(np.asarray(v, dtype=float)) for v in value.values])
    text = _array_text(array, unit, n)
    if isinstance(detail.get("fraction_in_range"), float):
        text += f" ({array.size} values, {100 * detail['fraction_in_range']:.0f} % inside)"
    return text
