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


def test_dif_readings_score_the_reading_the_values_follow():
    """A simulation that reproduced reading B exactly scores 1 under B and less under A."""
    stems = ["scr", "uer", "7dof", "8dof", "short", "medium"]
    frame = pd.DataFrame(
        {
            "quantity": ["mean DIF"] * 6,
            "ours_mean": [DIF_READINGS["B"][s] for s in stems],
            "paper_reading_A": [DIF_READINGS["A"][s] for s in stems],
            "paper_reading_B": [DIF_READINGS["B"][s] for s in stems],
        }
    )
    scores = dif_reading_scores(frame)
    assert scores["B"] == 1.0 and scores["A"] < 1.0
    # the readings differ only in the four vehicle and span cells, not the road pair
    assert all(DIF_READINGS["A"][s] == DIF_READINGS["B"][s] for s in ("scr", "uer"))
