"""The coupled solver on the paper's 40.4 m steel girder bridge (issue 5 must-shows 3 and 5)."""

import numpy as np
import pytest

from vbisim.bridge import build_bridge
from vbisim.bridge.build import equilibrium_check
from vbisim.road.profile import RoadProfile
from vbisim.solve import Scenario, simulate
from vbisim.vehicle import build_vehicle


@pytest.fixture(scope="module")
def steel_bridge(preset):
    return build_bridge(preset("bridge", "umeda_steel_40m"))


def test_crawl_dif_is_one_on_every_girder(steel_bridge, dump_params):
    veh = build_vehicle(dump_params)
    sc = Scenario(1.0 / 3.6, approach_m=2.0, run_m=steel_bridge.span_m, dt_s=1e-3)
    x0, x1 = sc.road_range(veh.length_m)
    res = simulate(
        veh, RoadProfile(np.array([x0, x1]), np.zeros(2), np.zeros(2)), sc, bridge=steel_bridge
    )
    dif = res.response_w_m.max(axis=0) / res.static_response_w_m.max(axis=0)
    assert res.response_ids == ("G1", "G2", "G3", "G4")
    np.testing.assert_allclose(dif, 1.0, atol=5e-3)  # must show 3: 1.000 +- 0.005
    # must show 5: the mean of the summed wheel loads is the truck's weight ...
    total = res.wheel_load_N.sum(axis=1)
    assert total.mean() == pytest.approx(veh.gross_weight_N, rel=1e-6)
    # ... and each bridge mode's support reactions balance its inertia forces.
    assert np.abs(equilibrium_check(steel_bridge)).max() < 1e-9


def test_symmetric_truck_on_centreline_loads_girders_symmetrically(steel_bridge, dump_params):
    veh = build_vehicle(dump_params)
    sc = Scenario(30 / 3.6, approach_m=5.0, run_m=steel_bridge.span_m, dt_s=1e-3)
    x0, x1 = sc.road_range(veh.length_m)
    res = simulate(
        veh, RoadProfile(np.array([x0, x1]), np.zeros(2), np.zeros(2)), sc, bridge=steel_bridge
    )
    w = res.response_w_m
    scale = np.abs(w).max()
    # Mirror symmetry holds to the eigen-solver's accuracy (~1e-6 of the peak seen), not to
    # round-off: the modes come from an iterative solve of a 3879-DOF mesh.
    np.testing.assert_allclose(w[:, 0], w[:, 3], atol=1e-5 * scale)  # G1 ~ G4
    np.testing.assert_allclose(w[:, 1], w[:, 2], atol=1e-5 * scale)  # G2 ~ G3
    # left and right wheels carry the same load to the same accuracy
    left_right = np.abs(res.wheel_load_N[:, 0] - res.wheel_load_N[:, 1]).max()
    assert left_right < 1e-5 * res.static_load_N[0]


def test_offset_truck_loads_its_side_more(steel_bridge, dump_params):
    veh = build_vehicle(dump_params)
    sc = Scenario(
        30 / 3.6, approach_m=5.0, run_m=steel_bridge.span_m, dt_s=1e-3, lateral_offset_m=1.5
    )  # towards the left, G1
    x0, x1 = sc.road_range(veh.length_m)
    res = simulate(
        veh, RoadProfile(np.array([x0, x1]), np.zeros(2), np.zeros(2)), sc, bridge=steel_bridge
    )
    peak = res.static_response_w_m.max(axis=0)
    assert peak[0] > peak[1] > peak[2] > peak[3]


def test_simulate_refuses_a_vehicle_whose_wheels_are_off_the_deck(steel_bridge, dump_params):
    from vbisim.solve import OffDeckError, check_on_deck
    from vbisim.solve.checks import on_deck_offsets_m

    veh = build_vehicle(dump_params)
    lo_deck, hi_deck = steel_bridge.deck_y_range_m
    # the allowed offsets put the outermost wheels exactly on the deck edges
    lo, hi = on_deck_offsets_m(veh, steel_bridge)
    assert lo + veh.wheel_y_m.min() == pytest.approx(lo_deck)
    assert hi + veh.wheel_y_m.max() == pytest.approx(hi_deck)
    check_on_deck(veh, steel_bridge, hi)  # a wheel on the edge is on the deck
    check_on_deck(veh, steel_bridge, lo)
    for offset in (hi + 0.01, lo - 0.01, 4.0):
        sc = Scenario(30 / 3.6, approach_m=5.0, run_m=steel_bridge.span_m, lateral_offset_m=offset)
        x0, x1 = sc.road_range(veh.length_m)
        road = RoadProfile(np.array([x0, x1]), np.zeros(2), np.zeros(2))
        with pytest.raises(OffDeckError, match="off the deck") as err:
            simulate(veh, road, sc, bridge=steel_bridge)
        assert err.value.allowed_m == pytest.approx((lo, hi))
    # a rigid road has no deck edge
    check_on_deck(veh, None, 40.0)
