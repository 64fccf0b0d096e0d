"""Text helpers of the reports: one markdown escaper and one markdown table writer."""

from __future__ import annotations

from collections.abc import Iterable, Sequence


def md_escape(text: object) -> str:
    """``text`` safe inside a markdown table cell (pipes escaped, newlines to spaces)."""
    return str(text).replace("|", "\\|").replace("\n", " ")


def markdown_table(header: Sequence[object], rows: Iterable[Sequence[object]]) -> str:
    """A GitHub-flavoured markdown table (cells escaped with :func:`md_escape`)."""
    lines = [
        "| " + " | ".join(md_escape(h) for h in header) + " |",
        "|" + "|".join("---" for _ in header) + "|",
    ]
    for row in rows:
        lines.append("| " + " | ".join(md_escape(c) for c in row) + " |")
    return "\n".join(lines)
