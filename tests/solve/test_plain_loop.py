"""The plain per-step loop the benchmarks time the solver against (vbisim.solve.dense.plain_loop)
solves the same equations: same wheel loads and girder deflections as ``simulate``."""

import numpy as np
import pytest

from vbisim.bridge import build_bridge
from vbisim.road.profile import RoadProfile
from vbisim.solve import Scenario, simulate
from vbisim.solve.dense import plain_loop
from vbisim.vehicle import build_vehicle


def rough(sc, length_m, seed):
    x0, x1 = sc.road_range(length_m)
    x = np.arange(x0 - 1.0, x1 + 1.0, 0.05)
    rng = np.random.default_rng(seed)
    return RoadProfile(x, 3e-4 * rng.standard_normal(x.size), 3e-4 * rng.standard_normal(x.size))


def crossing(preset, vehicle_params, bridge_name, n_modes=None, seed=5):
    """``(vehicle, road, scenario, bridge)``: a crossing at 60 km/h of the preset bridge
    (``n_modes`` modes, if given) on a rough road."""
    veh = build_vehicle(vehicle_params)
    params = preset("bridge", bridge_name)
    if n_modes is not None:
        params = {**params, "n_modes": n_modes}
    bridge = build_bridge(params)
    sc = Scenario(60 / 3.6, approach_m=4.0, run_m=bridge.span_m, exit_m=2.0, dt_s=2e-3)
    return veh, rough(sc, veh.length_m, seed=seed), sc, bridge


@pytest.mark.parametrize(
    "bridge_name, n_modes",
    # 5 sine modes: fewer than the 8 the kernel's contact rows always write (padding kept 0)
    [("umeda_steel_40m", None), ("simple_beam", 12), ("simple_beam", 5)],
)
def test_plain_loop_equals_the_solver(preset, dump_params, bridge_name, n_modes):
    veh, road, sc, bridge = crossing(preset, dump_params, bridge_name, n_modes)
    res = simulate(veh, road, sc, bridge=bridge)
    load, w = plain_loop(veh, road, sc, bridge)
    assert load.shape == res.wheel_load_N.shape and w.shape == res.response_w_m.shape
    dyn = res.wheel_load_N - res.static_load_N
    assert np.ptp(dyn) > 1e3  # the road makes the loads vary: a real comparison
    np.testing.assert_allclose(load, res.wheel_load_N, rtol=0, atol=1e-7 * np.ptp(dyn))
    np.testing.assert_allclose(w, res.response_w_m, rtol=0, atol=1e-8 * np.abs(w).max())


def test_plain_loop_runs_a_stretch(preset, dump_params):
    """Timing a sample of steps: a stretch from ``start`` has the requested length."""
    veh = build_vehicle(dump_params)
    bridge = build_bridge({**preset("bridge", "simple_beam"), "n_modes": 6})
    sc = Scenario(10.0, approach_m=5.0, run_m=bridge.span_m, dt_s=1e-3)
    road = rough(sc, veh.length_m, seed=1)
    load, w = plain_loop(veh, road, sc, bridge, start=1000, n_steps=50)
    assert load.shape == (51, veh.n_wheels) and np.isfinite(load).all()


def test_one_blas_thread_inside_a_simulation_and_restored_after():
    from threadpoolctl import threadpool_info, threadpool_limits

    from vbisim.solve import _one_blas_thread

    def blas_threads():
        return {i["num_threads"] for i in threadpool_info() if i["user_api"] == "blas"}

    with threadpool_limits(limits=2, user_api="blas"):
        outside = blas_threads()
        for _ in range(2):  # the second use reuses the discovered pools
            with _one_blas_thread():
                assert blas_threads() == {1}
            assert blas_threads() == outside


_LATE_BLAS = r"""
import json
from threadpoolctl import threadpool_info, threadpool_limits
from vbisim.solve import _one_blas_thread

def blas():
    return sorted((i["internal_api"], i["filepath"], i["num_threads"])
                  for i in threadpool_info() if i["user_api"] == "blas")

with threadpool_limits(limits=2, user_api="blas"):
    with _one_blas_thread():  # the first simulation: only numpy's BLAS is loaded
        first = blas()
    import scipy.linalg  # noqa: F401 - loads scipy's own OpenBLAS
    with _one_blas_thread():
        later = blas()
    after = blas()
print(json.dumps({"first": first, "later": later, "after": after}))
"""


def test_a_blas_loaded_after_the_first_simulation_is_limited_too():
    """A simulation imports no scipy, so scipy's OpenBLAS may be loaded after the pools were
    first discovered: it is found then, and limited to one thread as well."""
    import json
    import subprocess
    import sys

    out = subprocess.run(
        [sys.executable, "-c", _LATE_BLAS], capture_output=True, text=True, check=True
    )
    seen = json.loads(out.stdout.strip().splitlines()[-1])
    assert len(seen["later"]) > len(seen["first"]), seen  # a second BLAS was loaded
    assert {n for *_, n in seen["later"]} == {1}, seen
    assert {n for *_, n in seen["after"]} == {2}, seen
