"""Vehicle modal analysis against closed form, and labelling of the paper's trucks."""

import numpy as np
import pytest

from vbisim.vehicle import build_vehicle, quarter_car, sprung_mass, vehicle_modes


def test_sprung_mass_closed_form():
    m, k, c = 5750.0, 1595e3, 4e4
    modes = vehicle_modes(sprung_mass(mass_kg=m, stiffness_N_m=k, damping_Ns_m=c))
    wn = np.sqrt(k / m)
    zeta = c / (2 * np.sqrt(k * m))
    assert modes.freq_hz[0] == pytest.approx(wn / (2 * np.pi), rel=1e-12)
    assert modes.damping_ratio[0] == pytest.approx(zeta, rel=1e-10)
    assert modes.damped_freq_hz[0] == pytest.approx(
        wn * np.sqrt(1 - zeta**2) / (2 * np.pi), rel=1e-10
    )
    assert modes.labels == ("bounce",)


def test_quarter_car_two_mode_closed_form():
    ms, mu, ks, kt = 400.0, 40.0, 2.0e4, 1.8e5
    car = quarter_car(
        body_mass_kg=ms,
        wheel_mass_kg=mu,
        suspension_stiffness_N_m=ks,
        suspension_damping_Ns_m=0.0,
        tyre_stiffness_N_m=kt,
    )
    # det(K - w^2 M) = 0: ms mu w^4 - (ms (ks + kt) + mu ks) w^2 + ks kt = 0
    a, b, c = ms * mu, -(ms * (ks + kt) + mu * ks), ks * kt
    w2 = np.sort(np.roots([a, b, c]).real)
    modes = vehicle_modes(car)
    np.testing.assert_allclose(modes.freq_hz, np.sqrt(w2) / (2 * np.pi), rtol=1e-12)
    assert modes.labels == ("bounce", "hop")
    np.testing.assert_allclose(modes.damping_ratio, 0.0, atol=1e-12)


@pytest.mark.parametrize("preset", ["tno_params", "dump_params"])
def test_truck_modes_are_labelled_once_each(preset, request):
    v = build_vehicle(request.getfixturevalue(preset))
    modes = vehicle_modes(v)
    assert sorted(modes.labels) == sorted(v.dof_names)
    np.testing.assert_allclose(modes.shapes.T @ v.M @ modes.shapes, np.eye(v.n_dof), atol=1e-10)
    assert np.all(np.diff(modes.freq_hz) >= 0)
    # Body motions come first (below 4 Hz), axle motions above 10 Hz.
    body = {"bounce", "roll", "pitch"}
    for lab, f in zip(modes.labels, modes.freq_hz, strict=True):
        assert (f < 4.0) if lab in body else (f > 10.0), (lab, f)
    assert modes.damped_freq_hz.shape == modes.damping_ratio.shape == (v.n_dof,)
    assert np.all((modes.damping_ratio > 0) & (modes.damping_ratio < 1))


def test_tno_body_damping_is_light(tno_params):
    """docs/architecture.md, Models: the 7-DOF body modes as printed have about 0.3 % damping."""
    modes = vehicle_modes(build_vehicle(tno_params)).by_label()
    for lab in ("bounce", "roll", "pitch"):
        assert 0.002 < modes[lab]["damping_ratio"] < 0.004, lab


def test_the_generalised_eigenproblem_matches_scipys():
    """``K phi = lambda M phi`` by Cholesky reduction with numpy (vbisim.vehicle.modal._eigh,
    which spares a run the scipy.linalg import) against ``scipy.linalg.eigh(K, M)``, with a
    full (not diagonal) mass matrix: the same eigenvalues, M-orthonormal vectors spanning
    the same lines."""
    sla = pytest.importorskip("scipy.linalg")
    from vbisim.vehicle.modal import _eigh

    rng = np.random.default_rng(3)
    n = 8
    a = rng.standard_normal((n, n))
    M = a @ a.T + n * np.eye(n)
    b = rng.standard_normal((n, n))
    K = 1e5 * (b @ b.T + np.eye(n))
    lam, phi = _eigh(K, M)
    ref_lam, ref_phi = sla.eigh(K, M)
    np.testing.assert_allclose(lam, ref_lam, rtol=1e-12)
    np.testing.assert_allclose(phi.T @ M @ phi, np.eye(n), atol=1e-12)
    np.testing.assert_allclose(K @ phi, M @ phi * lam, rtol=0, atol=1e-9 * np.abs(K).max())
    np.testing.assert_allclose(np.abs(np.sum(phi * (M @ ref_phi), axis=0)), 1.0, rtol=1e-10)
