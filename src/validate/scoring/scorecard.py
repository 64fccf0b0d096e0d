"""Scorecard: reference items + ``{item_id: simulated value}`` -> per-item scores, total,
gates, reports (the value's form per rule: :mod:`validate.scoring.items`)."""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterable, Mapping
from typing import Any

from validate.keys import mlflow_key
from validate.reference import DigitisedFile, ReferenceItem
from validate.scoring import formats
from validate.scoring.gates import GateReport, evaluate_gates
from validate.scoring.items import score_item
from validate.scoring.results import ItemResult

#: The columns of ``scorecard.csv``, in order (``id``: the item id; ``detail``: as JSON).
COLUMNS = ("id", "kind", "role", "rule", "status", "score", "weight", "reference", "simulated",
           "quantity", "source", "message", "unit", "tolerance", "detail")  # fmt: skip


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

    @property
    def counted(self) -> tuple[ItemResult, ...]:
        return tuple(r for r in self.results if r.counted)

    @property
    def in_total(self) -> tuple[ItemResult, ...]:
        """The counted items with a weight: those the total is the mean of (an item of weight
        0, such as another reading of an ambiguous statement, is scored and shown only)."""
        return tuple(r for r in self.counted if r.weight > 0)

    @property
    def total(self) -> float:
        """Weighted mean score over the scored (and invalid, as 0) items; NaN if none."""
        weight = sum(r.weight for r in self.counted)
        if weight == 0:
            return math.nan
        return float(sum(r.weight * r.score for r in self.counted) / weight)

    def status_counts(self) -> dict[str, int]:
        return dict(Counter(r.status for r in self.results))

    def evaluate_gates(self, gates: Mapping[str, Any] | None) -> GateReport:
        """Check acceptance gates given as a plain mapping, e.g. from a Hydra config
        (:func:`validate.scoring.gates.evaluate_gates`)."""
        return evaluate_gates(self.results, self.total, gates)

    # ------------------------------------------------------------------ outputs

    def metrics(self) -> dict[str, float]:
        """``{"score.<item>": s, "score.total": t}`` for the counted items (MLflow-safe keys),
        and ``score.claim.<item>`` once more for each counted claim (kind CLAIM)."""
        metrics = {f"score.{mlflow_key(r.item_id)}": float(r.score) for r in self.counted}
        claims = [r for r in self.counted if r.kind == "CLAIM"]
        metrics |= {f"score.claim.{mlflow_key(r.item_id)}": float(r.score) for r in claims}
        if not math.isnan(self.total):
            metrics["score.total"] = self.total
        return metrics

    def to_dataframe(self):
        """One row per item, the columns of ``scorecard.csv`` (:data:`COLUMNS`)."""
        import pandas as pd

        return pd.DataFrame(
            {"id": r.item_id, **{c: getattr(r, c) for c in COLUMNS[1:-1]}}
            | {"detail": formats.json_detail(r.detail)}
            for r in self.results
        )

    def to_csv(self, path) -> None:
        self.to_dataframe().to_csv(path, index=False)

    # each takes the gates as a mapping (evaluated here) or a GateReport
    to_text = formats.to_text
    to_markdown = formats.to_markdown
    to_junit_xml = formats.to_junit_xml
