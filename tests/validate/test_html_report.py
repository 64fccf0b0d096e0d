"""report.html (issue 12): self-contained, the scorecard with colours and units, the gates,
the readings, links from items to their plots, the figures and the findings."""

from __future__ import annotations

import base64
import re
import shutil
from html.parser import HTMLParser
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

from validate import findings, html_report  # noqa: E402
from validate.reference import load_catalogue  # noqa: E402
from validate.scoring import Scorecard, Seeds  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]


class _Collect(HTMLParser):
    def __init__(self):
        super().__init__()
        self.ids, self.hrefs, self.srcs, self.tags = set(), [], [], set()

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        self.tags.add(tag)
        if "id" in attrs:
            self.ids.add(attrs["id"])
        if "href" in attrs:
            self.hrefs.append(attrs["href"])
        if "src" in attrs:
            self.srcs.append(attrs["src"])


def _png(path: Path) -> Path:
    fig, ax = plt.subplots(figsize=(2, 1.5))
    ax.plot([0, 1], [0, 1])
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=50)
    plt.close(fig)
    return path


@pytest.fixture(scope="module")
def catalogue():
    return load_catalogue()


def _case(catalogue, ids):
    return [catalogue[i] for i in ids]


def test_report_is_self_contained_and_links_items_to_plots(tmp_path, catalogue):
    ids = [
        "S3.7dof.gross_weight_kN",
        "T4.7dof.bounce_hz",
        "F12a.tno.rms_kN.exp_mean",
        "S5.3.7dof.scr.wheel_domfreq_range_hz",
    ]
    items = _case(catalogue, ids)
    values = {
        "S3.7dof.gross_weight_kN": 161.96,
        "T4.7dof.bounce_hz": 1.918,
        "F12a.tno.rms_kN.exp_mean": Seeds([0.3, 0.35, 0.31]),
        "S5.3.7dof.scr.wheel_domfreq_range_hz": Seeds([[1.6, 2.4], [2.1, 3.7]]),
    }
    card = Scorecard.build(items, values, title="vbisim validation: case t")
    gates = card.evaluate_gates({"min_total": 0.99, "hard": {"S3.7dof.gross_weight_kN": 0.9}})
    cfg = {
        "case": {
            "name": "t",
            "description": "a test case",
            "items": {
                "F12a.tno.rms_kN.exp_mean": {"from": "sweep", "metric": "rms_kN"},
                "T4.7dof.bounce_hz": {"from": "model", "metric": "vehicle_freq_hz.bounce"},
            },
        }
    }
    plot = _png(tmp_path / "plots" / "rms_vs_speed.png")
    path = html_report.write(cfg, card, gates, items, tmp_path, [plot])
    assert path == tmp_path / "report.html"
    text = path.read_text()
    parsed = _Collect()
    parsed.feed(text)
    # self-contained: no script, no network, the plot embedded as a data URI
    assert "script" not in parsed.tags
    assert not re.search(r"(src|href)=\"(https?:)?//", text)
    assert parsed.srcs and all(s.startswith("data:image/png;base64,") for s in parsed.srcs)
    assert base64.b64decode(parsed.srcs[0].split(",", 1)[1]) == plot.read_bytes()
    # every in-page link points at an element of the page; the rms item links to its plot
    assert all(h.startswith("#") and h[1:] in parsed.ids for h in parsed.hrefs), parsed.hrefs
    row = re.search(r'<tr id="item-F12a\.tno\.rms_kN\.exp_mean"[^>]*>(.*?)</tr>', text).group(1)
    assert 'href="#fig-rms_vs_speed"' in row
    assert "href" not in re.search(r'<tr id="item-T4\.7dof\.bounce_hz"[^>]*>(.*?)</tr>', text)[1]
    # the verdict, total and gates with thresholds; failed gate named
    assert f'<b id="score-total">{card.total:.3f}</b>' in text
    assert "gates: FAIL" in text and "min_total" in text
    assert '<td class="num">0.99</td>' in text and '<td class="num">0.9</td>' in text
    # paper beside ours with units
    assert "<td>161.8 kN</td><td>162 kN</td>" in text
    assert "[1.6, 3.7] Hz over 2 seeds" in text
    # colour classes: bounce frequency far off -> fail; weight -> pass
    assert re.search(r'<tr id="item-T4\.7dof\.bounce_hz" class="fail"', text)
    assert re.search(r'<tr id="item-S3\.7dof\.gross_weight_kN" class="pass"', text)
    assert "This case scores no reading" in text


def test_report_shows_readings_and_findings(tmp_path, catalogue):
    readings = [i for i in catalogue if {"reading", "derived_reading"} & set(i.tags)][:3]
    assert readings, "the catalogue has items tagged as readings"
    card = Scorecard.build(readings, {}, title="readings")
    gates = card.evaluate_gates({})
    for name in findings.FILES:  # a parametric case's tables: the findings section renders
        shutil.copyfile(ROOT / "docs" / "findings" / name, tmp_path / name)
    (tmp_path / "table4.md").write_text(
        "# Table 4\n\nx\n\n## The 8-DOF body mass: two readings\n\n| reading | error |\n"
        "|---|---|\n| table2 | 9.1 % |\n| text | 7.5 % |\n\nThe text reading agrees better.\n"
    )
    cfg = {"case": {"name": "p", "items": {}}}
    text = html_report.write(cfg, card, gates, readings, tmp_path).read_text()
    section = text.split('id="readings"')[1].split('id="findings"')[0]
    for item in readings:
        assert f'href="#item-{item.id}"' in section
    assert "<td>table2</td><td>9.1 %</td>" in section
    findings_part = text.split('id="findings"')[1]
    assert "Table 3: correlation between RMS values and DIF" in findings_part
    assert "<table" in findings_part and "Reading of the DIF row" in findings_part


def test_markdown_subset():
    html = html_report.markdown_to_html(
        "## Head `x`\n\ntext **bold** and\nmore\n\n- one\n- two\n\n| a | b \\| c |\n|---|---|\n"
        "| 1 | 2 |\n"
    )
    assert "<h3>Head <code>x</code></h3>" in html
    assert "<p>text <b>bold</b> and more</p>" in html
    assert "<ul><li>one</li><li>two</li></ul>" in html
    assert "<th>a</th><th>b | c</th>" in html and "<td>1</td><td>2</td>" in html
