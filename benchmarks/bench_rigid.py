"""Rigid-surface throughput of the 8-DOF dump truck (issue 9: >= 5 M kernel steps/s).

Prints, one core (one BLAS thread, one numba thread), best of N repeats, wall and CPU time:

* the compiled Newmark recurrence alone (``_lti_kernel``, outputs preallocated);
* ``newmark()`` (operators, initial acceleration, output allocation, the recurrence);
* the whole ``simulate()`` of a crossing (road interpolation under every wheel, force
  assembly, integration, wheel loads, result);
* the plain per-step loop of the same equations (``newmark_varying``: assembles and solves
  the effective system every step) on a few thousand steps, and the kernel's ratio to it.

Run: ``python benchmarks/bench_rigid.py [--steps 1000000]``.
"""

from __future__ import annotations

import argparse
import os
import time

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from threadpoolctl import threadpool_limits  # noqa: E402

from validate.presets import load_preset  # noqa: E402
from vbisim.road.profile import RoadProfile  # noqa: E402
from vbisim.solve import Scenario, newmark, newmark_varying, simulate  # noqa: E402
from vbisim.vehicle import build_vehicle  # noqa: E402

nm_module = __import__("vbisim.solve.newmark", fromlist=["_lti_kernel"])


def best_of(fn, repeats, setup=None):
    """Best wall and best CPU time of ``fn`` [s] (``setup`` runs outside the timer)."""
    wall = cpu = np.inf
    for _ in range(repeats):
        arg = setup() if setup else None
        t0, c0 = time.perf_counter(), time.process_time()
        fn(arg) if setup else fn()
        wall = min(wall, time.perf_counter() - t0)
        cpu = min(cpu, time.process_time() - c0)
    return wall, cpu


def rate(n, times):
    return f"{n / times[0]:>12,.0f} steps/s wall, {n / times[1]:>12,.0f} CPU"


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--steps", type=int, default=1_000_000)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    v = build_vehicle(load_preset("vehicle", "dump_8dof"))
    rng = np.random.default_rng(0)
    n = args.steps
    force = rng.normal(size=(n + 1, v.n_dof)) * 1e3
    dt = 1e-3
    with threadpool_limits(1):
        newmark(v.M, v.C, v.K, force[:10], dt)  # compile / load the cached kernel
        ref = newmark(v.M, v.C, v.K, force[:10], dt)
        c0, c1, c2, c3, c4, c5 = nm_module.newmark_coefficients(dt, 0.25, 0.5)
        S = v.K + c0 * v.M + c1 * v.C
        Si = np.linalg.inv(S)
        ops = [
            np.ascontiguousarray((Si @ m).T)
            for m in (np.eye(v.n_dof), c0 * v.M + c1 * v.C, c2 * v.M + c4 * v.C,
                      c3 * v.M + c5 * v.C)
        ]  # fmt: skip

        def outputs():
            u, w, a = (np.empty((n + 1, v.n_dof)) for _ in range(3))
            u[0], w[0], a[0] = ref.u[0], ref.v[0], ref.a[0]
            u.fill(0.0), w.fill(0.0), a.fill(0.0)  # touch the pages outside the timer
            a[0] = ref.a[0]
            return u, w, a

        t_kernel = best_of(
            lambda o: nm_module._lti_kernel(force, *ops, *o, c0, c2, c3, dt, 0.5),
            args.repeats,
            setup=outputs,
        )
        t_newmark = best_of(lambda: newmark(v.M, v.C, v.K, force, dt), args.repeats)

        m = 3000

        def dense():
            newmark_varying(lambda k, t: (v.M, v.C, v.K), force[: m + 1], dt, m, np.zeros(8))

        t_dense = best_of(dense, 2)

        speed = 20.0
        sc = Scenario(speed_m_s=speed, approach_m=10.0, run_m=n * dt * speed, dt_s=dt)
        x0, x1 = sc.road_range(v.length_m)
        x = np.arange(x0, x1 + 0.05, 0.05)
        road = RoadProfile(x, 1e-3 * rng.normal(size=x.size), 1e-3 * rng.normal(size=x.size))
        n_sim = sc.front_axle_path(v.length_m).size
        t_sim = best_of(lambda: simulate(v, road, sc), max(1, args.repeats // 2))

    print(f"8-DOF truck, {v.n_dof} DOF, {n:,} steps, dt = 1 ms, best of {args.repeats}, "
          "1 BLAS thread, 1 numba thread")  # fmt: skip
    print(f"  kernel (recurrence)   : {rate(n, t_kernel)}")
    print(f"  newmark()             : {rate(n, t_newmark)}")
    print(f"  whole simulate()      : {rate(n_sim, t_sim)}")
    print(f"  dense per-step loop   : {rate(m, t_dense)}")
    print(f"  kernel / dense        : {(n / t_kernel[1]) / (m / t_dense[1]):>12,.0f} x (CPU time)")
    print("  requirement           : kernel >= 5,000,000 steps/s")


if __name__ == "__main__":
    main()
