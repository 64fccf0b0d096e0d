"""Items the scorer shows but never counts (issue 8, "Calibration never scored, enforced in
code"; "inconclusive" seed spreads)."""

import pytest

from validate.reference import load_catalogue
from validate.scoring import Scorecard, Seeds

CALIBRATION = "T3.scr.rear.rms_mean_kN"  # role: calibration (the SCR stand-in's level)
VALIDATION = "T3.scr.front.rms_mean_kN"  # 0.135 kN, 20 % tolerance


@pytest.fixture(scope="module")
def catalogue():
    return load_catalogue()


def test_a_calibration_item_listed_in_a_case_is_not_counted(catalogue):
    assert catalogue[CALIBRATION].role == "calibration"
    items = [catalogue[CALIBRATION], catalogue[VALIDATION]]
    # the calibration item far off (it would score 0), the validation item on target
    card = Scorecard.build(items, {CALIBRATION: 10.0, VALIDATION: 0.135})
    assert card[CALIBRATION].status == "calibration"
    assert card[CALIBRATION].score == 0.0  # still computed and shown
    assert card[VALIDATION].status == "scored" and card[VALIDATION].score == 1.0
    assert card.total == 1.0
    metrics = card.metrics()
    assert metrics["score.total"] == 1.0
    assert not any(CALIBRATION in key for key in metrics)
    assert "calibration" in card.to_text()


def test_a_seed_spread_wider_than_the_acceptance_band_is_inconclusive(catalogue):
    item = catalogue[VALIDATION]
    tolerance = 0.2 * 0.135
    wide = Seeds([0.135 - 3 * tolerance, 0.135, 0.135 + 3 * tolerance])
    narrow = Seeds([0.134, 0.135, 0.136])
    card = Scorecard.build([item], {VALIDATION: wide})
    result = card[VALIDATION]
    assert result.status == "inconclusive" and "wider than the acceptance band" in result.message
    assert result.score == 1.0  # the reference lies inside the spread, which proves nothing
    assert card.counted == () and "score.total" not in card.metrics()
    assert Scorecard.build([item], {VALIDATION: narrow})[VALIDATION].status == "scored"


def test_claims_are_logged_under_score_claim(catalogue):
    claim = catalogue["S5.2.claim.dif_uer_gt_scr"]
    card = Scorecard.build([claim], {claim.id: (1.2, 1.06)})
    assert card.metrics()[f"score.claim.{claim.id}"] == card[claim.id].score
