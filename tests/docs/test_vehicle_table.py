"""docs/vehicles.md carries the trucks' modal table; it must match the code.

Regenerate the table with ``python tests/docs/test_vehicle_table.py`` and paste it between
the ``<!-- modal-table -->`` markers.
"""

from pathlib import Path

import yaml

from validate.reference import table4
from vbisim.vehicle import build_vehicle, vehicle_modes

ROOT = Path(__file__).resolve().parents[2]


def modal_table() -> str:
    lines = [
        "| truck | mode | share | f undamped [Hz] | f damped [Hz] | damping [%] "
        "| Table 4 [Hz] | difference |",
        "|---|---|---:|---:|---:|---:|---:|---:|",
    ]
    for name, ref in table4().items():
        params = yaml.safe_load((ROOT / "conf" / "vehicle" / f"{name}.yaml").read_text())
        params.pop("defaults", None)
        modes = vehicle_modes(build_vehicle(params)).by_label()
        for label, d in modes.items():
            paper = ref.get(label)
            diff = f"{100 * (d['freq_hz'] - paper) / paper:+.0f} %" if paper else "-"
            lines.append(
                f"| {name} | {label} | {d['share']:.2f} | {d['freq_hz']:.2f} "
                f"| {d['damped_freq_hz']:.2f} | {100 * d['damping_ratio']:.2f} "
                f"| {paper if paper else '-'} | {diff} |"
            )
    return "\n".join(lines)


def test_table4_has_every_mode_of_both_trucks():
    assert {k: sorted(v) for k, v in table4().items()} == {
        "tno_7dof": sorted(
            ["bounce", "pitch", "roll", "front_hop", "front_tramp", "rear_hop", "rear_tramp"]
        ),
        "dump_8dof": sorted(
            [
                "bounce",
                "pitch",
                "roll",
                "front_hop",
                "front_tramp",
                "rear_hop",
                "rear_windup",
                "rear_tramp",
            ]
        ),
    }


def test_docs_table_matches_code():
    text = (ROOT / "docs" / "vehicles.md").read_text()
    start = text.index("<!-- modal-table -->") + len("<!-- modal-table -->")
    end = text.index("<!-- /modal-table -->")
    assert text[start:end].strip() == modal_table(), (
        "docs/vehicles.md modal table is stale; regenerate with "
        "`python tests/docs/test_vehicle_table.py`"
    )


if __name__ == "__main__":
    print(modal_table())
