"""Scorecard: reference items + simulated values -> per-item scores, total, gates, reports.

Plain Python in, plain objects out: no Hydra, no MLflow. A case (written elsewhere) maps its
simulations onto item quantities and passes ``{item_id: simulated value}``; the value's form
depends on the item's rule:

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

Statuses: ``scored``; ``invalid`` (the value could not be scored - NaN, Inf, too few points:
score 0, counted in the total, and a failed gate); ``no simulated value``; ``no reference
data`` (a figure item whose digitised file is absent). The last two are not counted.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from validate.keys import mlflow_key
from validate.reference import CURVE_RULES, Curve, DigitisedFile, ReferenceItem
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
from vbisim.signals import pearson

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
    """The score of one item: ``score`` in [0, 1] (None when not scored), with details."""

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

    @property
    def metric_key(self) -> str:
        return f"score.{mlflow_key(self.item_id)}"

    @property
    def counted(self) -> bool:
        return self.status in COUNTED


class _Unscorable(Exception):
    """The value cannot be scored; the message says why (status ``invalid``)."""


class _Missing(Exception):
    """Data needed for the score are absent; ``status`` says which."""

    def __init__(self, status: str, message: str):
        super().__init__(message)
        self.status = status


# ----------------------------------------------------------------------------- describing


def describe_value(value: Any) -> str:
    """A short text for a simulated value (reports); never raises."""
    try:
        return _describe(value)
    except (TypeError, ValueError):
        return type(value).__name__


def _describe(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, Seeds):
        try:
            array = np.asarray(value.values, dtype=float)
            if array.ndim == 1:
                return f"{array.mean():.4g} +- {array.std(ddof=0):.2g} ({len(value)} seeds)"
        except (TypeError, ValueError):
            pass
        return f"{len(value)} seeds"
    if isinstance(value, Curve):
        return f"curve ({len(value)} points)"
    if isinstance(value, Mapping):
        return f"{len(value)} channels"
    if isinstance(value, int | float | np.floating | np.integer):
        return f"{float(value):.4g}"
    if (
        isinstance(value, tuple)
        and len(value) == 2
        and all(isinstance(v, Seeds) or np.ndim(v) == 0 for v in value)
    ):
        return f"a={_describe(value[0])}, b={_describe(value[1])}"
    if isinstance(value, tuple | list) and len(value) == 2:
        return f"{len(np.ravel(value[0]))} points"
    return f"{np.size(value)} values"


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


_REDUCERS = {
    "mean_x": lambda c: float(np.mean(c.x)),
    "mean_y": lambda c: float(np.mean(c.y)),
    "rms_y": lambda c: float(np.sqrt(np.mean((c.y - np.mean(c.y)) ** 2))),
    "pearson_xy": lambda c: pearson(c.x, c.y),
    "mean_abs_rel_diff_xy": lambda c: float(np.mean(np.abs(c.y - c.x) / np.abs(c.x))),
    "weighted_mean_x": lambda c: float(np.sum(c.x * c.y) / np.sum(c.y)),
    "argmax_x": lambda c: float(c.x[int(np.argmax(c.y))]),
}


def reduce_curve(reducer: str, curve: Curve) -> float:
    """The reference scalar a figure item reads from a digitised curve (see REDUCERS)."""
    value = _REDUCERS[reducer](curve)
    if not math.isfinite(value):
        raise ValueError(f"reducer {reducer} gives a non-finite value")
    return value


def _figure_file(
    item: ReferenceItem, digitised: Mapping[str, DigitisedFile] | None
) -> DigitisedFile:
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
    is_mapping = isinstance(simulated, Mapping)
    if not is_mapping:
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


def _score_scalar(item, value, digitised):
    if item.figure_data is None:
        return _score_scalar_value(item, item.value, value)
    file = _figure_file(item, digitised)
    references = _reference_channels(item, file)
    pairs, missing = _match_channels(references, value)
    scores, detail = [], {"missing_channels": missing} if missing else {}
    for channel, curve, simulated in pairs:
        reference = reduce_curve(item.figure_data.reducer, curve)
        score, sub = _score_scalar_value(item, reference, simulated)
        scores.append(score)
        detail[str(channel) if channel is not None else "value"] = {"score": score, **sub}
    return float(np.mean(scores)), detail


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
    inside = float(
        np.mean(
            (array >= (lo if lo is not None else -np.inf))
            & (array <= (hi if hi is not None else np.inf))
        )
    )
    return range_set_score(array, lo, hi, **kwargs), {
        "n_values": int(array.size),
        "fraction_in_range": inside,
    }


def _score_trend(item, value, digitised):
    params = item.scoring.params
    statistic = params.get("statistic", "spearman")
    full = float(params.get("full_strength", 0.5))

    def one(v):
        x, y = _as_xy(v, "trend data")
        stat = trend_statistic(x, y, statistic)
        score = trend_score(x, y, item.expected, statistic, full)
        return score, {
            "statistic": statistic,
            "value": stat.value,
            "p_value": stat.p_value,
            "n": stat.n,
        }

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
    scores = [
        comparison_score(
            a,
            b,
            op=params["op"],
            margin=float(params.get("margin", 0.1)),
            scale=params.get("scale", "relative"),
            offset=float(params.get("offset", 0.0)),
        )
        for a, b in pairs
    ]
    detail = {
        "a": float(np.mean([p[0] for p in pairs])),
        "b": float(np.mean([p[1] for p in pairs])),
    }
    if len(pairs) > 1:
        detail["n_seeds"] = len(pairs)
    return float(np.mean(scores)), detail


def _curve_score(item: ReferenceItem, reference: Curve, simulated: Any) -> tuple[float, dict]:
    rule = item.scoring.rule
    params = item.scoring.params
    x, y = _as_xy(simulated, "simulated curve")
    normalise = params.get("normalise")
    n_samples = params.get("n_samples")
    if rule == "curve_iso18571":
        rating = curve_scores.iso18571(
            reference.x, reference.y, x, y, n_samples=n_samples, normalise=normalise
        )
        return rating.overall, rating.as_dict()
    if rule == "curve_sprague_geers":
        errors = curve_scores.sprague_geers(
            reference.x, reference.y, x, y, n_samples=n_samples, normalise=normalise
        )
        tolerance = item.scoring.tolerance.absolute(0.0)
        return decay(errors.comprehensive / tolerance, item.scoring.zero_at), errors.as_dict()
    if rule == "curve_log_error":
        error = curve_scores.log_spectral_error(
            reference.x, reference.y, x, y, n_samples=int(n_samples or 200), normalise=normalise
        )
        tolerance = item.scoring.tolerance.absolute(0.0)
        return decay(error / tolerance, item.scoring.zero_at), {"log10_rms_error": error}
    if rule == "pointwise":
        points = curve_scores.pointwise(reference.x, reference.y, x, y)
        if points.x.size == 0:
            raise _Unscorable("no digitised point lies inside the simulated x range")
        scores = [
            scalar_score(s, r, item.scoring.tolerance.absolute(r), item.scoring.zero_at)
            for s, r in zip(points.simulated, points.reference, strict=True)
        ]
        return float(np.mean(scores)), {
            "n_points": int(points.x.size),
            "n_outside": points.n_outside,
        }
    raise ValueError(f"not a curve rule: {rule}")


def _score_curve(item, value, digitised):
    file = _figure_file(item, digitised)
    references = _reference_channels(item, file)
    pairs, missing = _match_channels(references, value)
    scores, detail = [], ({"missing_channels": missing} if missing else {})
    for channel, reference, simulated in pairs:
        score, sub = _mean_over_seeds(
            simulated, lambda v, ref=reference: _curve_score(item, ref, v)
        )
        scores.append(score)
        detail[str(channel) if channel is not None else "curve"] = {"score": score, **sub}
    return float(np.mean(scores)), detail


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
        "simulated": describe_value(simulated),
        "source": item.source_ref,
        "quantity": item.quantity,
    }
    try:
        if item.is_figure_item:
            _figure_file(item, digitised)  # absent data outranks an absent simulation
        if simulated is None:
            raise _Missing(NO_SIMULATED, "no simulated value given")
        score, detail = _RULES[item.scoring.rule](item, simulated, digitised)
    except _Missing as missing:
        return ItemResult(**base, status=missing.status, score=None, message=str(missing))
    except (_Unscorable, ValueError, TypeError, KeyError) as error:
        return ItemResult(**base, status=INVALID, score=0.0, message=str(error))
    if not math.isfinite(score):
        return ItemResult(**base, status=INVALID, score=0.0, message="non-finite score")
    if item.role == "calibration":
        return ItemResult(
            **base,
            status=CALIBRATION,
            score=float(score),
            detail=detail,
            message="calibration target: the inputs were fitted to it, so it is not counted",
        )
    if _inconclusive(detail):
        return ItemResult(
            **base, status=INCONCLUSIVE, score=float(score), detail=detail,
            message=_inconclusive(detail),
        )
    return ItemResult(**base, status=SCORED, score=float(score), detail=detail)


def _inconclusive(detail: Mapping[str, Any]) -> str:
    """The reason a (possibly per-channel) seed-spread score is inconclusive, or ''."""
    if not isinstance(detail, Mapping):
        return ""
    if isinstance(detail.get("inconclusive"), str):
        return detail["inconclusive"]
    subs = [v for v in detail.values() if isinstance(v, Mapping) and v.get("inconclusive")]
    return subs[0]["inconclusive"] if subs and len(subs) == len(
        [v for v in detail.values() if isinstance(v, Mapping) and "score" in v]
    ) else ""


# ----------------------------------------------------------------------------- gates


@dataclass(frozen=True)
class GateResult:
    """One gate: ``name`` (``min_total``, ``hard.<item>``, ``min_scored``, ``no_invalid``)."""

    name: str
    passed: bool
    message: str


@dataclass(frozen=True)
class GateReport:
    gates: tuple[GateResult, ...]

    @property
    def passed(self) -> bool:
        return all(g.passed for g in self.gates)

    @property
    def failed(self) -> tuple[GateResult, ...]:
        return tuple(g for g in self.gates if not g.passed)

    @property
    def failed_names(self) -> tuple[str, ...]:
        return tuple(g.name for g in self.failed)


GATE_KEYS = ("min_total", "hard", "min_scored", "allow_invalid")


# ----------------------------------------------------------------------------- scorecard


class Scorecard:
    """Per-item results, their weighted total, gates and reports."""

    def __init__(self, results: Iterable[ItemResult], title: str = "vbisim validation"):
        self.results = tuple(results)
        self.title = title
        self._by_id = {r.item_id: r for r in self.results}

    @classmethod
    def build(
        cls,
        items: Iterable[ReferenceItem],
        simulated: Mapping[str, Any],
        digitised: Mapping[str, DigitisedFile] | None = None,
        weights: Mapping[str, float] | None = None,
        title: str = "vbisim validation",
    ) -> Scorecard:
        """Score every item against ``simulated[item.id]`` (absent -> "no simulated value").

        ``weights`` override the items' own weights (default 1). A simulated value for an id
        not among ``items`` raises ``KeyError``: a mistyped id must not vanish silently.
        """
        items = list(items)
        known = {item.id for item in items}
        unknown = sorted(set(simulated) - known)
        if unknown:
            raise KeyError(f"simulated values for unknown items: {unknown}")
        weights = weights or {}
        results = [
            score_item(item, simulated.get(item.id), digitised, weights.get(item.id))
            for item in items
        ]
        return cls(results, title)

    def __getitem__(self, item_id: str) -> ItemResult:
        return self._by_id[item_id]

    def __len__(self) -> int:
        return len(self.results)

    @property
    def counted(self) -> tuple[ItemResult, ...]:
        return tuple(r for r in self.results if r.counted)

    @property
    def total(self) -> float:
        """Weighted mean score over the scored (and invalid, as 0) items; NaN if none."""
        weight = sum(r.weight for r in self.counted)
        if weight == 0:
            return math.nan
        return float(sum(r.weight * r.score for r in self.counted) / weight)

    def status_counts(self) -> dict[str, int]:
        counts: dict[str, int] = {}
        for r in self.results:
            counts[r.status] = counts.get(r.status, 0) + 1
        return counts

    def evaluate_gates(self, gates: Mapping[str, Any] | None) -> GateReport:
        """Check acceptance gates given as a plain mapping, e.g. from a Hydra config.

        Keys: ``min_total`` (the total must reach it; no scored item fails it), ``hard``
        (``{item_id: min_score}``; an item not scored fails its gate), ``min_scored`` (at least
        this many items scored), ``allow_invalid`` (default false: any ``invalid`` item - NaN,
        Inf, unusable data - fails the gate ``no_invalid``). Unknown keys raise ``ValueError``.
        """
        gates = dict(gates or {})
        unknown = set(gates) - set(GATE_KEYS)
        if unknown:
            raise ValueError(f"unknown gate keys {sorted(unknown)}; known: {GATE_KEYS}")
        results = []
        if "min_total" in gates:
            threshold = float(gates["min_total"])
            total = self.total
            if math.isnan(total):
                results.append(GateResult("min_total", False, "no scored item: total undefined"))
            else:
                results.append(
                    GateResult(
                        "min_total", total >= threshold, f"total {total:.3f} vs min {threshold:g}"
                    )
                )
        for item_id, minimum in dict(gates.get("hard") or {}).items():
            name = f"hard.{item_id}"
            result = self._by_id.get(item_id)
            if result is None:
                results.append(GateResult(name, False, "item not in the scorecard"))
            elif result.status != SCORED:
                results.append(GateResult(name, False, f"not scored ({result.status})"))
            else:
                results.append(
                    GateResult(
                        name,
                        result.score >= float(minimum),
                        f"score {result.score:.3f} vs min {float(minimum):g}",
                    )
                )
        if "min_scored" in gates:
            n = sum(1 for r in self.results if r.status == SCORED)
            needed = int(gates["min_scored"])
            results.append(GateResult("min_scored", n >= needed, f"{n} scored vs min {needed}"))
        if not gates.get("allow_invalid", False):
            invalid = [r.item_id for r in self.results if r.status == INVALID]
            message = "none" if not invalid else "invalid: " + ", ".join(invalid)
            results.append(GateResult("no_invalid", not invalid, message))
        return GateReport(tuple(results))

    # ------------------------------------------------------------------ outputs

    def metrics(self) -> dict[str, float]:
        """``{"score.<item>": s, "score.total": t}`` for the counted items (MLflow-safe keys),
        and ``score.claim.<item>`` once more for each counted claim (kind CLAIM)."""
        metrics = {r.metric_key: float(r.score) for r in self.counted}
        for r in self.counted:
            if r.kind == "CLAIM":
                metrics[f"score.claim.{mlflow_key(r.item_id)}"] = float(r.score)
        if not math.isnan(self.total):
            metrics["score.total"] = self.total
        return metrics

    def rows(self) -> list[dict[str, Any]]:
        return [
            {
                "id": r.item_id,
                "kind": r.kind,
                "role": r.role,
                "rule": r.rule,
                "status": r.status,
                "score": r.score,
                "weight": r.weight,
                "reference": r.reference,
                "simulated": r.simulated,
                "quantity": r.quantity,
                "source": r.source,
                "message": r.message,
                "detail": _json_detail(r.detail),
            }
            for r in self.results
        ]

    def to_dataframe(self):
        """One row per item (pandas DataFrame)."""
        import pandas as pd

        return pd.DataFrame(self.rows())

    def to_csv(self, path) -> None:
        self.to_dataframe().to_csv(path, index=False)

    def _summary_lines(self, gate_report: GateReport | None) -> list[str]:
        counts = ", ".join(f"{k} {v}" for k, v in sorted(self.status_counts().items()))
        total = "n/a" if math.isnan(self.total) else f"{self.total:.3f}"
        lines = [f"total score {total} over {len(self.counted)} items ({counts})"]
        if gate_report is not None:
            verdict = "PASS" if gate_report.passed else "FAIL"
            lines.append(f"gates: {verdict}")
            lines += [
                f"  [{'ok' if g.passed else 'FAILED'}] {g.name}: {g.message}"
                for g in gate_report.gates
            ]
        return lines

    def to_text(self, gates: Mapping[str, Any] | GateReport | None = None, width: int = 30) -> str:
        """A fixed-width table for the terminal, then the total and the gates."""
        report = (
            gates if isinstance(gates, GateReport) or gates is None else self.evaluate_gates(gates)
        )
        headers = ("item", "kind", "role", "status", "score", "reference", "simulated")
        rows = [
            (
                r.item_id,
                r.kind,
                {"calibration": "cal", "validation": "val"}.get(r.role, r.role),
                r.status,
                "" if r.score is None else f"{r.score:.3f}",
                _clip(r.reference, width),
                _clip(r.simulated, width),
            )
            for r in self.results
        ]
        widths = [
            max(len(h), *(len(row[i]) for row in rows)) if rows else len(h)
            for i, h in enumerate(headers)
        ]
        line = "  ".join(h.ljust(w) for h, w in zip(headers, widths, strict=True))
        out = [self.title, line, "-" * len(line)]
        out += ["  ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)) for row in rows]
        out += [""] + self._summary_lines(report)
        return "\n".join(out) + "\n"

    def to_markdown(self, gates: Mapping[str, Any] | GateReport | None = None) -> str:
        """A markdown table (reports, MLflow artifacts)."""
        report = (
            gates if isinstance(gates, GateReport) or gates is None else self.evaluate_gates(gates)
        )
        out = [
            f"## {self.title}",
            "",
            "| item | kind | role | status | score | reference | simulated |",
            "|---|---|---|---|---|---|---|",
        ]
        for r in self.results:
            score = "" if r.score is None else f"{r.score:.3f}"
            out.append(
                f"| `{r.item_id}` | {r.kind} | {r.role} | {r.status} | {score} | "
                f"{_md(r.reference)} | {_md(r.simulated)} |"
            )
        out += [""] + [f"- {line.strip()}" for line in self._summary_lines(report)]
        return "\n".join(out) + "\n"

    def to_junit_xml(self, gates: Mapping[str, Any] | GateReport | None = None) -> str:
        """JUnit XML: one testcase per item (skipped when not scored, failed when invalid) and
        one per gate (failed when the gate fails)."""
        report = (
            gates if isinstance(gates, GateReport) or gates is None else self.evaluate_gates(gates)
        )
        gate_results = report.gates if report is not None else ()
        suite = ET.Element("testsuite", name=self.title)
        failures = skipped = 0
        for r in self.results:
            case = ET.SubElement(
                suite, "testcase", classname="validation.items", name=r.item_id, time="0"
            )
            if r.status == INVALID:
                failures += 1
                ET.SubElement(case, "failure", message=r.message or "invalid", type="invalid")
            elif not r.counted:
                skipped += 1
                ET.SubElement(case, "skipped", message=r.status)
            else:
                ET.SubElement(
                    case, "system-out"
                ).text = f"score={r.score:.4f} weight={r.weight:g} {_json_detail(r.detail)}"
        for g in gate_results:
            case = ET.SubElement(
                suite, "testcase", classname="validation.gates", name=g.name, time="0"
            )
            if not g.passed:
                failures += 1
                ET.SubElement(case, "failure", message=g.message, type="gate")
            else:
                ET.SubElement(case, "system-out").text = g.message
        suite.set("tests", str(len(self.results) + len(gate_results)))
        suite.set("failures", str(failures))
        suite.set("errors", "0")
        suite.set("skipped", str(skipped))
        root = ET.Element("testsuites")
        root.append(suite)
        ET.indent(root)
        return ET.tostring(root, encoding="unicode", xml_declaration=True) + "\n"


def _clip(text: str, width: int) -> str:
    return text if len(text) <= width else text[: width - 3] + "..."


def _md(text: str) -> str:
    from validate.text import md_escape

    return md_escape(text)


def _json_detail(detail: Mapping[str, Any]) -> str:
    import json

    def default(value):
        if isinstance(value, np.generic):
            return value.item()
        if isinstance(value, np.ndarray):
            return value.tolist()
        return str(value)

    return json.dumps(detail, default=default, sort_keys=True)
