"""Text helpers of the reports: markdown escapers, one markdown table writer, one number
formatter.

Three escapers, by what the text is: :func:`md_literal` for plain text that must show as it is
(a case's name and suite, an item's values and units, a gate's message: anything that came
from a config or a catalogue), :func:`md_code` for a name shown as code (an item id), and
:func:`md_escape` for a table cell that is markdown already (a code span the caller wrote).
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Sequence

#: Characters CommonMark and GitHub's extensions give a meaning to wherever they are in a
#: line: emphasis, code, raw HTML and entities, table cells, strikethrough, math, and the
#: closing ``#`` of a heading (block syntax at a line's start never applies: the escaped text
#: follows "## ", "| " or "- ").
_MD_ALWAYS = re.compile(r"([\\`*<>&|~$#])")
#: ``_`` at a word's edge (within a word, ``a_b``, it never opens or closes emphasis).
_MD_EDGE_UNDERSCORE = re.compile(r"(?<![A-Za-z0-9])_|_(?![A-Za-z0-9])")
#: ``]`` that would close a link, an image or a reference, or start a link definition.
_MD_LINK_CLOSE = re.compile(r"\](?=[(\[:])")


def _one_line(text: object) -> str:
    return " ".join(str(text).splitlines())


def md_literal(text: object) -> str:
    """``text`` as plain text in markdown, on one line: a renderer (GitHub, MLflow) shows it
    as it is, never as emphasis, a link, an image, HTML or a table cell's end.

    >>> md_literal("x<script>alert(1)</script>*_[a](b)")
    'x\\\\<script\\\\>alert(1)\\\\</script\\\\>\\\\*\\\\_[a\\\\](b)'
    >>> md_literal("[FAILED] min_total: total 0.3 vs min 0.5")
    '[FAILED] min_total: total 0.3 vs min 0.5'
    """
    text = _MD_ALWAYS.sub(r"\\\1", _one_line(text))
    text = _MD_EDGE_UNDERSCORE.sub(r"\\_", text)
    return _MD_LINK_CLOSE.sub(r"\\]", text)


def md_code(text: object) -> str:
    """``text`` as a code span inside a markdown table cell: a fence of more backticks than
    any run of them in ``text``, and ``|`` escaped (GitHub splits cells at a pipe even in a
    code span).

    >>> md_code("S2.7dof.n_dof")
    '`S2.7dof.n_dof`'
    >>> md_code("a`b|c")
    '``a`b\\\\|c``'
    """
    text = _one_line(text).replace("|", "\\|")
    fence = "`" * (max((len(run) for run in re.findall("`+", text)), default=0) + 1)
    pad = " " if text.startswith("`") or text.endswith("`") else ""
    return f"{fence}{pad}{text}{pad}{fence}"


def md_escape(text: object) -> str:
    """``text``, markdown already, safe inside a markdown table cell (pipes escaped, newlines
    to spaces); plain text from a config or catalogue takes :func:`md_literal`."""
    return str(text).replace("|", "\\|").replace("\n", " ")


def markdown_table(header: Sequence[object], rows: Iterable[Sequence[object]]) -> str:
    """A GitHub-flavoured markdown table (cells escaped with :func:`md_escape`)."""
    lines = [header, *rows]
    cells = ["| " + " | ".join(md_escape(c) for c in line) + " |" for line in lines]
    return "\n".join([cells[0], "|" + "|".join("---" for _ in header) + "|", *cells[1:]])


def fmt_number(value: object, fmt: str, missing: str = "-") -> str:
    """``value`` formatted with ``fmt``; ``missing`` where it is not a finite number."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        return missing
    return format(number, fmt) if math.isfinite(number) else missing
