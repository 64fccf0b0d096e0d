"""The paper's bridges rebuilt from the preset YAML (Section 3 frequencies)."""

import numpy as np
import pytest

from conftest import load_bridge_preset
from vbisim.bridge import build_bridge, equilibrium_check

PRESETS = ("pc_18m", "umeda_steel_40m")


@pytest.mark.parametrize("name", PRESETS)
def test_stored_calibration_still_reproduces_its_targets(name):
    # A regression check of the calibration, NOT agreement with the paper: the targets are
    # the paper's Section 3 frequencies and the stored factors were fitted to them, so this
    # fails only if the FE model changed under the fitted factors (then re-calibrate).
    params = load_bridge_preset(name)
    bridge = build_bridge(params)
    assert bridge.freq_hz[:2] == pytest.approx(params["calibration"]["targets_hz"], rel=5e-3)
    assert bridge.mode_types[:2] == tuple(params["calibration"]["target_mode_types"])
    assert tuple(bridge.mode_half_waves[:2]) == (1, 1)
    assert bridge.n_modes == 30
    assert np.all(np.diff(bridge.freq_hz) >= 0)
    assert np.all(np.isfinite(bridge.field.w))


def _composite_I_m4(b_m, n_ratio, web, top, bottom, haunch_m, slab_m):
    """Second moment [m^4] of a steel plate girder with a slab of width ``b_m`` (transformed by
    1 / n_ratio) above a haunch gap, about the composite neutral axis (parallel axes)."""
    (hw, tw), (bt, tt), (bb, tb) = web, top, bottom
    parts = [  # (area, centroid above the bottom, own second moment)
        (bb * tb, tb / 2, bb * tb**3 / 12),
        (tw * hw, tb + hw / 2, tw * hw**3 / 12),
        (bt * tt, tb + hw + tt / 2, bt * tt**3 / 12),
        (
            b_m * slab_m / n_ratio,
            tb + hw + tt + haunch_m + slab_m / 2,
            b_m * slab_m**3 / 12 / n_ratio,
        ),
    ]
    area = sum(a for a, _, _ in parts)
    z = sum(a * c for a, c, _ in parts) / area
    return sum(i + a * (c - z) ** 2 for a, c, i in parts)


def test_steel_preset_first_bending_frequency_matches_beam_theory(umeda_params):
    # Independent of the FE code: the whole bridge as one simply supported Euler-Bernoulli
    # beam, f1 = pi / (2 L^2) sqrt(EI / m), with EI the calibrated composite girders
    # (full deck width effective, modular ratio Es / Ec) and m the mass per metre of every
    # item of the preset, both worked out here by hand from the YAML values. Beam theory
    # leaves out shear deformation, shear lag and the cross frames' lumped distribution:
    # a 2 % allowance (the two agree to about 0.4 %).
    p = umeda_params
    L = p["span_m"]
    Es = p["materials"]["steel"]["E_Pa"]
    concrete = p["materials"]["deck_concrete"]
    sec = p["girders"]["section"]
    web = (sec["web_depth_m"], sec["web_thickness_m"])
    top = (sec["top_flange_width_m"], sec["top_flange_thickness_m"])
    bottom = (sec["bottom_flange_width_m"], sec["bottom_flange_thickness_m"])
    spacing, overhang = p["girders"]["spacing_m"], p["deck"]["overhang_m"]
    t, haunch = p["deck"]["thickness_m"], p["girders"]["haunch_m"]
    n_ratio = Es / concrete["E_Pa"]
    widths = [spacing / 2 + overhang, spacing, spacing, spacing / 2 + overhang]  # tributary
    I = sum(_composite_I_m4(b, n_ratio, web, top, bottom, haunch, t) for b in widths)
    EI = p["calibration"]["girder_bending_scale"] * Es * I
    deck_width = 3 * spacing + 2 * overhang
    steel_area = web[0] * web[1] + top[0] * top[1] + bottom[0] * bottom[1]
    rho_s = p["materials"]["steel"]["density_kg_m3"]
    ns = p["non_structural"]
    m = (
        concrete["density_kg_m3"] * t * deck_width
        + ns["pavement_density_kg_m3"] * ns["pavement_thickness_m"] * ns["pavement_width_m"]
        + 2 * ns["barrier_mass_per_m_kg"]
        + 4 * rho_s * (1 + p["girders"]["extra_mass_fraction"]) * steel_area
        + 4 * concrete["density_kg_m3"] * haunch * top[0]  # haunch concrete
    )
    # intermediate cross frames (7 panels: 6 frames between the outer girders) and one bottom
    # lateral diagonal per panel and bay; the end diaphragms sit on the supports
    panel = L / 7
    cross = 6 * p["cross_beams"]["section"]["A_m2"] * 3 * spacing * rho_s
    diagonals = 7 * 3 * np.hypot(panel, spacing) * p["bracing"]["section"]["A_m2"] * rho_s
    m += (cross + diagonals) / L
    f1_beam = np.pi / (2 * L**2) * np.sqrt(EI / m)
    bridge = build_bridge(umeda_params)
    assert bridge.mode_types[0] == "bending"
    assert bridge.freq_hz[0] == pytest.approx(f1_beam, rel=0.02)


@pytest.mark.parametrize("fixture", ["umeda_solved", "pc_solved"])
def test_modes_are_mass_normalised_and_stiffness_orthogonal(fixture, request):
    model, modes = request.getfixturevalue(fixture)
    phi, m = modes.phi, model.fe.mass
    gram = phi.T @ (m[:, None] * phi)
    assert np.abs(gram - np.eye(modes.n_modes)).max() < 1e-10  # the 1e-10
    stiffness = phi.T @ (model.fe.K @ phi)
    # Phi^T K Phi = diag(omega^2), relative to the largest eigenvalue
    assert (
        np.abs(stiffness - np.diag(modes.omega_rad_s**2)).max() < 1e-9 * modes.omega_rad_s[-1] ** 2
    )
    # eigen-residual of every mode, relative to |K phi|
    residual = model.fe.K @ phi - (m[:, None] * phi) * modes.omega_rad_s**2
    residual[~np.isin(np.arange(model.fe.n_dof), model.fe.free)] = 0.0
    assert np.all(
        np.linalg.norm(residual, axis=0) < 1e-8 * np.linalg.norm(model.fe.K @ phi, axis=0)
    )


@pytest.mark.parametrize("name", PRESETS)
def test_rayleigh_damping_and_equilibrium(name):
    params = load_bridge_preset(name)
    bridge = build_bridge(params)
    # Rayleigh C = alpha M + beta K through the anchor modes i, j with ratios zeta_i, zeta_j,
    # solved here by hand (Cramer's rule on zeta = alpha / 2 omega + beta omega / 2):
    (i, j), (zi, zj) = params["damping"]["modes"], params["damping"]["ratios"]
    wi, wj = bridge.omega_rad_s[i - 1], bridge.omega_rad_s[j - 1]
    alpha = 2 * wi * wj * (zi * wj - zj * wi) / (wj**2 - wi**2)
    beta = 2 * (zj * wj - zi * wi) / (wj**2 - wi**2)
    assert bridge.rayleigh_alpha_per_s == pytest.approx(alpha, rel=1e-12)
    assert bridge.rayleigh_beta_s == pytest.approx(beta, rel=1e-12)
    expected = alpha / (2 * bridge.omega_rad_s) + beta * bridge.omega_rad_s / 2
    assert bridge.damping_ratio == pytest.approx(expected, rel=1e-12)
    assert bridge.damping_ratio[[i - 1, j - 1]] == pytest.approx([zi, zj], rel=1e-12)
    # support reactions balance each mode's inertia forces
    assert np.abs(equilibrium_check(bridge)).max() < 1e-9


def test_umeda_interface_values(umeda_params):
    bridge = build_bridge(umeda_params)
    assert bridge.name == "umeda_steel_40m" and bridge.span_m == 40.4
    assert bridge.girder_ids == ("G1", "G2", "G3", "G4")
    assert bridge.deck_y_range_m == pytest.approx((-4.75, 4.75))
    assert bridge.freq_hz[0] == pytest.approx(2.34, rel=1e-6)
    assert bridge.mode_types[1] == "torsion"
    assert bridge.support_reaction_modes().shape == (8, 30)
    strain = bridge.girder_midspan_strain_modes()
    assert strain.shape == (4, 30) and np.all(strain[:, 0] > 0)  # sagging: bottom in tension


def test_simple_beam_and_rigid_presets():
    assert build_bridge(load_bridge_preset("rigid")) is None
    params = load_bridge_preset("simple_beam")
    beam = build_bridge(params)
    n = np.arange(1, 6)
    closed = (
        (n * np.pi / 25.0) ** 2 * np.sqrt(params["EI_Nm2"] / params["mass_per_m_kg"]) / (2 * np.pi)
    )
    assert beam.freq_hz[:5] == pytest.approx(closed, rel=1e-12)
    assert beam.n_modes == 100 and beam.girder_ids == ("mid",)
    fe = build_bridge({**params, "method": "fe"})
    # 400 elements, lumped mass: mode 5 is within 1e-6 of closed form
    assert fe.freq_hz[:5] == pytest.approx(closed, rel=1e-5)
