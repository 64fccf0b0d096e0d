"""Evaluation windows of vbisim.result.crossing_metrics, on hand-made results.

docs/architecture.md (Metrics): each wheel is evaluated while its own contact point is in
``0 <= x <= run_m``; vehicle motions and bridge responses while the vehicle is over the
window; DIF is max dynamic / max static deflection. The histories below are built so that
every expected number follows from the window's definition alone, and any sample taken from
outside the window (or missing from inside it) changes the result.
"""

from __future__ import annotations

import numpy as np
import pytest

from vbisim.result import SimulationResult, crossing_metrics

STATIC_N = np.array([40_000.0, 60_000.0])
OFFSETS_M = np.array([0.0, -4.0])  # front wheel, a wheel 4 m behind it
RUN_M = 10.0


def make_result(dt_s, speed_m_s, approach_m, exit_m, dynamic, qdd=None, bridge=None):
    """A two-wheel, one-DOF result; ``dynamic(xw, t)`` gives each wheel's P - P_static [N]."""
    n = int(round((approach_m + RUN_M + exit_m + 4.0) / (speed_m_s * dt_s))) + 1
    t = np.arange(n) * dt_s
    x = -approach_m + speed_m_s * t
    xw = x[:, None] + OFFSETS_M[None, :]
    load = STATIC_N + dynamic(xw, t[:, None])
    q = np.zeros((n, 1))
    fields = dict(bridge(x, t)) if bridge else {}
    return SimulationResult(
        t_s=t,
        x_m=x,
        speed_m_s=speed_m_s,
        dof_names=("bounce",),
        q=q,
        qd=q.copy(),
        qdd=q.copy() if qdd is None else qdd(x, t)[:, None],
        wheel_ids=("F", "R"),
        wheel_sides=("left", "left"),
        wheel_offset_m=OFFSETS_M.copy(),
        wheel_y_m=np.zeros(2),
        static_load_N=STATIC_N,
        wheel_load_N=load,
        road_m=np.zeros_like(load),
        contact_m=np.zeros_like(load),
        run_m=RUN_M,
        **fields,
    )


def no_dynamic(xw, t):
    return np.zeros_like(xw)


def test_each_wheel_is_evaluated_exactly_over_its_own_window():
    # positions on a 0.5 m grid (exact in binary): the window [0, 10] m holds the 21 samples
    # x = 0, 0.5, ..., 10 of each wheel, end points included
    outside = 1.0e6  # [N], would dominate any statistic it leaked into

    def dynamic(xw, t):
        return np.where((xw >= 0) & (xw <= RUN_M), 1000.0 * (1.0 + xw), outside)

    res = make_result(dt_s=0.5, speed_m_s=1.0, approach_m=6.0, exit_m=3.0, dynamic=dynamic)
    m = crossing_metrics(res)
    assert m.wheel_ids == ("F", "R")
    k = np.arange(21)
    expected_rms_N = 1e3 * np.sqrt(np.mean((1.0 + 0.5 * k) ** 2))
    for w, wid in enumerate(("F", "R")):
        assert m.rms_dynamic_load_N[w] == pytest.approx(expected_rms_N, rel=1e-12)
        dlc = m.dynamic_load_coefficient[w]
        assert dlc == pytest.approx(expected_rms_N / STATIC_N[w], rel=1e-12)
        assert m.max_load_N[w] == pytest.approx(STATIC_N[w] + 11e3, rel=1e-12)
        assert m.min_load_N[w] == pytest.approx(STATIC_N[w] + 1e3, rel=1e-12)
        assert m.static_load_N[w] == STATIC_N[w]
        assert int(res.wheel_window(wid).sum()) == 21
    assert m.static_load_N.sum() == pytest.approx(100e3)
    assert m.liftoff is False


def test_rms_over_the_window_of_a_sine_is_amplitude_over_sqrt2():
    # 10 m at 5 m/s = 2 s: 8 whole periods of 4 Hz inside every wheel's window
    amp = 2500.0

    def dynamic(xw, t):
        inside = (xw >= 0) & (xw <= RUN_M)
        return np.where(inside, amp * np.sin(2 * np.pi * 4.0 * xw / 5.0), 3 * amp)

    res = make_result(dt_s=1e-3, speed_m_s=5.0, approach_m=5.0, exit_m=2.0, dynamic=dynamic)
    m = crossing_metrics(res)
    for w in range(2):
        # 2001 samples over 8 periods: the extra end sample sin(2 pi 8) = 0 adds (n-1)/n
        assert m.rms_dynamic_load_N[w] == pytest.approx(amp / np.sqrt(2), rel=1e-3)
        assert abs(m.load_dominant_hz[w] - 4.0) <= 1.0 / 2.0  # resolution 1 / (2 s)


def test_vehicle_window_is_the_instants_with_a_wheel_in_the_window():
    res = make_result(dt_s=0.5, speed_m_s=1.0, approach_m=6.0, exit_m=3.0, dynamic=no_dynamic)
    xw = res.x_m[:, None] + OFFSETS_M[None, :]
    any_inside = ((xw >= 0) & (xw <= RUN_M)).any(axis=1)
    np.testing.assert_array_equal(res.vehicle_window(), any_inside)
    # front wheel from x = 0 to the rear wheel at x = 10: 10 + 4 m at 0.5 m steps
    assert int(res.vehicle_window().sum()) == 29


def test_dof_dominant_frequency_uses_the_vehicle_window_only():
    # bounce acceleration at 3 Hz while the vehicle is over the window, 11 Hz and much larger
    # before and after it: only the window's 3 Hz may show
    def qdd(x, t):
        inside = (x >= 0) & (x - 4.0 <= RUN_M)
        return np.where(inside, np.sin(2 * np.pi * 3.0 * t), 50 * np.sin(2 * np.pi * 11.0 * t))

    res = make_result(
        dt_s=2e-3, speed_m_s=2.0, approach_m=20.0, exit_m=20.0, dynamic=no_dynamic, qdd=qdd
    )
    m = crossing_metrics(res)
    assert m.dof_names == ("bounce",)
    f = m.acceleration_dominant_hz[0]
    assert abs(f - 3.0) <= 1.0 / 7.0  # window of 14 m at 2 m/s = 7 s


def bridge_fields(factors):
    """Three girders whose dynamic deflection is ``factor x`` the static one."""

    def fields(x, t):
        static = 1e-3 * np.clip(np.sin(np.pi * np.clip(x, 0, RUN_M) / RUN_M), 0, None)
        static = np.repeat(static[:, None], len(factors), axis=1)
        w = static * np.asarray(factors)[None, :]
        return {
            "response_ids": tuple(f"G{i + 1}" for i in range(len(factors))),
            "response_w_m": w,
            "static_response_w_m": static,
            "response_acc_m_s2": np.zeros_like(w),
        }

    return fields


def test_dif_per_girder_and_external_internal_maxima():
    factors = (1.08, 1.31, 1.12)
    res = make_result(
        dt_s=0.01,
        speed_m_s=1.0,
        approach_m=2.0,
        exit_m=2.0,
        dynamic=no_dynamic,
        bridge=bridge_fields(factors),
    )
    m = crossing_metrics(res)
    assert m.response_ids == ("G1", "G2", "G3")
    np.testing.assert_allclose(m.dif, factors, rtol=1e-12)
    np.testing.assert_allclose(m.dif_external, [1.08, 1.12], rtol=1e-12)
    np.testing.assert_allclose(m.dif_internal, [1.31], rtol=1e-12)
    # the dynamic part of the deflection is (factor - 1) x the crossing shape: a record with
    # no oscillation, so its PSD peaks at the lowest bins, never above 1 Hz here
    assert m.response_dominant_hz[0] < 1.0


def test_a_wheel_that_never_enters_the_window_is_an_error():
    res = make_result(dt_s=0.5, speed_m_s=1.0, approach_m=6.0, exit_m=3.0, dynamic=no_dynamic)
    res.wheel_offset_m[1] = -100.0  # far behind: never reaches x = 0 during the record
    with pytest.raises(ValueError, match="never enters"):
        crossing_metrics(res)
