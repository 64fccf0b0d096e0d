"""The slow crossing of issue 9: time and memory of one ``simulate()`` call.

8-DOF dump truck at 1 km/h over a 40.4 m simple beam (30 sine modes, 2 % damping), dt = 1 ms,
20 m approach (about 234 000 steps), smooth road. Prints the wall and CPU time of the
``simulate()`` call, its steps per second, the peak memory it allocates (tracemalloc: numpy
and Python allocations) and the process's peak resident set size before and after it.
Run: ``python benchmarks/bench_crossing.py [--speed-kmh 1] [--modes 30]``.
"""

from __future__ import annotations

import argparse
import os
import resource
import time
import tracemalloc

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from validate.presets import load_preset  # noqa: E402
from vbisim.bridge import build_bridge  # noqa: E402
from vbisim.road.profile import RoadProfile  # noqa: E402
from vbisim.solve import Scenario, simulate  # noqa: E402
from vbisim.vehicle import build_vehicle  # noqa: E402


def peak_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--speed-kmh", type=float, default=1.0)
    ap.add_argument("--modes", type=int, default=30)
    ap.add_argument("--approach-m", type=float, default=20.0)
    args = ap.parse_args()
    veh = build_vehicle(load_preset("vehicle", "dump_8dof"))
    beam = build_bridge(
        {
            **load_preset("bridge", "simple_beam"),
            "span_m": 40.4,
            "n_modes": args.modes,
            "damping_ratio": 0.02,
        }
    )
    sc = Scenario(args.speed_kmh / 3.6, approach_m=args.approach_m, run_m=40.4, dt_s=1e-3)
    x0, x1 = sc.road_range(veh.length_m)
    road = RoadProfile(np.array([x0, x1 + 1.0]), np.zeros(2), np.zeros(2), "smooth")
    short = Scenario(20.0, approach_m=args.approach_m, run_m=40.4, dt_s=1e-3)
    simulate(veh, road, short, bridge=beam)  # load the compiled kernels first
    rss0 = peak_rss_mb()
    t0, c0 = time.perf_counter(), time.process_time()
    res = simulate(veh, road, sc, bridge=beam)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    rss1 = peak_rss_mb()
    n = res.t_s.size
    del res
    tracemalloc.start()
    simulate(veh, road, sc, bridge=beam)
    traced = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    print(
        f"8-DOF at {args.speed_kmh:g} km/h, 40.4 m simple beam, {args.modes} modes, dt = 1 ms: "
        f"{n:,} steps"
    )
    print(f"  simulate(): {wall:.2f} s wall, {cpu:.2f} s CPU -> {n / cpu:,.0f} steps/s (CPU)")
    print(f"  peak allocated inside simulate(): {traced / 1e6:.0f} MB (tracemalloc)")
    print(f"  process peak RSS: {rss0:.0f} MB before, {rss1:.0f} MB after the call")


if __name__ == "__main__":
    main()
