"""``report.html``: a case's validation report as one self-contained HTML page.

Written into the case's output directory and logged on the case's parent run, where MLflow's
artifact viewer shows it (the viewer fetches the file and renders it in a sandboxed
``<iframe>`` from a blob URL, so the page must not need the network or scripts). Everything is
inline: CSS in a ``<style>`` element, plots as base64 ``data:image/png`` URIs, no JavaScript.

Sections: the verdict (total score, gates), the gates with their thresholds, the scorecard
(status colours: pass / partial / fail / inconclusive / calibration / not scored; the paper's
value beside ours with units and tolerance; a link from each item to its plot), the readings of
ambiguous source statements (items tagged ``reading`` / ``derived_reading``, and the
parametric case's readings of Table 3's DIF row and of the 8-DOF body mass), the findings
(the parametric case: :func:`validate.findings.render` of the case's own tables) and the
figures.
"""

from __future__ import annotations

import base64
import html
import math
import re
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path

from validate.scoring import GateReport, ItemResult, Scorecard
from validate.scoring.formats import STATUS_CSS, anchor, gates_html_table

REPORT_NAME = "report.html"
READING_TAGS = ("reading", "derived_reading")

PAGE_CSS = """
body { font-family: -apple-system, 'Segoe UI', Helvetica, Arial, sans-serif; margin: 16px;
  color: #222; max-width: 1400px; }
h1 { font-size: 20px; } h2 { font-size: 17px; margin-top: 28px; } h3 { font-size: 15px; }
.verdict-box { display: inline-block; padding: 6px 12px; border-radius: 4px; font-weight: bold; }
.verdict-box.pass { background: #c8e6c9; } .verdict-box.fail { background: #ffcdd2; }
.legend span { display: inline-block; padding: 1px 6px; margin-right: 6px; border: 1px solid #ccc; }
.legend .pass { background: #c8e6c9; } .legend .partial { background: #fff3b0; }
.legend .fail { background: #ffcdd2; } .legend .inconclusive { background: #e1d5f0; }
.legend .calibration { background: #cfe3f7; } .legend .missing { background: #eeeeee; }
figure { margin: 12px 0 24px 0; } figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 12px; color: #444; }
table.md { border-collapse: collapse; font-size: 13px; margin: 8px 0; }
table.md th, table.md td { border: 1px solid #ccc; padding: 2px 6px; text-align: left; }
table.md th { background: #eee; }
.small { font-size: 12px; color: #555; }
"""

#: Which case plot shows an item, by the metric or signal its value is formed from
#: (``case.items.<id>.metric`` / ``.signal``, validate/cases/extract.py).
PLOT_OF_METRIC = {
    "rms_kN": "rms_vs_speed",
    "domfreq_hz": "domfreq_vs_speed",
    "dif": "dif_vs_speed",
    "P_dyn_kN": "wheel_loads",
    "psd": "wheel_load_psd",
}


# ----------------------------------------------------------------------------- markdown


def _inline(text: str) -> str:
    """Escape, then ``code`` and **bold** (the only inline markup the case tables use)."""
    out = html.escape(text)
    out = re.sub(r"`([^`]+)`", r"<code>\1</code>", out)
    return re.sub(r"\*\*([^*]+)\*\*", r"<b>\1</b>", out)


def _cells(line: str) -> list[str]:
    body = line.strip()
    body = body[1:] if body.startswith("|") else body
    body = body[:-1] if body.endswith("|") else body
    return [c.strip() for c in re.split(r"(?<!\\)\|", body)]


def markdown_to_html(text: str) -> str:
    """The subset of markdown that the case's tables and findings are written in: ``#``
    headings, paragraphs, ``-`` lists, pipe tables, ``code`` and **bold**."""
    out: list[str] = []
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        if not line.strip():
            i += 1
        elif line.startswith("#"):
            level = min(len(line) - len(line.lstrip("#")) + 1, 6)
            out.append(f"<h{level}>{_inline(line.lstrip('#').strip())}</h{level}>")
            i += 1
        elif line.lstrip().startswith("|"):
            block = []
            while i < len(lines) and lines[i].lstrip().startswith("|"):
                block.append(lines[i])
                i += 1
            rows = [_cells(b) for b in block if not re.fullmatch(r"[\s|:\-]+", b)]
            if not rows:
                continue

            def row(cells, tag):
                return "".join(
                    f"<{tag}>{_inline(c.replace(chr(92) + '|', '|'))}</{tag}>" for c in cells
                )

            table = ['<table class="md"><tr>' + row(rows[0], "th")]
            table += ["<tr>" + row(r, "td") for r in rows[1:]]
            out.append("</tr>".join(table) + "</tr></table>")
        elif line.lstrip().startswith("- "):
            items = []
            while i < len(lines) and lines[i].lstrip().startswith("- "):
                items.append(f"<li>{_inline(lines[i].lstrip()[2:])}</li>")
                i += 1
            out.append("<ul>" + "".join(items) + "</ul>")
        else:
            para = []
            while i < len(lines) and lines[i].strip() and lines[i].lstrip()[:1] not in ("#", "|"):
                if lines[i].lstrip().startswith("- "):
                    break
                para.append(lines[i].strip())
                i += 1
            out.append(f"<p>{_inline(' '.join(para))}</p>")
    return "\n".join(out)


# ----------------------------------------------------------------------------- pieces


def _png_uri(path: Path) -> str:
    return "data:image/png;base64," + base64.b64encode(Path(path).read_bytes()).decode("ascii")


def figure_anchor(path: Path) -> str:
    return "fig-" + re.sub(r"[^A-Za-z0-9_.-]", "_", Path(path).stem)


def plot_links(
    results: Iterable[ItemResult], specs: Mapping, plots: Sequence[Path]
) -> dict[str, str]:
    """``{item_id: "#fig-..."}``: each item's plot among ``plots``, where one exists.

    An item formed from a metric or signal the case plots (``case.items.<id>.metric``) links
    to that plot; a figure item ``F<n>...`` links to the first plot named ``fig<n>...`` (the
    parametric case's figures), else by its metric."""
    by_stem = {Path(p).stem: p for p in plots}
    links = {}
    for r in results:
        spec = specs.get(r.item_id) or {}
        target = None
        number = re.match(r"F(\d+)", r.item_id)
        if number:
            n = int(number.group(1))
            target = next(
                (p for s, p in sorted(by_stem.items()) if re.match(rf"fig{n}(?!\d)", s)), None
            )
        if target is None and isinstance(spec, Mapping):
            stem = PLOT_OF_METRIC.get(spec.get("metric") or spec.get("signal") or "")
            target = by_stem.get(stem)
        if target is not None:
            links[r.item_id] = "#" + figure_anchor(target)
    return links


def _readings_html(items: Iterable, card: Scorecard, out_dir: Path) -> str:
    """The readings of ambiguous source statements: tagged items, then the parametric
    case's reading tables (Table 3's DIF row, the 8-DOF body mass) when it wrote them."""
    esc = html.escape
    rows = []
    for item in items:
        if not set(item.tags) & set(READING_TAGS):
            continue
        try:
            r = card[item.id]
        except KeyError:
            continue
        score = "" if r.score is None else f"{r.score:.3f}"
        rows.append(
            f'<tr class="{_verdict_class(r)}"><td><a href="#{anchor(item.id)}"><code>'
            f"{esc(item.id)}</code></a></td><td>{esc(item.source_ref)}: "
            f"<i>{esc(item.source_quote)}</i></td><td>{esc(item.notes)}</td>"
            f"<td>{esc(r.reference)}</td><td>{esc(r.simulated)}</td>"
            f'<td class="verdict num">{score}</td></tr>'
        )
    parts = []
    if rows:
        parts.append(
            '<table class="scorecard"><tr><th>item</th><th>source statement</th>'
            "<th>the reading</th><th>paper (as read)</th><th>ours</th><th>score</th></tr>"
            + "".join(rows)
            + "</table>"
        )
    for name, heading in (
        ("table3.md", "## The two readings of the 'mean of DIF' row"),
        ("table4.md", "## The 8-DOF body mass"),
    ):
        path = Path(out_dir) / name
        if path.is_file():
            section = _md_section(path.read_text(), heading)
            if section:
                parts.append(markdown_to_html(section))
    if not parts:
        return "<p>This case scores no reading of an ambiguous statement.</p>"
    return "\n".join(parts)


def _md_section(text: str, heading_start: str) -> str:
    """The markdown section starting with a heading that begins with ``heading_start``."""
    lines = text.splitlines()
    for i, line in enumerate(lines):
        if line.startswith(heading_start):
            level = len(line) - len(line.lstrip("#"))
            end = next(
                (
                    j
                    for j in range(i + 1, len(lines))
                    if lines[j].startswith("#")
                    and len(lines[j]) - len(lines[j].lstrip("#")) <= level
                ),
                len(lines),
            )
            return "\n".join(lines[i:end])
    return ""


def _verdict_class(r: ItemResult) -> str:
    from validate.scoring.formats import verdict

    return verdict(r)


def _findings_html(out_dir: Path) -> str | None:
    """The parametric case's findings, rendered from its own tables, or None."""
    from validate import findings

    if not all((Path(out_dir) / name).is_file() for name in findings.FILES):
        return None
    text = findings.render(Path(out_dir), {"run_dir": str(Path(out_dir).resolve())})
    text = "\n".join(text.splitlines()[1:])  # the page's own H1
    return markdown_to_html(text)


def _figures_html(plots: Sequence[Path], out_dir: Path) -> str:
    out = []
    for path in plots:
        rel = Path(path).relative_to(out_dir) if Path(path).is_relative_to(out_dir) else path
        out.append(
            f'<figure id="{figure_anchor(path)}"><img alt="{html.escape(str(rel))}" '
            f'src="{_png_uri(path)}"><figcaption>{html.escape(str(rel))}</figcaption></figure>'
        )
    return "\n".join(out) if out else "<p>This case drew no figure.</p>"


# ----------------------------------------------------------------------------- page


def render(
    cfg: Mapping,
    card: Scorecard,
    gates: GateReport,
    items: Iterable,
    out_dir: Path,
    plots: Sequence[Path] = (),
) -> str:
    """The report page as one HTML string (see the module docstring)."""
    esc = html.escape
    case = cfg["case"]
    items = list(items)
    out_dir = Path(out_dir)
    total = "n/a" if math.isnan(card.total) else f"{card.total:.3f}"
    counts = ", ".join(f"{k} {v}" for k, v in sorted(card.status_counts().items()))
    links = plot_links(card.results, case.get("items") or {}, plots)
    verdict = "pass" if gates.passed else "fail"
    failed = ", ".join(gates.failed_names)
    findings = _findings_html(out_dir)
    body = [
        f"<h1>{esc(card.title)}</h1>",
        f"<p>{esc(str(case.get('description') or ''))}</p>",
        f'<p><span class="verdict-box {verdict}">gates: {verdict.upper()}</span> '
        f'&nbsp; total score <b id="score-total">{total}</b> over {len(card.in_total)} '
        f"counted items ({esc(counts)})"
        + (f"; failed: <code>{esc(failed)}</code>" if failed else "")
        + "</p>",
        '<p class="small">Contents: <a href="#gates">gates</a> · <a href="#scorecard">'
        'scorecard</a> · <a href="#readings">readings</a>'
        + (' · <a href="#findings">findings</a>' if findings else "")
        + ' · <a href="#figures">figures</a></p>',
        '<h2 id="gates">Acceptance gates</h2>',
        '<p class="small">A failed gate makes <code>python -m validate +case=...</code> exit 1.'
        "</p>",
        gates_html_table(gates),
        '<h2 id="scorecard">Scorecard</h2>',
        '<p class="legend small">'
        + "".join(
            f'<span class="{c}">{t}</span>'
            for c, t in (
                ("pass", "pass (score >= 0.9)"),
                ("partial", "partial"),
                ("fail", "fail (0) / invalid"),
                ("inconclusive", "inconclusive (not counted)"),
                ("calibration", "calibration (not counted)"),
                ("missing", "not scored"),
            )
        )
        + "</p>",
        card.to_html_table(link=lambda r: links.get(r.item_id)),
        '<h2 id="readings">Readings of ambiguous source statements</h2>',
        _readings_html(items, card, out_dir),
    ]
    if findings:
        body += ['<h2 id="findings">Findings</h2>', findings]
    body += ['<h2 id="figures">Figures</h2>', _figures_html(plots, out_dir)]
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>{esc(card.title)}</title><style>{STATUS_CSS}{PAGE_CSS}</style></head>"
        "<body>\n" + "\n".join(body) + "\n</body></html>\n"
    )


def write(
    cfg: Mapping,
    card: Scorecard,
    gates: GateReport,
    items: Iterable,
    out_dir: Path,
    files: Iterable[Path] = (),
) -> Path:
    """Write ``<out_dir>/report.html`` with the PNGs among ``files`` (and under
    ``<out_dir>/plots``) embedded; return its path."""
    out_dir = Path(out_dir)
    plots = [Path(f) for f in files if str(f).endswith(".png")]
    for extra in sorted((out_dir / "plots").rglob("*.png")) if (out_dir / "plots").is_dir() else ():
        if extra not in plots:
            plots.append(extra)
    path = out_dir / REPORT_NAME
    tmp = path.with_suffix(".html.tmp")
    tmp.write_text(render(cfg, card, gates, items, out_dir, plots), encoding="utf-8")
    tmp.replace(path)
    return path
