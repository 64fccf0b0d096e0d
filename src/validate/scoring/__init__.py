"""Scoring engine of the validation suite (docs/architecture.md; formulas in docs/validation.md).

One module per concept: :mod:`~validate.scoring.functions` (scalar, seed-spread, range,
trend and comparison scores in [0, 1]), :mod:`~validate.scoring.curves` (ISO/TS 18571,
Sprague-Geers, log-spectral and pointwise curve comparisons), :mod:`~validate.scoring.results`
(statuses, :class:`Seeds`, :class:`ItemResult`, value texts with units),
:mod:`~validate.scoring.items` (:func:`score_item`: one item's rule applied to its value),
:mod:`~validate.scoring.gates`, :mod:`~validate.scoring.formats` (text, markdown, JUnit XML)
and :mod:`~validate.scoring.scorecard` (:class:`Scorecard`: items and simulated values ->
scores, total, gates, reports, MLflow-safe ``metrics()``).

Plain Python in, plain objects out: nothing here knows about Hydra or MLflow.
"""

from validate.scoring.functions import decay
from validate.scoring.gates import GateReport, GateResult
from validate.scoring.items import score_item
from validate.scoring.results import ItemResult, Seeds
from validate.scoring.scorecard import Scorecard

__all__ = ["GateReport", "GateResult", "ItemResult", "Scorecard", "Seeds", "decay", "score_item"]
