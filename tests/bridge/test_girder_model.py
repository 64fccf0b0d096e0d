"""The girder-bridge generator: composite action, load distribution (Eq. 3), statics, modes."""

import numpy as np
import pytest
from bridge_helpers import small_girder_params

from vbisim.bridge import build_bridge, girder_modal_bridge, solve_girder_bridge
from vbisim.bridge.girder import build_girder_fe
from vbisim.bridge.girder_params import read_girder_params
from vbisim.bridge.loads import (
    deck_deflection,
    load_distribution,
    static_deflection_fe,
    wheel_load_vector,
)


def midspan_loads_proportional_to_stiffness(model, P=1e5):
    """Point loads at every girder's midspan, proportional to its composite EI, so every
    girder deflects alike and the deck is not bent transversely."""
    share = (
        model.girder_properties["composite_I_m4"] / model.girder_properties["composite_I_m4"].mean()
    )
    x = np.full(share.size, model.spec.span_m / 2)
    return x, model.girder_y_m, P * share


@pytest.mark.parametrize("deck_model", ["plate", "none"])
def test_equivalent_section_reproduces_the_composite_girder_stiffness(umeda_params, deck_model):
    params = {**umeda_params, "deck": {**umeda_params["deck"], "model": deck_model}}
    model = build_girder_fe(read_girder_params(params))
    x, y, P = midspan_loads_proportional_to_stiffness(model)
    u = model.fe.static_solve(wheel_load_vector(model, x, y, P))
    w = model.girder_midspan_deflection(u[:, None])[:, 0]
    spec = model.spec
    EI = (
        spec.girder.material.E_Pa
        * spec.girder_bending_scale
        * model.girder_properties["composite_I_m4"]
    )
    expected = P * spec.span_m**3 / (48 * EI)
    # plate + girder = composite section, without counting the slab twice. 0.2 %: the plate's
    # own strip bends with D = E t^3 / 12 (1 - nu^2), not E t^3 / 12 (~1e-4), and the
    # bracing diagonals' small vertical stiffness
    assert w == pytest.approx(expected, rel=2e-3)


def test_load_distribution_vector_is_the_bilinear_shape_functions(umeda_solved):
    model, _ = umeda_solved
    rng = np.random.default_rng(3)
    for x, y in zip(rng.uniform(0, 40.4, 20), rng.uniform(-4.75, 4.75, 20), strict=True):
        dofs, w = load_distribution(model, x, y)
        assert w.sum() == pytest.approx(1.0, abs=1e-14)
        assert np.all(w >= -1e-15)
        # it reproduces any bilinear field exactly, e.g. the coordinates themselves
        nodes = (dofs - 2) // 6
        assert w @ model.fe.nodes[nodes, 0] == pytest.approx(x, abs=1e-12)
        assert w @ model.fe.nodes[nodes, 1] == pytest.approx(y, abs=1e-12)
    with pytest.raises(ValueError, match="not on the deck"):
        load_distribution(model, 41.0, 0.0)


def test_static_solution_is_reciprocal_and_in_equilibrium(umeda_solved):
    model, _ = umeda_solved
    a, b = (13.1, 1.7), (27.6, -3.2)
    # Maxwell-Betti: deflection at B due to a load at A equals that at A due to B
    d_ab = static_deflection_fe(model, *a, 1e5, b[0], b[1])[0]
    d_ba = static_deflection_fe(model, *b, 1e5, a[0], a[1])[0]
    assert d_ab == pytest.approx(d_ba, rel=1e-9)
    f = wheel_load_vector(model, [a[0], b[0]], [a[1], b[1]], [1e5, 2e5])
    u = model.fe.static_solve(f)
    reactions = model.fe.reactions(u, f)
    assert reactions[model.support_dofs].sum() == pytest.approx(3e5, rel=1e-9)
    assert model.support_reactions(u[:, None])[:, 0] == pytest.approx(reactions[model.support_dofs])


def test_all_modes_reproduce_the_fe_static_solution():
    # completeness: with every mode kept, Phi Omega^-2 Phi^T = K^-1, so the modal interface
    # (mode fields, Eq. 17) must give the FE static deflection (loads through Eq. 3)
    params = small_girder_params()
    spec = read_girder_params(params)
    model = build_girder_fe(spec)
    model_all, modes = solve_girder_bridge(params, n_modes=model.fe.free.size)
    bridge = girder_modal_bridge(model_all, modes)
    x, y, P = [3.3, 8.1], [0.7, -1.9], [5e4, 7e4]
    x_eval, y_eval = np.array([2.0, 6.0, 9.5]), 0.4
    fe = static_deflection_fe(model, x, y, P, x_eval, np.full(3, y_eval))
    modal = bridge.static_deflection(x, y, P, x_eval, y_eval)
    # dense eigen-solution of ~500 DOFs: round-off ~1e-10 relative
    assert modal == pytest.approx(fe, rel=1e-7)
    a = bridge.static_modal_coordinates(x, y, P)
    u = model.fe.static_solve(wheel_load_vector(model, x, y, P))
    fe_reactions = model.support_reactions(u[:, None])[:, 0]
    assert bridge.support_reaction_modes() @ a == pytest.approx(fe_reactions, abs=1e-6 * sum(P))


def test_modal_load_is_psi_transpose_phi(umeda_solved):
    model, modes = umeda_solved
    bridge = girder_modal_bridge(model, modes)
    rng = np.random.default_rng(7)
    y = 1.37
    x = rng.uniform(0, 40.4, 50)
    via_field = bridge.modal_load(x, y)
    via_psi = np.array(
        [deck_deflection(model, modes.phi[:, k], x, np.full(50, y)) for k in range(modes.n_modes)]
    ).T
    assert via_field == pytest.approx(via_psi, abs=1e-12 * np.abs(via_psi).max())


def test_generator_geometry_and_mass(umeda_params, umeda_solved):
    model, _ = umeda_solved
    spec = model.spec
    assert model.girder_ids == ("G1", "G2", "G3", "G4")
    assert model.girder_y_m == pytest.approx([3.75, 1.25, -1.25, -3.75])  # G1 on the left (y > 0)
    assert model.y_nodes[[0, -1]] == pytest.approx([-4.75, 4.75])
    assert model.x_nodes[model.midspan_row] == pytest.approx(20.2)
    assert model.x_nodes.size - 1 == 42  # 7 panels of 6 elements
    # cross beams at 8 stations (2 supports + 6 intermediate), one segment per deck strip
    start, _ = model.members["cross_beam"]
    assert np.unique(start[:, 0]).size == 8
    # one diagonal per panel and bay
    assert model.members["bracing"][0].shape[0] == 7 * 3
    mass = model.mass_breakdown_kg
    assert mass["deck_slab"] == pytest.approx(2450 * 0.22 * 9.5 * 40.4)
    assert mass["pavement"] == pytest.approx(2300 * 0.08 * 8.5 * 40.4)
    assert mass["barriers"] == pytest.approx(2 * 1000 * 40.4)
    steel = spec.girder.section.area_m2 * 7850 * 1.12 + 2450 * 0.08 * 0.38
    assert mass["girders"] == pytest.approx(4 * steel * 40.4)
    # the lumped vertical masses add up to the components
    assert model.fe.mass[2::6].sum() == pytest.approx(mass["total"], rel=1e-12)


def test_first_two_modes_are_symmetric_bending_and_antisymmetric_torsion(umeda_solved, pc_solved):
    for model, modes in (umeda_solved, pc_solved):
        mid = model.girder_midspan_deflection(modes.phi)
        first, second = mid[:, 0], mid[:, 1]
        assert np.all(first > 0)  # every girder down, largest deflection downward
        assert first == pytest.approx(first[::-1], rel=1e-6)  # symmetric across the deck
        assert second == pytest.approx(-second[::-1], rel=1e-6, abs=1e-9)  # antisymmetric
        assert second[0] * second[-1] < 0


def refined(params, element_factor, division_factor):
    mesh = params["mesh"]
    return {
        **params,
        "n_modes": 4,
        "mesh": {
            "element_length_m": mesh["element_length_m"] * element_factor,
            "divisions_per_bay": mesh["divisions_per_bay"] * division_factor,
            "divisions_overhang": mesh["divisions_overhang"] * division_factor,
        },
    }


@pytest.mark.parametrize(
    ("name", "element_factor"), [("umeda_params", 0.5), ("pc_params", 1.0)]
)  # the PC bridge's x-refinement costs more and moves f1, f2 by < 0.01 % (slow test below)
def test_presets_are_converged_in_the_mesh(name, element_factor, request):
    params = request.getfixturevalue(name)
    coarse = build_bridge(params, use_cache=False)
    fine = build_bridge(refined(params, element_factor, 2), use_cache=False)
    # refining moves f1, f2 by less than 0.5 %, the calibration tolerance (measured: umeda
    # 0.002 % / 0.08 %, PC 0.001 % / 0.11 %), so the factors do not compensate the mesh
    assert fine.freq_hz[:2] == pytest.approx(coarse.freq_hz[:2], rel=5e-3)
    assert fine.mode_types[:2] == ("bending", "torsion")


@pytest.mark.slow
@pytest.mark.parametrize("name", ["umeda_params", "pc_params"])
def test_presets_are_converged_in_the_mesh_both_directions(name, request):
    params = request.getfixturevalue(name)
    coarse = build_bridge(params, use_cache=False)
    fine = build_bridge(refined(params, 0.5, 2), use_cache=False)
    assert fine.freq_hz[:2] == pytest.approx(coarse.freq_hz[:2], rel=5e-3)


def test_unknown_or_missing_keys_are_rejected():
    params = small_girder_params()
    with pytest.raises(ValueError, match="unknown keys"):
        read_girder_params({**params, "spam_m": 1})
    with pytest.raises(ValueError, match="unknown keys"):
        read_girder_params({**params, "deck": {**params["deck"], "thicknes_m": 0.2}})
    with pytest.raises(ValueError, match="missing key 'span_m'"):
        read_girder_params({k: v for k, v in params.items() if k != "span_m"})
    with pytest.raises(ValueError, match="material"):
        read_girder_params({**params, "deck": {**params["deck"], "material": "wood"}})
