"""Scoring engine of the validation suite: items and simulated values -> scores in [0, 1],
a total, gates and reports (docs/validation.md). Plain Python in, plain objects out: nothing
here knows about Hydra or MLflow."""

from validate.scoring.functions import decay
from validate.scoring.gates import GateReport, GateResult
from validate.scoring.items import score_item
from validate.scoring.results import ItemResult, Seeds
from validate.scoring.scorecard import Scorecard

__all__ = ["GateReport", "GateResult", "ItemResult", "Scorecard", "Seeds", "decay", "score_item"]
