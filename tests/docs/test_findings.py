"""docs/findings.md is generated (python -m validate.findings) and must match its numbers:
re-rendering it from docs/findings/ (the parametric run's files) gives the committed page."""

import json
from pathlib import Path

from validate.findings import FILES, render

DOCS = Path(__file__).resolve().parents[2] / "docs"


def test_findings_page_matches_its_data():
    data = DOCS / "findings"
    for name in (*FILES, "source.json"):
        assert (data / name).is_file(), name
    source = json.loads((data / "source.json").read_text())
    assert (DOCS / "findings.md").read_text() == render(data, source) + "\n"


def test_findings_cover_every_table3_cell_and_claim():
    import pandas as pd

    data = DOCS / "findings"
    page = (DOCS / "findings.md").read_text()
    t3 = pd.read_csv(data / "table3.csv")
    assert len(t3) == 30  # 6 columns x 5 quantities
    card = pd.read_csv(data / "scorecard.csv")
    for claim in card[card["kind"] == "CLAIM"]["id"]:
        assert f"`{claim}`" in page, claim
    assert "Reading of the DIF row" in page
