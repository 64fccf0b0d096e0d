"""The slow crossing of issue 9, whole process, against the plain per-step loop timed in the
same run.

8-DOF dump truck at 1 km/h over the 40.4 m simple beam (30 modes, 2 % damping), dt = 1 ms,
20 m approach, smooth road: about 234 000 steps. Prints

* the whole process ``python -m validate <that run> tracking=off`` with its per-run plots
  and with ``output.plots=false`` (:mod:`proc_measure`: wall, CPU, peak RSS), best of
  ``--repeats`` after a warm-up run;
* in this process, on the same models (the app's config, composed by Hydra and built by
  ``validate.build``): ``simulate()`` (best of ``--repeats``) and the plain per-step numpy
  loop of the same equations (:func:`vbisim.solve.dense.plain_loop`: the bridge's own
  ``modal_load`` per wheel, dense ``M, C, K``, ``np.linalg.solve`` each step), one BLAS
  thread as in a simulation. The loop is timed on ``--plain-stretches`` stretches of
  ``--plain-steps`` steps spread evenly over the run (its cost per step depends only on how
  many wheels are on the deck) and scaled to the run's step count; ``--plain-full`` times the
  whole loop instead (minutes);
* the ratios plain loop / whole process (wall and CPU; target >= 100 x) and the targets
  (whole process <= 3 s, peak RSS <= 400 MB).

Run: ``PYTHONPATH=src python benchmarks/bench_crossing.py [--repeats 3] [--speed-kmh 1]``.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("NUMBA_NUM_THREADS", "1")
sys.path.insert(0, str(Path(__file__).parent))

import numpy as np  # noqa: E402
from threadpoolctl import threadpool_limits  # noqa: E402

import proc_measure  # noqa: E402


def overrides(speed_kmh, modes):
    return [
        "vehicle=dump_8dof",
        "bridge=simple_beam",
        "bridge.span_m=40.4",
        f"bridge.n_modes={modes}",
        "bridge.damping_ratio=0.02",
        f"speed_kmh={speed_kmh:g}",
        "scenario.approach_m=20",
        "solver.dt_s=0.001",
        "tracking=off",
    ]


def models_of(ov):
    from hydra import compose, initialize_config_module
    from omegaconf import OmegaConf

    from validate import schema
    from validate.build import build_models

    schema.register()
    with initialize_config_module("validate.conf", version_base="1.3"):
        cfg = OmegaConf.to_container(compose("config", overrides=ov), resolve=True)
    return build_models(cfg)


def plain_seconds(m, n_t, stretches, steps, full):
    """CPU seconds of the plain loop over the whole run (measured, or scaled from stretches)."""
    from vbisim.solve.dense import plain_loop

    args = (m.vehicle, m.road, m.scenario, m.bridge)
    if full:
        c0 = time.process_time()
        plain_loop(*args)
        return time.process_time() - c0, n_t
    starts = np.linspace(0, n_t - steps - 1, stretches).astype(int)
    spent = 0.0
    for s in starts:
        c0 = time.process_time()
        plain_loop(*args, start=int(s), n_steps=steps)
        spent += time.process_time() - c0
    per_step = spent / (stretches * steps)
    return per_step * (n_t - 1), stretches * steps


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--speed-kmh", type=float, default=1.0)
    ap.add_argument("--modes", type=int, default=30)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--plain-stretches", type=int, default=8)
    ap.add_argument("--plain-steps", type=int, default=500)
    ap.add_argument("--plain-full", action="store_true", help="time the whole plain loop")
    a = ap.parse_args()
    ov = overrides(a.speed_kmh, a.modes)

    print(proc_measure.machine_line())
    print(f"whole process: python -m validate {' '.join(ov)}")
    with_plots = proc_measure.measure(ov, repeats=a.repeats, label="with plots")
    no_plots = proc_measure.measure(
        [*ov, "output.plots=false"], repeats=a.repeats, label="output.plots=false"
    )

    from vbisim.solve import simulate

    m = models_of(ov)
    with threadpool_limits(1, user_api="blas"):
        res = simulate(m.vehicle, m.road, m.scenario, bridge=m.bridge)  # kernels loaded
        n_t = res.t_s.size
        del res
        sim = []
        for _ in range(a.repeats):
            c0 = time.process_time()
            simulate(m.vehicle, m.road, m.scenario, bridge=m.bridge)
            sim.append(time.process_time() - c0)
        plain, timed = plain_seconds(m, n_t, a.plain_stretches, a.plain_steps, a.plain_full)

    print(f"in process, same models: {n_t:,} steps")
    print(f"  simulate()            : {min(sim):.2f} s CPU (best of {a.repeats})")
    how = "whole run" if a.plain_full else f"{timed:,} steps timed, scaled to {n_t:,}"
    print(f"  plain per-step loop   : {plain:.1f} s CPU ({how}; {plain / n_t * 1e6:.0f} us/step)")
    for label, runs in (("with plots", with_plots), ("output.plots=false", no_plots)):
        wall, cpu = proc_measure.best(runs, "wall_s"), proc_measure.best(runs, "cpu_s")
        rss = max(r["max_process_rss_mb"] for r in runs)
        anon = max(r["tree_anon_mb"] for r in runs)
        print(
            f"  whole process, {label}: {wall:.2f} s wall, {cpu:.2f} s CPU, peak RSS {rss:.0f} MB"
            f" ({anon:.0f} MB anonymous); plain loop / process: {plain / wall:.0f} x (wall), "
            f"{plain / cpu:.0f} x (CPU)"
        )
    print("  targets: whole process <= 3 s and >= 100 x the plain loop; peak RSS <= 400 MB")
    print(proc_measure.machine_line())


if __name__ == "__main__":
    main()
