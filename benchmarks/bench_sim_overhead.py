"""CPU time of one simulation of a case, as a case-runner worker spends it.

    PYTHONPATH=$PWD/src python benchmarks/bench_sim_overhead.py [--case parametric] [--every 11]
        [--warmup 4] [--profile out.html] [--summaries out.json]

Composes ``+case=<case> tracking=off`` with Hydra, plans the case's simulations
(:func:`validate.cases.sweep.plan_sweep`), picks every ``--every``-th of them (a spread over
the case's trucks, roads, bridges, speeds and seeds) and runs each in this process through the
worker's own entry point (:func:`validate.cases.runner.simulate_entry`, into a scratch cache
entry), after ``--warmup`` untimed simulations (a worker's first simulation loads numba's
cache). Prints the mean CPU time (``time.process_time``) and wall time per simulation, and
the part of it spent in ``simulate()`` itself. ``--profile`` writes a pyinstrument profile of
the timed loop; ``--summaries`` writes every simulation's summary (for a before/after check
that the metrics are bit-identical).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("NUMBA_NUM_THREADS", "1")


def plan(case: str, overrides: list[str]):
    from hydra import compose, initialize_config_module

    from validate import schema
    from validate.cases.sweep import plan_sweep
    from validate.config_tools import to_plain

    schema.register()
    with initialize_config_module("validate.conf", version_base="1.3"):
        cfg = compose("config", overrides=[f"+case={case}", "tracking=off", *overrides])
    return plan_sweep(to_plain(cfg))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--case", default="parametric")
    ap.add_argument("--every", type=int, default=11)
    ap.add_argument("--warmup", type=int, default=4)
    ap.add_argument("--profile", help="pyinstrument profile (HTML; text if .txt)")
    ap.add_argument("--summaries", help="write {key: summary} as JSON")
    ap.add_argument("overrides", nargs="*")
    a = ap.parse_args()

    sims = plan(a.case, a.overrides)
    picked = sims[:: a.every]
    warm = sims[1 : 1 + a.warmup * a.every : a.every]
    import validate.run
    from validate.cases import runner

    spent = {"simulate": 0.0}
    original = validate.run.simulate

    def timed_simulate(*args, **kwargs):
        t = time.process_time()
        try:
            return original(*args, **kwargs)
        finally:
            spent["simulate"] += time.process_time() - t

    with tempfile.TemporaryDirectory(prefix="vbisim-simcost-") as scratch:
        for n, sim in enumerate(warm):
            runner.simulate_entry(sim.cfg, str(Path(scratch) / f"warm{n}"), False)
        validate.run.simulate = timed_simulate
        profiler = None
        if a.profile:
            from pyinstrument import Profiler

            profiler = Profiler(interval=0.0005)
            profiler.start()
        summaries = {}
        c0, w0 = time.process_time(), time.perf_counter()
        for sim in picked:
            entry = Path(scratch) / sim.key
            runner.simulate_entry(sim.cfg, str(entry), False)
            summaries[sim.key] = json.loads((entry / "summary.json").read_text())
        cpu, wall = time.process_time() - c0, time.perf_counter() - w0
        if profiler is not None:
            profiler.stop()
            text = a.profile.endswith(".txt")
            Path(a.profile).write_text(
                profiler.output_text(unicode=True, show_all=False)
                if text
                else profiler.output_html()
            )
        validate.run.simulate = original
    n = len(picked)
    print(
        f"{n} simulations of +case={a.case} (every {a.every}th of {len(sims)}): "
        f"{1e3 * cpu / n:.1f} ms CPU, {1e3 * wall / n:.1f} ms wall per simulation; "
        f"simulate() {1e3 * spent['simulate'] / n:.1f} ms CPU, the rest "
        f"{1e3 * (cpu - spent['simulate']) / n:.1f} ms"
    )
    if a.summaries:
        Path(a.summaries).write_text(json.dumps(summaries, indent=1, sort_keys=True))


if __name__ == "__main__":
    sys.exit(main())
