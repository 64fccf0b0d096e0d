"""Coupled bridge-vehicle solver: closed-form and peer benchmarks (docs/architecture.md)."""

import warnings
from pathlib import Path

import numpy as np
import pytest
from beams import SineBeam
from vbi2d_scheme import peer_scheme_midspan

from vbisim.road.profile import RoadProfile
from vbisim.solve import Scenario, newmark_varying, simulate
from vbisim.solve.coupled import coupled_force, coupled_matrices, wheel_paths
from vbisim.solve.rigid import wheel_road_input
from vbisim.vehicle import build_vehicle, moving_force, sprung_mass

PEERS = (
    Path(__file__).resolve().parents[2]
    / "src"
    / "validate"
    / "validation"
    / "reference"
    / "peers"
    / "vbi2d"
)

# VBI-2D verification beam (docs/architecture.md, Verification benchmarks).
L, E, I, MBAR = 25.0, 3.5e10, 1.3901, 18358.0


def flat(x0, x1):
    return RoadProfile(np.array([x0 - 1, x1 + 1]), np.zeros(2), np.zeros(2), "smooth")


FRYBA = [
    (0.05, 1.0482),
    (0.10, 1.0965),
    (0.20, 1.0653),
    (0.30, 1.4105),
    (0.40, 1.6129),
    (0.50, 1.7054),
    (0.618, 1.7317),
    (0.80, 1.6762),
]


@pytest.mark.parametrize("alpha, daf_ref", FRYBA)
def test_fryba_constant_force(alpha, daf_ref):
    beam = SineBeam(L, E * I, MBAR, n_modes=15)
    speed = alpha * 2 * beam.freq_hz[0] * L
    # 2000 steps over the crossing and >= 50 per period of the highest mode kept.
    dt = min(L / speed / 2000, 1 / (50 * beam.freq_hz[-1]))
    P = 1e5
    res = simulate(
        moving_force(force_N=P),
        flat(0, L),
        Scenario(speed, approach_m=0.0, run_m=L, dt_s=dt),
        bridge=beam,
    )
    daf = res.response_w_m[:, 0].max() / (P * L**3 / (48 * E * I))
    assert daf == pytest.approx(daf_ref, rel=3e-3)  # must show 1: within 0.3 %
    # Table precision is 1e-4 and our modal/time discretisation error is below it:
    assert daf == pytest.approx(daf_ref, abs=2e-4)


def vbi2d_run(damping, ramp):
    beam = SineBeam(L, E * I, MBAR, n_modes=100)
    x = np.arange(-1.0, L + 1.0, 0.001)
    r = ramp * 0.01 * np.clip((x - L / 3) / (L / 6), 0, 1)
    veh = sprung_mass(mass_kg=5750, stiffness_N_m=1595e3, damping_Ns_m=damping, g=9.81)
    res = simulate(
        veh, RoadProfile(x, r, r), Scenario(25.0, approach_m=0.0, run_m=L, dt_s=1e-3), bridge=beam
    )
    return res.t_s, -res.response_w_m[:, 0]  # to the peer's upward-positive convention


def load_peer(name):
    return np.loadtxt(PEERS / f"sprung_mass_{name}.csv", delimiter=",", comments="#")


@pytest.mark.parametrize(
    "name, damping, ramp, tol",
    [
        ("sprungveh", 0.0, 0.0, 2e-3),  # must show 2: 0.2 % of peak
        ("rampon", 0.0, 1.0, 2e-3),
    ],
)
def test_vbi2d_sprung_mass_history(name, damping, ramp, tol):
    peer = load_peer(name)
    t, w = vbi2d_run(damping, ramp)
    assert t.size == peer.shape[0]
    np.testing.assert_allclose(t, peer[:, 0], atol=1e-12)
    err = np.abs(w - peer[:, 1]).max() / np.abs(peer[:, 1]).max()
    assert err < tol, f"{name}: max history difference {100 * err:.3f} % of peak"


@pytest.mark.xfail(
    strict=True,
    reason=(
        "The peer's damped result carries its own first-order discretisation (matrices at the "
        "step start, backward-difference road rate): 0.36 % from vbisim at dt = 1 ms, while both "
        "converge to the same -0.4619 mm as dt -> 0 (test_vbi2d_damped_difference_is_peer_scheme)"
    ),
)
def test_vbi2d_damped_history_within_0p3_percent():
    peer = load_peer("dampon")
    _, w = vbi2d_run(4e5, 1.0)
    assert np.abs(w - peer[:, 1]).max() / np.abs(peer[:, 1]).max() < 3e-3


@pytest.mark.slow
def test_vbi2d_damped_difference_is_peer_scheme():
    """The peer's scheme, re-implemented, reproduces its file; refined, it converges to us."""
    peer = load_peer("dampon")
    args = (L, E * I, MBAR, 5750.0, 1595e3, 4e5, 25.0, 0.01)
    _, replica = peer_scheme_midspan(*args)
    assert np.abs(replica - peer[:, 1]).max() < 1e-6 * np.abs(peer[:, 1]).max()
    _, w = vbi2d_run(4e5, 1.0)
    _, fine = peer_scheme_midspan(*args, dt=1e-4, symmetrise=False)
    # Both peaks within 0.05 % of the converged peer scheme; the peer at 1 ms is 0.15 % off.
    assert w.min() == pytest.approx(fine.min(), rel=5e-4)
    assert abs(peer[:, 1].min() / fine.min() - 1) > 1e-3


def test_kernel_equals_dense_reference(dump_params):
    """The fast elimination kernel and the dense time-varying Newmark give the same answer."""
    veh = build_vehicle(dump_params)  # tyre damping: exercises the convective terms
    beam = SineBeam(30.0, 8e10, 12000.0, n_modes=8, damping_ratio=0.02)
    sc = Scenario(15.0, approach_m=5.0, run_m=30.0, exit_m=3.0, dt_s=2e-3)
    x0, x1 = sc.road_range(veh.length_m)
    x = np.arange(x0 - 1, x1 + 1, 0.02)
    road = RoadProfile(x, 0.003 * np.sin(0.9 * x), 0.002 * np.cos(1.3 * x))
    res = simulate(veh, road, sc, bridge=beam, modal_history=True)
    assert simulate(veh, road, sc, bridge=beam).modal_coordinates is None  # kept on request
    xf = sc.front_axle_path(veh.length_m)
    r, rd = wheel_road_input(veh, road, xf, sc.speed_m_s)
    phi, dphi = wheel_paths(beam, veh, xf, 0.0)
    omega = beam.omega_rad_s
    xi = 2 * beam.damping_ratio * omega
    ref = newmark_varying(
        lambda k, t: coupled_matrices(veh, omega, xi, phi[:, k], dphi[:, k], sc.speed_m_s),
        np.array([coupled_force(veh, phi[:, k], r[k], rd[k]) for k in range(xf.size)]),
        sc.dt_s,
        xf.size - 1,
        np.concatenate([res.q[0], np.zeros(8)]),
    )
    scale_q, scale_a = np.abs(ref.u[:, :8]).max(), np.abs(ref.u[:, 8:]).max()
    np.testing.assert_allclose(res.q, ref.u[:, :8], rtol=0, atol=1e-10 * scale_q)
    np.testing.assert_allclose(res.modal_coordinates, ref.u[:, 8:], rtol=0, atol=1e-10 * scale_a)
    # the girder responses the kernel projects step by step, against the reference's modes
    for got, modes in (
        (res.response_w_m, beam.girder_midspan_modes()),
        (res.response_strain, beam.girder_midspan_strain_modes()),
    ):
        want = ref.u[:, 8:] @ np.asarray(modes).T
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-10 * np.abs(want).max())


def test_stiff_bridge_matches_rigid_surface(tno_params):
    """Must show 4: a very stiff bridge gives the rigid-surface wheel loads within 0.1 %."""
    veh = build_vehicle(tno_params)
    sc = Scenario(20.0, approach_m=20.0, run_m=30.0, dt_s=1e-3)
    x0, x1 = sc.road_range(veh.length_m)
    x = np.arange(x0 - 1, x1 + 1, 0.05)
    road = RoadProfile(x, 0.001 * np.sin(2 * np.pi * x / 8), 0.001 * np.sin(2 * np.pi * x / 11))
    stiff = SineBeam(30.0, 1e16, 20000.0, n_modes=5)  # f1 ~ 1.2 kHz: rigid for the truck
    rigid = simulate(veh, road, sc)
    coupled = simulate(veh, road, sc, bridge=stiff)
    dyn_range = np.ptp(rigid.wheel_load_N, axis=0)
    diff = np.abs(coupled.wheel_load_N - rigid.wheel_load_N).max(axis=0)
    assert np.all(diff < 1e-3 * dyn_range), diff / dyn_range


def test_wheel_loads_balance_weight_on_smooth_bridge(dump_params):
    """Must show 5 (vehicle side): mean summed wheel load = weight; the deck feels it all."""
    veh = build_vehicle(dump_params)
    beam = SineBeam(40.0, 2e11, 15000.0, n_modes=20, damping_ratio=0.02)
    sc = Scenario(60 / 3.6, approach_m=10.0, run_m=40.0, exit_m=0.0, dt_s=1e-3)
    res = simulate(veh, flat(*sc.road_range(veh.length_m)), sc, bridge=beam)
    total = res.wheel_load_N.sum(axis=1)
    assert total.mean() == pytest.approx(veh.gross_weight_N, rel=2e-3)
    # Instant by instant: sum of loads = weight - sum of vertical inertia forces.
    z = [veh.dof_index(d) for d in ("bounce", "front_hop", "rear_hop")]
    inertia = res.qdd[:, z] @ [p.mass_kg for p in veh.parts]
    np.testing.assert_allclose(total, veh.gross_weight_N - inertia, rtol=1e-9)


def test_crawl_dif_is_one_on_sine_beam(dump_params):
    veh = build_vehicle(dump_params)
    beam = SineBeam(40.0, 2e11, 15000.0, n_modes=10, damping_ratio=0.02)
    sc = Scenario(1.0 / 3.6, approach_m=2.0, run_m=40.0, dt_s=1e-2)
    res = simulate(veh, flat(*sc.road_range(veh.length_m)), sc, bridge=beam)
    dif = res.response_w_m[:, 0].max() / res.static_response_w_m[:, 0].max()
    assert dif == pytest.approx(1.0, abs=5e-3)


def test_lift_off_is_flagged(tno_params):
    from vbisim.result import crossing_metrics
    from vbisim.solve import LiftOffWarning

    veh = build_vehicle(tno_params)
    sc = Scenario(25.0, approach_m=5.0, run_m=20.0)
    x0, x1 = sc.road_range(veh.length_m)
    x = np.arange(x0 - 1, x1 + 1, 0.01)
    bumpy = 0.05 * np.sin(2 * np.pi * x / 2.0)  # 5 cm at 12.5 Hz: the axles hop off
    with pytest.warns(LiftOffWarning):
        res = simulate(veh, RoadProfile(x, bumpy, bumpy), sc)
    assert crossing_metrics(res).liftoff is True
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        res = simulate(veh, RoadProfile(x, 0 * x, 0 * x), sc)
    assert crossing_metrics(res).liftoff is False
