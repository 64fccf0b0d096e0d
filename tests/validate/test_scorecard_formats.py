"""The scorecard's report forms (issue 12): units never ambiguous, range / figure items show
their numbers, names never cut in markdown, the console form wraps instead."""

from __future__ import annotations

import html
import re
import textwrap

import numpy as np
import pytest

from validate.reference import Curve, load_catalogue_file
from validate.scoring import Scorecard, Seeds

LONG_ID = "F10.umeda.acc.analysis.front_axle_vertical_acceleration_at_the_measured_speed"

_ITEMS = textwrap.dedent(
    f"""\
    part: formats test
    defaults: {{role: validation, conditions: {{study: model}}}}
    items:
      - id: V.daf
        source: {{ref: Section 7, quote: "DAF 1.0482"}}
        kind: MODEL
        quantity: daf.mid
        value: 1.0482
        unit: "-"
        scoring: {{rule: scalar, tolerance: {{abs: 0.005, reason: test}}}}
      - id: V.ratio
        source: {{ref: Section 7, quote: "ratio 0.5"}}
        kind: MODEL
        quantity: ratio
        value: 0.5
        unit: "1"
        scoring: {{rule: scalar, tolerance: {{rel: 0.1, reason: test}}}}
      - id: R.range
        source: {{ref: Section 5.3, quote: "between 0.8 Hz and 3 Hz"}}
        kind: ANAL
        quantity: domfreq_hz.all_wheels
        range: [0.8, 3.0]
        unit: Hz
        scoring: {{rule: range_set, reason: test}}
      - id: S.range
        source: {{ref: Section 5.3, quote: "between 1 and 3 Hz"}}
        kind: ANAL
        quantity: domfreq_hz.mean
        range: [1.0, 3.0]
        unit: Hz
        scoring: {{rule: range, reason: test}}
      - id: {LONG_ID}
        source: {{ref: Fig. 10, quote: "acceleration"}}
        kind: ANAL
        quantity: acc_bounce
        unit: m/s^2
        x_quantity: t_s
        x_unit: s
        figure_data: {{file: {LONG_ID}.csv}}
        scoring: {{rule: curve_iso18571, reason: test}}
    """
)


@pytest.fixture()
def items(tmp_path):
    path = tmp_path / "items.yaml"
    path.write_text(_ITEMS)
    return load_catalogue_file(path)


def _card(items):
    rng = np.random.default_rng(3)
    t = np.linspace(0.0, 2.0, 201)
    values = {
        "V.daf": 1.0501,
        "V.ratio": 0.52,
        "R.range": Seeds([[0.82, 1.4, 2.2], [1.1, 2.9, 2.0]]),
        "S.range": Seeds([1.2, 1.9, 2.4, 2.1, 1.5]),
        LONG_ID: Seeds([Curve(t, np.sin(5 * t) + 0.1 * rng.normal(size=t.size)) for _ in range(3)]),
    }
    return Scorecard.build(items, values, title="formats")


def test_dimensionless_values_carry_no_unit(items):
    card = _card(items)
    for item_id in ("V.daf", "V.ratio"):
        r = card[item_id]
        assert r.unit == ""
        for text in (r.reference, r.simulated, r.tolerance):
            assert not re.search(r"\d -|\s-$|\s1$", text), text
    assert card["V.daf"].reference == "1.0482"
    assert card["V.daf"].simulated == "1.05"
    assert card["V.daf"].tolerance == "+-0.005"
    assert card["V.ratio"].tolerance == "+-0.05"
    for form in (card.to_text(), card.to_markdown()):
        assert "1.0482 -" not in form and "1.05 -" not in form


def test_units_shown_beside_both_values(tmp_path):
    path = tmp_path / "one.yaml"
    path.write_text(
        textwrap.dedent(
            """\
            part: unit
            defaults: {role: validation, conditions: {study: model}}
            items:
              - id: W.kN
                source: {ref: Section 3, quote: "161.8 kN"}
                kind: MODEL
                quantity: static_kN.total
                value: 161.8
                unit: kN
                scoring: {rule: scalar, tolerance: {rel: 0.002, reason: test}}
            """
        )
    )
    r = Scorecard.build(load_catalogue_file(path), {"W.kN": 161.96})["W.kN"]
    assert (r.reference, r.simulated, r.unit) == ("161.8 kN", "162 kN", "kN")
    assert r.tolerance == f"+-{0.002 * 161.8:.3g} kN"


def test_range_items_show_their_numbers(items):
    card = _card(items)
    # a set pooled over seeds: its extent, the number of seeds and how much lies inside
    text = card["R.range"].simulated
    assert text.startswith("[0.82, 2.9] Hz over 2 seeds"), text
    assert "6 values" in text and "100 % inside" in text
    # a scalar range item over seeds: the seeds' central interval with the unit
    lo, hi = card["S.range"].detail["seed_interval"]
    assert card["S.range"].simulated.startswith(f"[{lo:.3g}, {hi:.3g}] Hz"), card[
        "S.range"
    ].simulated
    assert "5 seeds" in card["S.range"].simulated
    assert card["S.range"].reference == "[1, 3] Hz"


def test_figure_items_show_their_numbers_and_full_names(items):
    card = _card(items)
    r = card[LONG_ID]
    assert r.status == "no reference data"
    assert r.simulated.startswith("3 seeds of curve (201 points, y in [")
    assert r.simulated.endswith("m/s^2) (first seed)")
    markdown = card.to_markdown()
    assert f"`{LONG_ID}`" in markdown and f"figure ({LONG_ID}.csv)" in markdown
    assert "..." not in markdown


def test_console_form_wraps_long_cells_without_cutting(items):
    card = _card(items)
    text = card.to_text(width=20)
    assert "..." not in text
    assert LONG_ID in text  # ids are never wrapped
    # the reference wraps onto a continuation line, its file name whole
    assert f"({LONG_ID}.csv)" in text
    row = [i for i, line in enumerate(text.splitlines()) if line.startswith(LONG_ID)][0]
    continuation = text.splitlines()[row + 1]
    assert continuation.startswith(" ") and f"({LONG_ID}.csv)" in continuation


def test_total_counts_only_weighted_items(tmp_path):
    """An item of weight 0 (another reading of an ambiguous statement) is scored and shown,
    but neither the total nor the "over N items" of the summary counts it."""
    path = tmp_path / "weights.yaml"
    path.write_text(
        textwrap.dedent(
            """\
            part: weights
            defaults: {role: validation, conditions: {study: model}}
            items:
              - id: A.adopted
                source: {ref: Section 5, quote: "1.0"}
                kind: MODEL
                quantity: a
                value: 1.0
                unit: "-"
                scoring: {rule: scalar, tolerance: {abs: 0.1, reason: test}}
              - id: A.adopted.reading_B
                source: {ref: Section 5, quote: "1.0"}
                kind: MODEL
                quantity: a
                value: 2.0
                unit: "-"
                weight: 0
                scoring: {rule: scalar, tolerance: {abs: 0.1, reason: test}}
            """
        )
    )
    card = Scorecard.build(
        load_catalogue_file(path), {"A.adopted": 1.0, "A.adopted.reading_B": 1.0}
    )
    assert len(card.counted) == 2 and len(card.in_total) == 1
    assert card.total == pytest.approx(1.0)
    assert "over 1 items" in card.to_text()


def test_a_rule_that_raises_is_a_bug_not_an_invalid_item(items, monkeypatch):
    """Data a rule cannot score (ValueError) make the item invalid; any other exception in a
    rule is a defect and propagates (the app exits 3 with its traceback hint)."""
    from validate.scoring import items as scoring_items

    def broken(item, simulated, digitised):
        raise KeyError("a bug in the rule")

    monkeypatch.setitem(scoring_items._RULES, "scalar", broken)
    with pytest.raises(KeyError, match="a bug in the rule"):
        _card(items)

    def unscorable(item, simulated, digitised):
        raise ValueError("too few points")

    monkeypatch.setitem(scoring_items._RULES, "scalar", unscorable)
    assert _card(items)["V.daf"].status == "invalid"


# ------------------------------------------------------------------- markup from the inputs

HOSTILE = "x<script>alert(1)</script>*_[a](b)"


@pytest.fixture()
def hostile_card(tmp_path):
    """A scorecard whose every text from the inputs is markup: the case's suite (the title;
    a case name is a plain name), an item's unit and notes from a catalogue of one's own, an
    invalid item's message, a hard gate on an item id that is not there."""
    from validate.cases.report import card_title

    path = tmp_path / "hostile.yaml"
    path.write_text(
        textwrap.dedent(
            f"""\
            part: hostile
            defaults: {{role: validation, conditions: {{study: model}}}}
            items:
              - id: H.a_b
                source: {{ref: "Section <b>7</b>", quote: "{HOSTILE}"}}
                kind: MODEL
                quantity: daf.mid
                value: 1.0482
                unit: "{HOSTILE}"
                notes: "{HOSTILE}"
                scoring: {{rule: scalar, tolerance: {{abs: 0.005, reason: "{HOSTILE}"}}}}
              - id: H.nan
                source: {{ref: Section 7, quote: "q"}}
                kind: MODEL
                quantity: ratio
                value: 0.5
                unit: "1"
                scoring: {{rule: scalar, tolerance: {{rel: 0.1, reason: test}}}}
            """
        )
    )
    items = load_catalogue_file(path)
    title = card_title({"name": "tno", "suite": HOSTILE + "\x07"})
    card = Scorecard.build(items, {"H.a_b": 1.05, "H.nan": float("nan")}, title=title)
    assert card["H.nan"].status == "invalid"
    return card, card.evaluate_gates({"hard": {f"{HOSTILE} id": 1.0}})


def _markdown_html(text: str) -> str:
    """The HTML a CommonMark renderer with GitHub's tables and raw HTML on makes of it."""
    from markdown_it import MarkdownIt

    return MarkdownIt("commonmark", {"html": True}).enable(["table", "strikethrough"]).render(text)


def test_markdown_shows_markup_from_the_inputs_as_text(hostile_card):
    card, gates = hostile_card
    rendered = _markdown_html(card.to_markdown(gates))
    shown = html.escape(HOSTILE, quote=False)
    assert f"<h2>vbisim validation: case tno ({shown}\x07)</h2>" in rendered, rendered
    assert f"<td>1.0482 {shown}</td>" in rendered and f"<td>1.05 {shown}</td>" in rendered
    assert f"[FAILED] hard.{shown} id: item not in the scorecard" in rendered
    for tag in ("<script", "<a ", "<em>", "<strong>", "<img", "<del>"):
        assert tag not in rendered, (tag, rendered)
    rows = [ln for ln in card.to_markdown(gates).splitlines() if ln.startswith("| `")]
    assert all(len(re.findall(r"(?<!\\)\|", row)) == 9 for row in rows)  # 8 cells each


def test_junit_xml_holds_markup_from_the_inputs_as_text(hostile_card):
    import xml.etree.ElementTree as ET

    card, gates = hostile_card
    text = card.to_junit_xml(gates)
    assert "<script" not in text
    suite = ET.fromstring(text).find("testsuite")  # parses: the BEL became U+FFFD
    assert suite.get("name") == f"vbisim validation: case tno ({HOSTILE}\ufffd)"
    names = [case.get("name") for case in suite.iter("testcase")]
    assert f"hard.{HOSTILE} id" in names


def test_report_html_holds_markup_from_the_inputs_as_text(hostile_card, tmp_path):
    from validate.html_report import render

    card, gates = hostile_card
    cfg = {"case": {"name": "tno", "suite": "tno", "description": HOSTILE}}
    page = render(cfg, card, gates, [], tmp_path)
    for raw in ("<script", "<b>7</b>"):  # the inputs' markup, never as markup
        assert raw not in page, page[max(0, page.find(raw) - 300) : page.find(raw) + 100]
    assert html.escape(HOSTILE) in page
