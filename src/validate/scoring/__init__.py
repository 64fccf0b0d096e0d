"""Scoring engine of the validation suite (docs/architecture.md; formulas in docs/validation.md).

- :mod:`validate.scoring.functions`: scalar (relative error), seed-spread, range, range-set,
  trend and comparison scores, each in [0, 1].
- :mod:`validate.scoring.curves`: ISO/TS 18571 rating, Sprague-Geers errors, log-spectral
  error, pointwise comparison.
- :mod:`validate.scoring.results`: statuses, :class:`Seeds`, :class:`ItemResult`, the texts of
  reference and simulated values (with units).
- :mod:`validate.scoring.items`: :func:`score_item` (one item's rule applied to its value).
- :mod:`validate.scoring.gates`: acceptance gates (:class:`GateReport`).
- :mod:`validate.scoring.formats`: text / markdown / JUnit XML forms, each item's verdict.
- :mod:`validate.scoring.scorecard`: :class:`Scorecard` (items + simulated values -> scores,
  total, gates, reports, DataFrame, MLflow-safe ``metrics()``).

Plain Python in, plain objects out: nothing here knows about Hydra or MLflow.
"""

from validate.scoring.curves import (
    Iso18571Parameters,
    Iso18571Rating,
    SpragueGeers,
    common_grid,
    iso18571,
    iso18571_uniform,
    log_spectral_error,
    pointwise,
    sprague_geers,
    sprague_geers_uniform,
)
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
from validate.scoring.gates import GateReport, GateResult
from validate.scoring.items import reduce_curve, score_item
from validate.scoring.results import ItemResult, Seeds
from validate.scoring.scorecard import Scorecard

__all__ = [
    "GateReport",
    "GateResult",
    "ItemResult",
    "Iso18571Parameters",
    "Iso18571Rating",
    "Scorecard",
    "Seeds",
    "SpragueGeers",
    "common_grid",
    "comparison_score",
    "decay",
    "iso18571",
    "iso18571_uniform",
    "log_spectral_error",
    "pointwise",
    "range_score",
    "range_set_score",
    "reduce_curve",
    "scalar_score",
    "score_item",
    "seed_interval",
    "seed_spread_score",
    "sprague_geers",
    "sprague_geers_uniform",
    "trend_score",
    "trend_statistic",
]
