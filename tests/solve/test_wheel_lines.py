"""Contact modal vectors evaluated in the kernel from wheel-line tables (issue 9).

The kernel no longer receives n_wheels x n_steps x n_modes arrays; it evaluates each contact's
modal vector and slope from a compact representation of the mode shapes along the wheel lines.
These tests measure that representation against the bridges' own mode-shape functions, check
every kernel output against the dense reference, and check that the memory of a simulation
grows with the run length only by its output channels.
"""

import tracemalloc

import numpy as np
import pytest
from beams import SineBeam

from vbisim.bridge import build_bridge
from vbisim.bridge.protocol import ModalDeck, WheelLineSource
from vbisim.bridge.wheel_lines import sampled_wheel_lines, wheel_lines
from vbisim.road.profile import RoadProfile
from vbisim.solve import Scenario, newmark_varying, simulate
from vbisim.solve.coupled import (
    RESYNC_STEPS,
    contact_rows,
    coupled_force,
    coupled_matrices,
    wheel_line_tables,
    wheel_paths,
)
from vbisim.solve.rigid import wheel_road_input
from vbisim.vehicle import build_vehicle


def beam_params(method, n_modes=30, span=40.4):
    return {
        "model": "simple_beam",
        "span_m": span,
        "EI_Nm2": 4.865e10,
        "mass_per_m_kg": 18358.0,
        "damping_ratio": 0.02,
        "n_modes": n_modes,
        "method": method,
        "bottom_fibre_m": 0.738,
    }


@pytest.fixture(scope="module")
def steel_bridge(preset):
    return build_bridge(preset("bridge", "umeda_steel_40m"))


def kernel_rows_error(bridge, veh, lateral, x_front):
    """Largest difference between the kernel's contact rows and the bridge's own
    modal_load / modal_load_slope, relative to the largest value / slope of each mode."""
    lines, line_of_wheel = wheel_line_tables(bridge, veh, lateral)
    err_v = err_s = 0.0
    P = np.stack([contact_rows(lines, line_of_wheel, veh.wheel_offset_m, xf)[0] for xf in x_front])
    dP = np.stack([contact_rows(lines, line_of_wheel, veh.wheel_offset_m, xf)[1] for xf in x_front])
    for w in range(veh.n_wheels):
        xw = x_front + veh.wheel_offset_m[w]
        yw = lateral + veh.wheel_y_m[w]
        exact_v = bridge.modal_load(xw, yw)
        exact_s = bridge.modal_load_slope(xw, yw)
        vs = np.maximum(np.abs(exact_v).max(axis=0), 1e-6 * np.abs(exact_v).max())
        ss = np.maximum(np.abs(exact_s).max(axis=0), 1e-6 * np.abs(exact_s).max())
        err_v = max(err_v, (np.abs(P[:, w] - exact_v).max(axis=0) / vs).max())
        err_s = max(err_s, (np.abs(dP[:, w] - exact_s).max(axis=0) / ss).max())
    return lines, err_v, err_s


@pytest.mark.parametrize("method", ["sine", "fe"])
def test_simple_beam_rows_are_exact(method, dump_params):
    beam = build_bridge(beam_params(method))
    veh = build_vehicle(dump_params)
    x = np.linspace(-8.0, beam.span_m + 8.0, 997)
    lines, ev, es = kernel_rows_error(beam, veh, 0.0, x)
    assert lines.kind == {"sine": "sine", "fe": "hermite"}[method]
    assert ev < 1e-12 and es < 1e-12, (ev, es)
    assert lines.nbytes < 1e6  # independent of any run length


def test_girder_rows_are_exact_on_every_wheel_line(steel_bridge, dump_params):
    veh = build_vehicle(dump_params)
    x = np.linspace(-8.0, steel_bridge.span_m + 8.0, 1999)
    for lateral in (0.0, 1.5):
        lines, ev, es = kernel_rows_error(steel_bridge, veh, lateral, x)
        assert lines.kind == "linear"
        assert ev < 1e-12 and es < 1e-12, (lateral, ev, es)
    assert isinstance(steel_bridge, ModalDeck) and isinstance(steel_bridge, WheelLineSource)


def test_wheel_lines_refuse_a_line_off_the_deck(steel_bridge):
    lo, hi = steel_bridge.deck_y_range_m
    with pytest.raises(ValueError, match="off the deck"):
        steel_bridge.wheel_lines([hi + 0.5])


def test_sampled_tables_meet_their_measured_tolerance(dump_params):
    """A bridge without wheel_lines() (the tests' independent SineBeam) is sampled; the error
    reported with the table is what an independent check finds, and it is below rtol."""
    beam = SineBeam(25.0, 4.865e10, 18358.0, n_modes=30)
    assert not isinstance(beam, WheelLineSource) and isinstance(beam, ModalDeck)
    veh = build_vehicle(dump_params)
    x = np.random.default_rng(3).uniform(-6.0, 31.0, 3000)
    lines, ev, es = kernel_rows_error(beam, veh, 0.0, x)
    assert lines.kind == "hermite"
    assert lines.max_rel_error <= 1e-10
    assert ev <= 2e-10  # the check points of the table and these random points differ
    assert es <= 2e-7  # slopes: SLOPE_RTOL_FACTOR looser (they enter only via v c phi')
    coarse = sampled_wheel_lines(beam, [0.0], rtol=1e-4)
    assert coarse.knots_m.size < lines.knots_m.size
    assert 0 < coarse.max_rel_error <= 1e-4


def test_closed_form_and_sampled_beams_give_the_same_crossing(dump_params):
    """The sine kernel path (angles advanced by rotation, re-synchronised every RESYNC_STEPS)
    against the sampled-table path of an independent beam, over many resyncs."""
    veh = build_vehicle(dump_params)
    beam = build_bridge(beam_params("sine", n_modes=20, span=30.0))
    duck = SineBeam(30.0, 4.865e10, 18358.0, n_modes=20, damping_ratio=0.02)
    sc = Scenario(10.0, approach_m=5.0, run_m=30.0, exit_m=2.0, dt_s=1e-3)
    x0, x1 = sc.road_range(veh.length_m)
    x = np.arange(x0 - 1, x1 + 1, 0.02)
    road = RoadProfile(x, 0.003 * np.sin(0.9 * x), 0.002 * np.cos(1.3 * x))
    a = simulate(veh, road, sc, bridge=beam)
    b = simulate(veh, road, sc, bridge=duck)
    assert a.t_s.size > 10 * RESYNC_STEPS
    for name in ("wheel_load_N", "response_w_m", "response_acc_m_s2", "static_response_w_m"):
        ref = getattr(b, name)
        err = np.abs(getattr(a, name) - ref).max() / np.abs(ref).max()
        assert err < 1e-8, (name, err)


def test_every_kernel_output_matches_the_dense_reference(dump_params, steel_bridge):
    """Wheel loads, contact displacement, girder acceleration and static deflection (computed
    inside the kernel) against the dense time-varying Newmark with exact contact vectors."""
    veh = build_vehicle(dump_params)
    sc = Scenario(15.0, approach_m=3.0, run_m=steel_bridge.span_m, exit_m=2.0, dt_s=2e-3,
                  lateral_offset_m=0.7)  # fmt: skip
    x0, x1 = sc.road_range(veh.length_m)
    x = np.arange(x0 - 1, x1 + 1, 0.02)
    road = RoadProfile(x, 0.003 * np.sin(0.9 * x), 0.002 * np.cos(1.3 * x))
    res = simulate(veh, road, sc, bridge=steel_bridge)
    xf = sc.front_axle_path(veh.length_m)
    r, rd = wheel_road_input(veh, road, xf, sc.speed_m_s)
    phi, dphi = wheel_paths(steel_bridge, veh, xf, sc.lateral_offset_m)
    omega = steel_bridge.omega_rad_s
    xi = 2 * steel_bridge.damping_ratio * omega
    nv = veh.n_dof
    ref = newmark_varying(
        lambda k, t: coupled_matrices(veh, omega, xi, phi[:, k], dphi[:, k], sc.speed_m_s),
        np.array([coupled_force(veh, phi[:, k], r[k], rd[k]) for k in range(xf.size)]),
        sc.dt_s,
        xf.size - 1,
        np.concatenate([res.q[0], np.zeros(omega.size)]),
    )
    q, qd, a, ad = ref.u[:, :nv], ref.v[:, :nv], ref.u[:, nv:], ref.v[:, nv:]
    z0 = np.einsum("wti,ti->tw", phi, a) - r
    z0d = np.einsum("wti,ti->tw", phi, ad) + sc.speed_m_s * np.einsum("wti,ti->tw", dphi, a) - rd
    load = veh.static_load_N + veh.tyre_forces(q, qd, z0, z0d)
    G = steel_bridge.girder_midspan_modes()
    static = (np.einsum("wti,w->ti", phi, veh.static_load_N) / omega**2) @ G.T
    dyn = np.ptp(load - veh.static_load_N, axis=0).max()
    np.testing.assert_allclose(res.wheel_load_N, load, rtol=0, atol=1e-8 * dyn)
    np.testing.assert_allclose(res.contact_m, z0, rtol=0, atol=1e-9 * np.abs(z0).max())
    acc = ref.a[:, nv:] @ G.T
    np.testing.assert_allclose(res.response_acc_m_s2, acc, rtol=0, atol=1e-8 * np.abs(acc).max())
    np.testing.assert_allclose(res.static_response_w_m, static, rtol=0,
                               atol=1e-12 * np.abs(static).max())  # fmt: skip


def peak_bytes(fn):
    tracemalloc.start()
    tracemalloc.reset_peak()
    fn()
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    return peak


def test_memory_grows_only_by_the_output_channels(dump_params):
    """Peak memory of simulate() per extra step is what the output histories need (a few
    hundred bytes), not the n_wheels x n_modes x 2 x 8 bytes of precomputed contact vectors."""
    veh = build_vehicle(dump_params)
    nm = 30
    beam = build_bridge(beam_params("sine", n_modes=nm))
    runs = []
    for speed_kmh in (40.0, 10.0):
        sc = Scenario(speed_kmh / 3.6, approach_m=10.0, run_m=beam.span_m, dt_s=1e-3)
        x0, x1 = sc.road_range(veh.length_m)
        road = RoadProfile(np.array([x0, x1]), np.zeros(2), np.zeros(2))
        simulate(veh, road, sc, bridge=beam)  # compiled / loaded before measuring
        n_t = sc.front_axle_path(veh.length_m).size
        runs.append((n_t, peak_bytes(lambda s=sc, rd=road: simulate(veh, rd, s, bridge=beam))))
    (n1, p1), (n2, p2) = runs
    per_step = (p2 - p1) / (n2 - n1)
    nv, nw, ng = veh.n_dof, veh.n_wheels, 1
    # histories held at the peak: x, t; q, qd, qdd; r, rd, contact, load (and the
    # road-input temporaries: 2 more per wheel); girder w, acc, strain, static. No modal
    # history (kept only with modal_history=True): n_modes more per step would fail this.
    outputs = 8 * (2 + 3 * nv + 6 * nw + 4 * ng)
    precomputed = 2 * 8 * nw * nm  # what wheel_paths() would add per step
    assert per_step < 1.25 * outputs, (per_step, outputs)
    assert per_step < outputs + 0.25 * precomputed


def test_wheel_lines_of_a_modal_bridge_are_its_own(steel_bridge):
    lines = wheel_lines(steel_bridge, [0.9, -0.9, 0.9])
    assert lines.line_y_m.tolist() == [-0.9, 0.9]
    assert lines.values.shape == (2, steel_bridge.field.x_nodes.size, steel_bridge.n_modes)
    assert lines.max_rel_error == 0.0
