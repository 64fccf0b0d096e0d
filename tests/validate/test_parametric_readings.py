"""Readings of ambiguous source statements, side by side (issue 8, "Readings")."""

import pandas as pd
import pytest

from validate.cases.parametric.tables import (
    DIF_READINGS,
    dif_reading_scores,
    mass_reading_table,
)


def test_the_text_mass_reading_reproduces_the_texts_weight():
    frame = mass_reading_table()
    weights = frame.groupby("reading")["gross_weight_kN"].first()
    assert weights["table2"] == pytest.approx(200.6, abs=0.05)  # Table 2's masses
    assert weights["text"] == pytest.approx(190.8, abs=0.05)  # the paper's text
    assert set(frame["reading"]) == {"table2", "text"}
    assert (frame["rel_error"] >= 0).all()


def test_dif_readings_differ_by_less_than_the_items_tolerance():
    """The two readings of Table 3's DIF row differ by at most 0.016 per cell, inside the
    items' 0.03 tolerance: a simulation that reproduced either exactly scores 1 under both,
    and the table says the readings cannot be told apart; one 0.05 off one reading's 7-DOF
    cell (and on the other side of the other's) separates them."""
    stems = ["scr", "uer", "7dof", "8dof", "short", "medium"]

    def frame(values):
        return pd.DataFrame(
            {
                "quantity": ["mean DIF"] * 6,
                "ours_mean": values,
                "paper_reading_A": [DIF_READINGS["A"][s] for s in stems],
                "paper_reading_B": [DIF_READINGS["B"][s] for s in stems],
            }
        )

    gaps = [abs(DIF_READINGS["A"][s] - DIF_READINGS["B"][s]) for s in stems]
    assert max(gaps) == pytest.approx(0.016) and min(gaps) == 0.0
    exact_b = dif_reading_scores(frame([DIF_READINGS["B"][s] for s in stems]))
    assert exact_b == {"A": 1.0, "B": 1.0}
    values = [DIF_READINGS["B"][s] for s in stems]
    values[2] = DIF_READINGS["B"]["7dof"] - 0.05  # 1.086: 0.05 below B, 0.064 below A
    split = dif_reading_scores(frame(values))
    assert split["B"] > split["A"]
