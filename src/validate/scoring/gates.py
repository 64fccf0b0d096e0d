"""Acceptance gates of a scorecard: what decides a case's exit code (docs/validation.md,
Gates). They come as a plain mapping, a case's ``case.gates`` (``validate.schema.GatesConfig``);
a key that is absent or ``None`` sets no gate."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from validate.scoring.results import INVALID, SCORED, ItemResult

GATE_KEYS = ("min_total", "hard", "min_scored", "allow_invalid")


@dataclass(frozen=True)
class GateResult:
    """One gate: ``name`` (``min_total``, ``hard.<item>``, ``min_scored``, ``no_invalid``);
    ``threshold`` is the gate's own number (None for ``no_invalid``)."""

    name: str
    passed: bool
    message: str
    threshold: float | None = None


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


def evaluate_gates(
    results: Sequence[ItemResult], total: float, gates: Mapping[str, Any] | None
) -> GateReport:
    """Check ``gates`` against the item ``results`` and their weighted ``total`` (NaN when
    nothing is counted: the ``min_total`` gate then fails). Unknown keys raise ``ValueError``;
    an item named by ``hard`` that is absent or not scored fails its gate."""
    gates = {k: v for k, v in dict(gates or {}).items() if v is not None}
    unknown = set(gates) - set(GATE_KEYS)
    if unknown:
        raise ValueError(f"unknown gate keys {sorted(unknown)}; known: {GATE_KEYS}")
    by_id = {r.item_id: r for r in results}
    out = []
    if "min_total" in gates:
        threshold = float(gates["min_total"])
        if math.isnan(total):
            out.append(GateResult("min_total", False, "no scored item: total undefined", threshold))
        else:
            message = f"total {total:.3f} vs min {threshold:g}"
            out.append(GateResult("min_total", total >= threshold, message, threshold))
    for item_id, minimum in dict(gates.get("hard") or {}).items():
        name, minimum = f"hard.{item_id}", float(minimum)
        result = by_id.get(item_id)
        if result is None:
            out.append(GateResult(name, False, "item not in the scorecard", minimum))
        elif result.status != SCORED:
            out.append(GateResult(name, False, f"not scored ({result.status})", minimum))
        else:
            message = f"score {result.score:.3f} vs min {minimum:g}"
            out.append(GateResult(name, result.score >= minimum, message, minimum))
    if "min_scored" in gates:
        n = sum(1 for r in results if r.status == SCORED)
        needed = int(gates["min_scored"])
        out.append(
            GateResult("min_scored", n >= needed, f"{n} scored vs min {needed}", float(needed))
        )
    if not gates.get("allow_invalid", False):
        invalid = [r.item_id for r in results if r.status == INVALID]
        message = "none" if not invalid else "invalid: " + ", ".join(invalid)
        out.append(GateResult("no_invalid", not invalid, message))
    return GateReport(tuple(out))
