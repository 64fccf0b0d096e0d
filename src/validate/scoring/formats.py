"""The report forms of a scorecard: console text, markdown and JUnit XML, and the verdict
and row anchor of each item that ``report.html`` (validate.html_report) colours and links.

Every form shows the same columns (docs/validation.md, Outputs). Names are never shortened:
the console form wraps long cells onto continuation lines instead of cutting them.
"""

from __future__ import annotations

import json
import math
import re
import textwrap
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from validate.scoring.gates import GateReport
from validate.scoring.results import INVALID, ItemResult

if TYPE_CHECKING:
    from validate.scoring.scorecard import Scorecard

#: The verdict (report.html's CSS class) of each status; a scored item's is by its score.
STATUS_CLASS = {
    "scored": "pass",
    "invalid": "fail",
    "no simulated value": "missing",
    "no reference data": "missing",
    "inconclusive": "inconclusive",
    "calibration": "calibration",
}
#: A scored item's band: pass (score >= PASS_AT), partial (> 0), fail (0).
PASS_AT = 0.9


def verdict(result: ItemResult) -> str:
    """``pass`` / ``partial`` / ``fail`` for a scored item, else its status class."""
    if result.status == "scored":
        if result.score >= PASS_AT:
            return "pass"
        return "partial" if result.score > 0 else "fail"
    return STATUS_CLASS.get(result.status, "missing")


def _report(card: Scorecard, gates) -> GateReport | None:
    if isinstance(gates, GateReport) or gates is None:
        return gates
    return card.evaluate_gates(gates)


def _score(r: ItemResult) -> str:
    return "" if r.score is None else f"{r.score:.3f}"


def summary_lines(card: Scorecard, gate_report: GateReport | None) -> list[str]:
    counts = ", ".join(f"{k} {v}" for k, v in sorted(card.status_counts().items()))
    total = "n/a" if math.isnan(card.total) else f"{card.total:.3f}"
    lines = [f"total score {total} over {len(card.in_total)} items ({counts})"]
    if gate_report is not None:
        lines.append(f"gates: {'PASS' if gate_report.passed else 'FAIL'}")
        lines += [
            f"  [{'ok' if g.passed else 'FAILED'}] {g.name}: {g.message}" for g in gate_report.gates
        ]
    return lines


# ----------------------------------------------------------------------------- text


def to_text(card: Scorecard, gates=None, width: int = 30) -> str:
    """A fixed-width table for the terminal, then the total and the gates. Cells longer than
    ``width`` wrap onto continuation lines; item ids are never wrapped or cut."""
    report = _report(card, gates)
    headers = ("item", "kind", "role", "status", "score", "paper", "ours", "tolerance")
    rows = [
        (
            r.item_id,
            r.kind,
            {"calibration": "cal", "validation": "val"}.get(r.role, r.role),
            r.status,
            _score(r),
            r.reference,
            r.simulated,
            r.tolerance,
        )
        for r in card.results
    ]
    # the values and the tolerance wrap at spaces only (a name stays whole)
    wrap = textwrap.TextWrapper(width, break_long_words=False, break_on_hyphens=False).wrap
    wrapped = [[(wrap(c) or [""]) if i >= 5 else [c] for i, c in enumerate(row)] for row in rows]
    widths = [
        max([len(h)] + [len(line) for row in wrapped for line in row[i]])
        for i, h in enumerate(headers)
    ]
    line = "  ".join(h.ljust(w) for h, w in zip(headers, widths, strict=True))
    out = [card.title, line, "-" * len(line)]
    for row in wrapped:
        for k in range(max(len(cell) for cell in row)):
            cells = [cell[k] if k < len(cell) else "" for cell in row]
            out.append("  ".join(c.ljust(w) for c, w in zip(cells, widths, strict=True)).rstrip())
    out += [""] + summary_lines(card, report)
    return "\n".join(out) + "\n"


# ----------------------------------------------------------------------------- markdown


def to_markdown(card: Scorecard, gates=None) -> str:
    """A markdown table (job summaries, MLflow artifacts); full item ids and texts. Every text
    is escaped (``validate.text.md_literal``, ids as code spans ``md_code``): a case's name or
    suite, an item's id, value or unit from a catalogue show as written, never as markup."""
    from validate.text import md_code, md_literal

    report = _report(card, gates)
    out = [
        f"## {md_literal(card.title)}",
        "",
        "| item | kind | role | status | score | paper | ours | tolerance |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in card.results:
        cells = [r.kind, r.role, r.status, _score(r), r.reference, r.simulated, r.tolerance]
        out.append(f"| {md_code(r.item_id)} | " + " | ".join(md_literal(c) for c in cells) + " |")
    out += [""] + [f"- {md_literal(line.strip())}" for line in summary_lines(card, report)]
    return "\n".join(out) + "\n"


# ----------------------------------------------------------------------------- JUnit


def json_detail(detail: Mapping[str, Any]) -> str:
    def default(value):
        return value.tolist() if isinstance(value, np.generic | np.ndarray) else str(value)

    return json.dumps(detail, default=default, sort_keys=True)


#: Characters XML 1.0 cannot hold at all (escaped or not): C0 controls but tab, LF and CR,
#: lone surrogates, U+FFFE and U+FFFF.
_NOT_XML = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ud800-\udfff\ufffe\uffff]")


def _xml(text: object) -> str:
    """``text`` as XML 1.0 can hold it: ElementTree escapes markup (``<``, ``&``, quotes) but
    writes control characters as they are, which no XML parser reads; they become U+FFFD."""
    return _NOT_XML.sub("\ufffd", str(text))


def to_junit_xml(card: Scorecard, gates=None) -> str:
    """JUnit XML: one testcase per item (skipped when not scored, failed when invalid) and
    one per gate (failed when the gate fails). Names and messages are escaped by ElementTree;
    characters XML cannot hold are replaced (:func:`_xml`)."""
    report = _report(card, gates)
    cases = []  # (classname, name, outcome tag, its attributes or the text of system-out)
    for r in card.results:
        if r.status == INVALID:
            outcome = ("failure", {"message": r.message or "invalid", "type": "invalid"})
        elif not r.counted:
            outcome = ("skipped", {"message": r.status})
        else:
            detail = json_detail(r.detail)
            outcome = ("system-out", f"score={r.score:.4f} weight={r.weight:g} {detail}")
        cases.append(("validation.items", r.item_id, *outcome))
    for g in report.gates if report is not None else ():
        outcome = ("failure", {"message": g.message, "type": "gate"})
        outcome = ("system-out", g.message) if g.passed else outcome
        cases.append(("validation.gates", g.name, *outcome))
    suite = ET.Element("testsuite", name=_xml(card.title))
    for classname, name, tag, content in cases:
        case = ET.SubElement(suite, "testcase", classname=classname, name=_xml(name), time="0")
        if isinstance(content, str):
            ET.SubElement(case, tag).text = _xml(content)
        else:
            ET.SubElement(case, tag, {k: _xml(v) for k, v in content.items()})
    tags = [tag for _, _, tag, _ in cases]
    suite.set("tests", str(len(cases)))
    suite.set("failures", str(tags.count("failure")))
    suite.set("errors", "0")
    suite.set("skipped", str(tags.count("skipped")))
    root = ET.Element("testsuites")
    root.append(suite)
    ET.indent(root)
    return ET.tostring(root, encoding="unicode", xml_declaration=True) + "\n"


# ----------------------------------------------------------------------------- HTML


def anchor(item_id: str) -> str:
    """The HTML id of an item's row (``item-<id>`` with unsafe characters replaced)."""
    return "item-" + "".join(c if c.isalnum() or c in "-_." else "_" for c in item_id)
