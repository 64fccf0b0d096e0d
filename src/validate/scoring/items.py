"""Scoring one reference item: its simulated value -> an :class:`ItemResult`.

The simulated value's form depends on the item's rule:

================  ===========================================================================
rule              simulated value
================  ===========================================================================
scalar, range     a float [item unit], or :class:`Seeds` of floats (synthetic roughness);
                  for a figure item read per dataset: ``{channel: float | Seeds}``
range_set         an array of values (every dominant frequency ...), or :class:`Seeds` of them
trend             ``(x, y)`` arrays (or a :class:`~validate.reference.Curve`), or Seeds of them
comparison        ``(a, b)`` or ``{"a": a, "b": b}``; either side may be :class:`Seeds`
                  (paired seed by seed), or Seeds of pairs
curve rules       a Curve / ``(x, y)``, or ``{channel: Curve}`` for multi-dataset figures,
                  or Seeds of those
================  ===========================================================================

Seeds: scalars and ranges use the seed-spread rule (:func:`seed_spread_score`; range: the
seeds' central interval against the range); the other rules score each seed and average.

Statuses: :mod:`validate.scoring.results`; ``invalid`` (NaN, Inf, too few points) scores 0
and is counted, as ``scored`` is; the others are not.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict
from typing import Any

import numpy as np

from validate.reference import CURVE_RULES, Curve, DigitisedFile, ReferenceItem
from validate.reference.items import REDUCERS
from validate.scoring import curves as curve_scores
from validate.scoring.functions import (
    comparison_score,
    decay,
    range_score,
    range_set_score,
    scalar_score,
    seed_interval,
    seed_spread_score,
    trend_score,
    trend_statistic,
)
from validate.scoring.results import (
    CALIBRATION,
    INCONCLUSIVE,
    INVALID,
    NO_REFERENCE,
    NO_SIMULATED,
    SCORED,
    ItemResult,
    Seeds,
    describe_value,
    tolerance_text,
    unit_label,
)


class _Unscorable(Exception):
    """The value cannot be scored; the message says why (status ``invalid``)."""


class _Missing(Exception):
    """Data needed for the score are absent: ``args`` are the status and the message."""


# ----------------------------------------------------------------------------- item scoring


def _finite_float(value: Any, what: str) -> float:
    try:
        number = float(value)
    except (TypeError, ValueError) as error:
        raise _Unscorable(f"{what} is not a number: {value!r}") from error
    if not math.isfinite(number):
        raise _Unscorable(f"{what} is not finite ({number})")
    return number


def _as_xy(value: Any, what: str) -> tuple[np.ndarray, np.ndarray]:
    if isinstance(value, Curve):
        return value.x, value.y
    if isinstance(value, tuple | list) and len(value) == 2:
        x = np.asarray(value[0], dtype=float)
        y = np.asarray(value[1], dtype=float)
        if x.shape != y.shape or x.ndim != 1:
            raise _Unscorable(f"{what}: x and y must be 1-D arrays of equal length")
        return x, y
    raise _Unscorable(f"{what}: expected a Curve or an (x, y) pair, got {type(value).__name__}")


def reduce_curve(reducer: str, curve: Curve) -> float:
    """The reference scalar a figure item reads from a digitised curve."""
    value = REDUCERS[reducer](curve)
    if not math.isfinite(value):
        raise ValueError(f"reducer {reducer} gives a non-finite value")
    return value


def _figure_file(item: ReferenceItem, digitised: Mapping | None) -> DigitisedFile:
    name = item.figure_data.file
    if not digitised or name not in digitised:
        raise _Missing(NO_REFERENCE, f"digitised file {name} not present")
    return digitised[name].in_units(item.x_unit, item.unit)


def _reference_channels(item: ReferenceItem, file: DigitisedFile) -> dict[str, Curve]:
    """The datasets an item is scored on, by dataset name.

    A reducer item that names no datasets pools every dataset of the file into one curve
    (a scatter digitised in groups), returned under the key ``""``.
    """
    if len(file.datasets) > 1 and not item.figure_data.datasets and item.figure_data.reducer:
        pooled = Curve(
            np.concatenate([c.x for c in file.datasets.values()]),
            np.concatenate([c.y for c in file.datasets.values()]),
        )
        return {"": pooled}
    return dict(file.datasets)


def _match_channels(references: Mapping[str, Curve], simulated: Any):
    """Pairs (channel, reference, simulated) and the reference channels left without a value.

    A simulated value that is not a ``{channel: value}`` mapping pairs with a file holding one
    dataset (or a pooled one); a mapping is matched to the dataset names, case-insensitively.
    The channel of a single, unnamed pairing is ``None``.
    """
    if not isinstance(simulated, Mapping):
        if len(references) != 1:
            raise _Unscorable(
                f"the digitised file has datasets {list(references)}: pass {{channel: value}}"
            )
        return [(None, next(iter(references.values())), simulated)], []
    lookup = {str(k).strip().lower(): v for k, v in simulated.items()}
    pairs, missing = [], []
    for channel, reference in references.items():
        value = lookup.get(str(channel).strip().lower())
        if value is None:
            missing.append(channel)
        else:
            pairs.append((channel, reference, value))
    if not pairs and len(references) == 1 and len(simulated) == 1:
        # one curve on each side: pair them whatever their names
        return [(None, next(iter(references.values())), next(iter(simulated.values())))], []
    if not pairs:
        raise _Missing(NO_SIMULATED, f"no simulated value for any dataset {list(references)}")
    return pairs, missing


def _mean_over_seeds(value: Any, score_one) -> tuple[float, dict[str, Any]]:
    """Score each seed and average; the detail keeps the seeds' mean of each numeric detail
    (a trend's statistic, a comparison's operands) and the first seed's text details."""
    if isinstance(value, Seeds):
        results = [score_one(v) for v in value.values]
        scores = [r[0] for r in results]
        detail: dict[str, Any] = {}
        for key, first in results[0][1].items():
            values = [r[1].get(key) for r in results]
            if all(isinstance(v, int | float) and not isinstance(v, bool) for v in values):
                detail[key] = float(np.mean(values))
            elif isinstance(first, str):
                detail[key] = first
        detail.update({"n_seeds": len(scores), "seed_scores_min": float(np.min(scores))})
        return float(np.mean(scores)), detail
    return score_one(value)


def _score_scalar_value(item: ReferenceItem, reference: float, value: Any) -> tuple[float, dict]:
    tolerance = item.scoring.tolerance.absolute(reference, item.resolution)
    zero_at = item.scoring.zero_at
    if isinstance(value, Seeds):
        array = np.array([_finite_float(v, "seed value") for v in value.values])
        central = float(item.scoring.params.get("central", 0.9))
        lo, hi = seed_interval(array, central)
        score = seed_spread_score(array, reference, tolerance, zero_at, central)
        detail = {
            "reference": reference,
            "tolerance": tolerance,
            "seed_mean": float(array.mean()),
            "seed_interval": [lo, hi],
            "n_seeds": int(array.size),
        }
        if hi - lo > 2.0 * tolerance:
            detail["inconclusive"] = (
                f"seed interval [{lo:.4g}, {hi:.4g}] is wider than the acceptance band "
                f"+-{tolerance:.4g} around {reference:.4g}"
            )
        return score, detail
    simulated = _finite_float(value, "simulated value")
    score = scalar_score(simulated, reference, tolerance, zero_at)
    relative = (simulated - reference) / reference if reference != 0 else math.nan
    return score, {"reference": reference, "tolerance": tolerance, "relative_error": relative}


def _over_channels(item, value, digitised, score_one, unnamed: str):
    """A figure item: ``score_one(reference curve, simulated value)`` of each digitised
    dataset against its simulated channel, and their mean (detail per channel, or under
    ``unnamed`` for a single unnamed pairing)."""
    references = _reference_channels(item, _figure_file(item, digitised))
    pairs, missing = _match_channels(references, value)
    scores, detail = [], ({"missing_channels": missing} if missing else {})
    for channel, reference, simulated in pairs:
        score, sub = score_one(reference, simulated)
        scores.append(score)
        detail[str(channel) if channel is not None else unnamed] = {"score": score, **sub}
    return float(np.mean(scores)), detail


def _score_scalar(item, value, digitised):
    if item.figure_data is None:
        return _score_scalar_value(item, item.value, value)

    def one(curve, simulated):
        return _score_scalar_value(item, reduce_curve(item.figure_data.reducer, curve), simulated)

    return _over_channels(item, value, digitised, one, "value")


def _range_params(item):
    params = item.scoring.params
    return {
        "widen": float(params.get("widen", 0.0)),
        "decay_width": params.get("decay_width"),
        "log": params.get("scale", "linear") == "log",
    }


def _score_range(item, value, digitised):
    lo, hi = item.range
    kwargs = _range_params(item)
    if isinstance(value, Seeds):
        array = [_finite_float(v, "seed value") for v in value.values]
        interval = seed_interval(array, float(item.scoring.params.get("central", 0.9)))
        return range_score(interval, lo, hi, **kwargs), {"seed_interval": list(interval)}
    simulated = _finite_float(value, "simulated value")
    return range_score(simulated, lo, hi, **kwargs), {"simulated": simulated}


def _score_range_set(item, value, digitised):
    lo, hi = item.range
    kwargs = _range_params(item)
    if isinstance(value, Seeds):
        array = np.concatenate([np.ravel(np.asarray(v, dtype=float)) for v in value.values])
    else:
        array = np.ravel(np.asarray(value, dtype=float))
    if array.size == 0 or not np.all(np.isfinite(array)):
        raise _Unscorable("the set of simulated values is empty or not finite")
    lo_, hi_ = -np.inf if lo is None else lo, np.inf if hi is None else hi
    inside = float(np.mean((array >= lo_) & (array <= hi_)))
    score = range_set_score(array, lo, hi, **kwargs)
    return score, {"n_values": int(array.size), "fraction_in_range": inside}


def _score_trend(item, value, digitised):
    params = item.scoring.params
    statistic = params.get("statistic", "spearman")
    full = float(params.get("full_strength", 0.5))

    def one(v):
        x, y = _as_xy(v, "trend data")
        detail = asdict(trend_statistic(x, y, statistic))  # statistic, value, p_value, n
        return trend_score(x, y, item.expected, statistic, full), detail

    return _mean_over_seeds(value, one)


def _comparison_pairs(value: Any) -> list[tuple[float, float]]:
    if isinstance(value, Seeds):
        return [pair for v in value.values for pair in _comparison_pairs(v)]
    if isinstance(value, Mapping):
        value = (value["a"], value["b"])
    if not (isinstance(value, tuple | list) and len(value) == 2):
        raise _Unscorable("a comparison needs (a, b)")
    a, b = value
    if isinstance(a, Seeds) or isinstance(b, Seeds):
        a_values = a.values if isinstance(a, Seeds) else (a,) * len(b)
        b_values = b.values if isinstance(b, Seeds) else (b,) * len(a)
        if len(a_values) != len(b_values):
            raise _Unscorable("a and b have different numbers of seeds")
        return [
            (_finite_float(x, "a"), _finite_float(y, "b"))
            for x, y in zip(a_values, b_values, strict=True)
        ]
    return [(_finite_float(a, "a"), _finite_float(b, "b"))]


def _score_comparison(item, value, digitised):
    params = item.scoring.params
    pairs = _comparison_pairs(value)
    margin, offset = float(params.get("margin", 0.1)), float(params.get("offset", 0.0))
    scale = params.get("scale", "relative")
    scores = [comparison_score(a, b, params["op"], margin, scale, offset) for a, b in pairs]
    a, b = (float(np.mean(side)) for side in zip(*pairs, strict=True))
    detail = {"a": a, "b": b} | ({"n_seeds": len(pairs)} if len(pairs) > 1 else {})
    return float(np.mean(scores)), detail


def _curve_score(item: ReferenceItem, reference: Curve, simulated: Any) -> tuple[float, dict]:
    scoring = item.scoring
    curves = (reference.x, reference.y, *_as_xy(simulated, "simulated curve"))
    if scoring.rule == "pointwise":
        points = curve_scores.pointwise(*curves)
        if points.x.size == 0:
            raise _Unscorable("no digitised point lies inside the simulated x range")
        scores = [
            scalar_score(s, r, scoring.tolerance.absolute(r), scoring.zero_at)
            for s, r in zip(points.simulated, points.reference, strict=True)
        ]
        detail = {"n_points": int(points.x.size), "n_outside": points.n_outside}
        return float(np.mean(scores)), detail
    options = {k: scoring.params.get(k) for k in ("n_samples", "normalise")}
    if scoring.rule == "curve_iso18571":
        rating = curve_scores.iso18571(*curves, **options)
        return rating.overall, rating.as_dict()
    if scoring.rule == "curve_sprague_geers":
        errors = curve_scores.sprague_geers(*curves, **options)
        error, detail = errors.comprehensive, errors.as_dict()
    else:  # curve_log_error
        options["n_samples"] = int(options["n_samples"] or 200)
        error = curve_scores.log_spectral_error(*curves, **options)
        detail = {"log10_rms_error": error}
    return decay(error / scoring.tolerance.absolute(0.0), scoring.zero_at), detail


def _score_curve(item, value, digitised):
    def one(reference, simulated):
        return _mean_over_seeds(simulated, lambda v: _curve_score(item, reference, v))

    return _over_channels(item, value, digitised, one, "curve")


_RULES = {
    "scalar": _score_scalar,
    "range": _score_range,
    "range_set": _score_range_set,
    "trend": _score_trend,
    "comparison": _score_comparison,
    **{rule: _score_curve for rule in CURVE_RULES},
}


def score_item(
    item: ReferenceItem,
    simulated: Any = None,
    digitised: Mapping[str, DigitisedFile] | None = None,
    weight: float | None = None,
) -> ItemResult:
    """Score one item (see the module docstring for the simulated value's form)."""
    weight = item.weight if weight is None else float(weight)
    base = {
        "item_id": item.id,
        "kind": item.kind,
        "role": item.role,
        "rule": item.scoring.rule,
        "weight": weight,
        "reference": item.reference_text(),
        "source": item.source_ref,
        "quantity": item.quantity,
        "unit": unit_label(item.unit),
    }

    def result(status, score, detail=None, message=""):
        detail = detail or {}
        return ItemResult(
            **base,
            status=status,
            score=score,
            detail=detail,
            message=message,
            simulated=describe_value(simulated, item.unit, detail),
            tolerance=tolerance_text(item, detail),
        )

    try:
        if item.is_figure_item:
            _figure_file(item, digitised)  # absent data outranks an absent simulation
        if simulated is None:
            raise _Missing(NO_SIMULATED, "no simulated value given")
        score, detail = _RULES[item.scoring.rule](item, simulated, digitised)
    except _Missing as missing:
        status, message = missing.args
        return result(status, None, message=message)
    except (_Unscorable, ValueError) as error:
        # The rules say "these data cannot be scored" with ValueError (too few points, NaN,
        # curves that do not overlap); any other exception inside a rule is a defect of the
        # rule and reaches the command line as an internal error (exit 3), not as "invalid".
        return result(INVALID, 0.0, message=str(error))
    if not math.isfinite(score):
        return result(INVALID, 0.0, message="non-finite score")
    if item.role == "calibration":
        message = "calibration target: the inputs were fitted to it, so it is not counted"
        return result(CALIBRATION, float(score), detail, message)
    why = _inconclusive(detail)
    return result(INCONCLUSIVE if why else SCORED, float(score), detail, why)


def _inconclusive(detail: Mapping[str, Any]) -> str:
    """The reason a seed-spread score is inconclusive (a figure item's: when every channel's
    is), or ''."""
    if isinstance(detail.get("inconclusive"), str):
        return detail["inconclusive"]
    channels = [v for v in detail.values() if isinstance(v, Mapping) and "score" in v]
    reasons = [v["inconclusive"] for v in channels if v.get("inconclusive")]
    return reasons[0] if reasons and len(reasons) == len(channels) else ""
