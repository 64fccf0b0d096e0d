"""Table 2 items against the vehicle presets they name through ``maps_to``.

Each item of ``items/02_table2_vehicles.yaml`` holds a Table 2 cell as printed (kg, kN/m,
kN s/m, m) and names the key of ``conf/vehicle/<vehicle>.yaml`` that carries it in SI. The
presets are what the simulations run on, so a preset that drifts from the printed table (or
an item that points at the wrong key) must fail here, not only in a case's scorecard.
"""

from __future__ import annotations

import pytest

from validate.presets import load_preset
from validate.reference import load_catalogue

TO_SI = {"kg": 1.0, "m": 1.0, "kN/m": 1e3, "kN s/m": 1e3}  # printed unit -> SI factor

ITEMS = [item for item in load_catalogue() if item.id.startswith("T2.")]


def _lookup(preset: dict, key: str) -> float:
    """The value of a dotted ``vehicle.<a>.<b>`` key, or of a ``derived: k1 + k2`` sum."""
    if key.startswith("derived:"):
        return sum(_lookup(preset, term.strip()) for term in key[len("derived:") :].split("+"))
    node = preset
    assert key.startswith("vehicle."), key
    for part in key.split(".")[1:]:
        node = node[part]
    return float(node)


def test_every_table2_item_names_a_preset_key():
    assert len(ITEMS) == 55  # 19 cells of the 7-DOF truck and 17 of the 8-DOF, per side
    assert all(item.maps_to for item in ITEMS)


@pytest.mark.parametrize("item", ITEMS, ids=[i.id for i in ITEMS])
def test_table2_item_equals_the_preset_it_maps_to(item):
    vehicle = item.conditions["vehicle"]
    preset = load_preset("vehicle", vehicle)
    # half a printed digit, in SI: the most that rounding of the printed value can explain;
    # a cell printed "-" (no resolution) must be exactly zero
    tolerance = 0.0 if item.resolution is None else 0.5 * item.resolution * TO_SI[item.unit]
    expected = item.value * TO_SI[item.unit]
    for key in item.maps_to:
        got = _lookup(preset, key)
        assert got == pytest.approx(expected, rel=0, abs=tolerance), (item.id, key, got)
