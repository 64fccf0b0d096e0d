"""Scorecard: statuses, weighted total, seeds, gates and the four report formats."""

from __future__ import annotations

import io
import math
import re
import textwrap
import xml.etree.ElementTree as ET

import numpy as np
import pandas as pd
import pytest

from validate.reference import load_catalogue, load_catalogue_file, load_digitised
from validate.scoring import Scorecard, Seeds, score_item

MLFLOW_KEY = re.compile(r"^[A-Za-z0-9_\-./ ]+$")

# A small catalogue written by the test, one item per rule family.
_ITEMS = textwrap.dedent(
    """\
    part: scorecard test
    defaults: {role: validation, conditions: {study: model}}
    items:
      - id: A.scalar
        source: {ref: Section 3, quote: "gross weight of 161.8 kN"}
        kind: MODEL
        quantity: static_kN.total
        value: 161.8
        unit: kN
        scoring: {rule: scalar, tolerance: {rel: 0.002, reason: test}}
      - id: B.seeds
        source: {ref: Table 3, quote: "0.180"}
        kind: ANAL
        quantity: rms_kN.rear_axle_mean
        value: 0.180
        unit: kN
        weight: 3
        scoring: {rule: scalar, tolerance: {rel: 0.05, reason: test}}
      - id: C.trend
        source: {ref: Section 5.2, quote: "tendency to increase with speed"}
        kind: CLAIM
        quantity: rms_kN.mean_all_wheels
        x_quantity: speed_kmh
        expected: increasing
        unit: kN
        scoring: {rule: trend, statistic: spearman, full_strength: 0.5, reason: test}
      - id: D.comparison
        source: {ref: Section 5.1, quote: "rigid a little greater"}
        kind: CLAIM
        quantity: rms_kN.mean_all_wheels
        expected: "a > b"
        operands: {a: {quantity: rms_kN.mean_all_wheels}, b: {quantity: rms_kN.mean_all_wheels}}
        unit: kN
        scoring: {rule: comparison, op: ">", margin: 0.02, reason: test}
      - id: E.range
        source: {ref: Section 5.3, quote: "between 1.5 Hz and 2.5 Hz"}
        kind: ANAL
        quantity: domfreq_hz.all_wheels
        range: [1.5, 2.5]
        unit: Hz
        scoring: {rule: range_set, widen: 0.1, reason: test}
    """
)


@pytest.fixture()
def items(tmp_path):
    path = tmp_path / "items.yaml"
    path.write_text(_ITEMS)
    return load_catalogue_file(path)


def _perfect_values():
    return {
        "A.scalar": 161.8,
        "B.seeds": Seeds([0.17, 0.18, 0.19]),
        "C.trend": ([30, 50, 70, 90], [0.1, 0.2, 0.25, 0.4]),
        "D.comparison": (0.62, 0.60),
        "E.range": [1.9, 2.0, 2.4],
    }


def test_perfect_values_score_one_and_pass(items):
    card = Scorecard.build(items, _perfect_values())
    assert all(r.status == "scored" for r in card.results)
    assert [r.score for r in card.results] == pytest.approx([1.0] * 5)
    assert card.total == pytest.approx(1.0)
    assert card.evaluate_gates({"min_total": 0.99, "hard": {"A.scalar": 1.0}}).passed


def test_weighted_total_and_statuses(items):
    values = _perfect_values()
    values["A.scalar"] = 161.8 * 1.004  # two tolerances off -> 0.5
    del values["C.trend"]
    card = Scorecard.build(items, values)
    assert card["A.scalar"].score == pytest.approx(0.5)
    assert card["C.trend"].status == "no simulated value"
    assert card["C.trend"].score is None
    # weights: B counts 3, the others 1; C is not counted
    assert card.total == pytest.approx((0.5 + 3 * 1.0 + 1.0 + 1.0) / 6)
    # weights given to the scorecard override the items'
    reweighted = Scorecard.build(items, values, weights={"B.seeds": 1.0})
    assert reweighted.total == pytest.approx((0.5 + 1.0 + 1.0 + 1.0) / 4)


def test_impossible_gate_fails_and_is_named(items):
    card = Scorecard.build(items, _perfect_values())
    report = card.evaluate_gates({"min_total": 1.01})
    assert not report.passed
    assert report.failed_names == ("min_total",)
    assert "min_total" in card.to_text({"min_total": 1.01})
    assert "FAILED" in card.to_text({"min_total": 1.01})


def test_hard_gates(items):
    values = _perfect_values()
    values["A.scalar"] = 170.0
    del values["C.trend"]
    card = Scorecard.build(items, values)
    report = card.evaluate_gates(
        {"hard": {"A.scalar": 0.5, "B.seeds": 0.9, "C.trend": 0.1, "Z.unknown": 0.1}}
    )
    assert set(report.failed_names) == {"hard.A.scalar", "hard.C.trend", "hard.Z.unknown"}
    messages = {g.name: g.message for g in report.failed}
    assert "not scored" in messages["hard.C.trend"]


def test_nan_is_invalid_scores_zero_and_fails(items):
    values = _perfect_values()
    values["A.scalar"] = math.nan
    values["C.trend"] = ([30, 50, 70], [0.1, math.inf, 0.3])
    card = Scorecard.build(items, values)
    for item_id in ("A.scalar", "C.trend"):
        assert card[item_id].status == "invalid"
        assert card[item_id].score == 0.0
    assert card.total == pytest.approx(5 / 7)  # B (weight 3), D, E score 1; A, C count 0
    report = card.evaluate_gates({})
    assert report.failed_names == ("no_invalid",)
    assert card.evaluate_gates({"allow_invalid": True}).passed


def test_gate_config_errors_and_empty_cards(items):
    card = Scorecard.build(items, {})
    with pytest.raises(ValueError, match="unknown gate"):
        card.evaluate_gates({"min_totl": 0.5})
    assert math.isnan(card.total)
    report = card.evaluate_gates({"min_total": 0.0, "min_scored": 1})
    assert set(report.failed_names) == {"min_total", "min_scored"}
    with pytest.raises(KeyError, match="unknown items"):
        Scorecard.build(items, {"A.scalr": 1.0})


def test_seeds_rules(items):
    # scalar: the reference inside the seeds' central interval scores 1 although the mean
    # is off by more than the tolerance
    card = Scorecard.build(items, {"B.seeds": Seeds([0.16, 0.17, 0.175, 0.22, 0.23])})
    assert card["B.seeds"].score == 1.0
    assert card["B.seeds"].detail["n_seeds"] == 5
    # comparison: paired seed by seed; one of two seeds contradicts the claim
    card = Scorecard.build(items, {"D.comparison": (Seeds([0.62, 0.58]), Seeds([0.60, 0.60]))})
    assert card["D.comparison"].score == pytest.approx(0.5)
    # trend: each seed scored, then averaged
    up = ([1, 2, 3, 4], [1, 2, 3, 4])
    down = ([1, 2, 3, 4], [4, 3, 2, 1])
    card = Scorecard.build(items, {"C.trend": Seeds([up, down])})
    assert card["C.trend"].score == pytest.approx(0.5)


def test_reports(items):
    card = Scorecard.build(items, _perfect_values())
    gates = {"min_total": 1.01, "hard": {"A.scalar": 0.9}}
    text = card.to_text(gates)
    assert all(item.id in text for item in items)
    markdown = card.to_markdown(gates)
    assert markdown.count("\n| `") == len(items)
    # JUnit: one testcase per item and per gate; the failed gate is a failure
    root = ET.fromstring(card.to_junit_xml(gates))
    suite = root.find("testsuite")
    cases = suite.findall("testcase")
    gate_names = [c.get("name") for c in cases if c.get("classname") == "validation.gates"]
    assert gate_names == ["min_total", "hard.A.scalar", "no_invalid"]
    assert int(suite.get("tests")) == len(items) + 3
    assert int(suite.get("failures")) == 1
    failed = [c.get("name") for c in cases if c.find("failure") is not None]
    assert failed == ["min_total"]
    # DataFrame / CSV
    frame = card.to_dataframe()
    assert list(frame["id"]) == [item.id for item in items]
    assert {"status", "score", "weight", "reference", "simulated"} <= set(frame.columns)
    buffer = io.StringIO()
    frame.to_csv(buffer, index=False)
    assert pd.read_csv(io.StringIO(buffer.getvalue()))["score"].tolist() == pytest.approx([1.0] * 5)


def test_skipped_items_in_junit(items):
    card = Scorecard.build(items, {"A.scalar": 161.8})
    suite = ET.fromstring(card.to_junit_xml()).find("testsuite")
    assert int(suite.get("skipped")) == 4


def _documented_tolerance(item) -> float:
    """docs/validation.md, scalar: the largest of abs, rel x |ref| and resolution_multiple x
    resolution, worked out here from the item's fields."""
    t = item.scoring.tolerance
    parts = []
    if t.abs is not None:
        parts.append(t.abs)
    if t.rel is not None:
        parts.append(t.rel * abs(item.value))
    if t.resolution_multiple is not None:
        parts.append(t.resolution_multiple * item.resolution)
    return max(parts)


def test_whole_catalogue_scores_an_offset_as_documented():
    # Every scalar item of the real catalogue is given a value two tolerances off its
    # reference (or, for an exact item, one unit off), and must score what docs/validation.md
    # says: (k - 2) / (k - 1) with k = zero_at, 0 for an exact item. The total is their
    # weighted mean. (Scoring items against their own values could only ever give 1.)
    catalogue = load_catalogue()
    values, expected, weights = {}, {}, {}
    for item in catalogue:
        if item.value is None or item.figure_data is not None or item.scoring.rule != "scalar":
            continue
        tol = _documented_tolerance(item)
        k = item.scoring.zero_at
        if tol == 0:
            values[item.id], expected[item.id] = item.value + 1.0, 0.0
        else:
            values[item.id], expected[item.id] = item.value + 2 * tol, max(0.0, (k - 2) / (k - 1))
        weights[item.id] = item.weight
    assert len(values) > 100  # the catalogue's scalar items, not a handful
    card = Scorecard.build(catalogue, values)
    scored = {r.item_id: r for r in card.results if r.item_id in values}
    calibration = {i for i in expected if catalogue[i].role == "calibration"}
    assert calibration  # the catalogue's calibration targets are among them
    for item_id, score in expected.items():
        status = "calibration" if item_id in calibration else "scored"
        assert scored[item_id].status == status, item_id
        assert scored[item_id].score == pytest.approx(score, abs=1e-12), item_id
    counted = [i for i in expected if i not in calibration]  # calibration is never counted
    total = sum(weights[i] * expected[i] for i in counted) / sum(weights[i] for i in counted)
    metrics = card.metrics()
    assert metrics["score.total"] == pytest.approx(total, rel=1e-12)
    n_claims = sum(1 for i in counted if catalogue[i].kind == "CLAIM")  # also score.claim.*
    assert len(metrics) == len(counted) + n_claims + 1
    assert all(MLFLOW_KEY.match(key) for key in metrics)
    # figure items without data say so; no value was invented for them
    figure = [r for r in card.results if r.item_id.startswith("F")]
    assert figure and all(r.status == "no reference data" for r in figure)


def test_figure_item_with_wrong_channel_names(tmp_path):
    item = load_catalogue()["F19a.7dof.scr.wheel_domfreq_vs_speed"]
    text = "FL,,FR,\nX,Y,X,Y\n30,1.0,30,1.1\n60,2.0,60,2.1\n"
    (tmp_path / item.figure_data.file).write_text(text)
    digitised = load_digitised(tmp_path)
    result = score_item(item, {"RL": ([30, 60], [1.0, 2.0])}, digitised)
    assert result.status == "no simulated value"
    lines = {"FL": ([20, 70], [1.0, 2.0]), "FR": ([20, 70], [1.1, 2.1])}
    result = score_item(item, lines, digitised)
    assert result.status == "scored"
    # points at 30 and 60 km/h interpolated on the simulated line: 1.2 and 1.8 (and +0.1)
    # tolerance 15 % of each point: errors of 1.33 and 0.67 tolerances -> 0.833 and 1
    expected_fl = np.mean([(3 - 0.2 / 0.15) / 2, 1.0])
    assert result.detail["FL"]["score"] == pytest.approx(expected_fl)
