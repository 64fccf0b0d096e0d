"""Child-run logging throughput of the tracking store (what bounds ``+case=parametric``).

Creates a fresh embedded SQLite store in a temporary directory (``resolve_store`` and
``ensure_store``, as the app does), a parent run, then logs ``--n`` children through
``Tracker.log_child`` with payloads shaped like ``cases._run_case.log_child`` sends: a nested
case config that flattens to ~155 params, ~150 summary metrics, three small artifact files in
the run directory. ``--batch K`` hands them to ``Tracker.log_children`` K at a time (what the
tracking worker does with the children queued while it was busy); ``--api`` logs through the
MLflow client API (``VBISIM_TRACKING_FAST=0``) instead of the SQL writer. Prints children/s
and CPU ms per child (best of ``--repeat``), the SQL statements and commits per child, and
with ``--profile`` the calls the time goes to (cProfile).

    PYTHONPATH=$PWD/src python benchmarks/bench_child_logging.py [--n 100] [--repeat 3]
        [--batch 1] [--api | --lite] [--profile]
"""

from __future__ import annotations

import argparse
import cProfile
import io
import pstats
import tempfile
import time
from collections import Counter
from pathlib import Path


def child_params(index: int) -> dict:
    """A nested simulation config (~200 leaves), like ``sim.cfg`` without ``case``."""
    return {
        "vehicle": {
            "name": "truck_5axle",
            "axles": [{"load_kN": 60 + a, "spacing_m": 1.3 + 0.1 * a} for a in range(5)],
            **{f"k{i}": 1.0e6 + i for i in range(20)},
            **{f"c{i}": 3.0e3 + i for i in range(20)},
            "speed_kmh": 40 + index % 80,
        },
        "bridge": {
            "span_m": 30.0,
            "girder": {f"p{i}": 0.5 * i for i in range(40)},
            "damping": {"ratio": 0.02, "modes": list(range(6))},
        },
        "road": {"class": "B", "seed": index, **{f"band{i}": 0.01 * i for i in range(30)}},
        "solver": {"dt_s": 1e-3, "method": "newmark", **{f"opt{i}": i for i in range(30)}},
        "output": {"dir": f"sims/{index:04d}", "plots": True, "formats": ["csv", "png"]},
        "tracking": {"enabled": True, "uri": None},
    }


def child_metrics(index: int) -> dict:
    """~150 summary metrics (nested mappings give dotted keys)."""
    return {
        "max": {f"defl_{i}": 1e-3 * (i + index) for i in range(50)},
        "rms": {f"acc_{i}": 0.1 * i for i in range(50)},
        "daf": {f"dof_{i}": 1.0 + 0.001 * i for i in range(50)},
        "steps": 10000 + index,
    }


def child_files(run_dir: Path) -> list[Path]:
    run_dir.mkdir(parents=True, exist_ok=True)
    files = []
    for name, size in (("summary.json", 2000), ("config.yaml", 3000), ("result.npz", 20000)):
        path = run_dir / name
        path.write_bytes(b"x" * size)
        files.append(path)
    return files


def _instrument(store) -> Counter:
    """Count the SQL statements and COMMITs every connection of the store's engine runs."""
    from mlflow.store.tracking.sqlalchemy_store import SqlAlchemyStore
    from sqlalchemy import event

    counts: Counter = Counter()
    engine = SqlAlchemyStore._get_or_create_engine(store.tracking_uri)

    @event.listens_for(engine, "before_cursor_execute")
    def _statement(conn, cursor, statement, parameters, context, executemany):
        counts["statements"] += 1
        counts[statement.split(None, 1)[0].upper()] += 1

    @event.listens_for(engine, "commit")
    def _commit(conn):
        counts["commits"] += 1

    return counts


def _instrument_lite(tracker) -> Counter:
    """The same counts for :class:`validate.tracking_lite.LiteTracker`'s connection."""
    counts: Counter = Counter()

    def _statement(statement: str) -> None:
        word = statement.split(None, 1)[0].upper()
        counts["statements"] += 1
        counts[word] += 1
        if word == "COMMIT":
            counts["commits"] += 1

    tracker.conn.set_trace_callback(_statement)
    return counts


def run(n: int, profile: bool, batch: int = 1, lite: bool = False) -> tuple[float, Counter, str]:
    from validate import tracking

    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        store = tracking.resolve_store(f"sqlite:///{root / 'mlruns' / 'mlflow.db'}")
        tracking.ensure_store(store)
        tracker = tracking.Tracker(store, root=root)
        if lite:
            from validate import tracking_lite

            tracking.prepare(store, "bench")
            tracker = tracking_lite.open_tracker(store.tracking_uri, "bench", root=root)
        parent = tracker.start_parent("bench", "bench (N simulations)", tags={"case": "bench"})
        payloads = []
        for i in range(n):
            run_dir = root / "sims" / f"{i:04d}"
            payloads.append((f"sim{i:04d}", child_params(i), child_metrics(i), run_dir))
            child_files(run_dir)
        tracker.log_child(parent, "warm", *payloads[0][1:3], [], {"case": "bench"})
        counts = _instrument_lite(tracker) if lite else _instrument(store)
        profiler = cProfile.Profile() if profile else None
        t0, cpu = time.perf_counter(), time.process_time()
        if profiler:
            profiler.enable()
        children = [
            dict(
                run_name=name,
                params=params,
                metrics=metrics,
                artifacts=sorted(run_dir.iterdir()),
                tags={"case": "bench", "suite": "parametric", "variant": name},
                base_dir=run_dir,
            )
            for name, params, metrics, run_dir in payloads
        ]
        for start in range(0, n, batch):
            if batch == 1:
                tracker.log_child(parent, **children[start])
            else:
                tracker.log_children(parent, children[start : start + batch])
        if profiler:
            profiler.disable()
        seconds = time.perf_counter() - t0
        counts["cpu_s"] = time.process_time() - cpu
        tracker.finish(parent)
        report = ""
        if profiler:
            out = io.StringIO()
            stats = pstats.Stats(profiler, stream=out).sort_stats("cumulative")
            stats.print_stats(
                r"(tracking_runs|tracking_children|tracking_sql|tracking_lite|client\.py|sqlalchemy_store|local_artifact|"
                r"fsync|execute|commit)",
                40,
            )
            report = out.getvalue()
        return seconds, counts, report


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=100)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--batch", type=int, default=1, help="children per log_children call")
    parser.add_argument("--api", action="store_true", help="through the MLflow client API")
    parser.add_argument(
        "--lite", action="store_true", help="with sqlite3 alone (validate.tracking_lite)"
    )
    parser.add_argument("--profile", action="store_true")
    args = parser.parse_args()
    if args.api:
        import os

        os.environ["VBISIM_TRACKING_FAST"] = "0"
    flat = len(__import__("validate.tracking", fromlist=["flatten"]).flatten(child_params(0)))
    path = "client API" if args.api else "sqlite3 alone" if args.lite else "SQL writer"
    print(
        f"{args.n} children, {flat} params each, ~151 metrics, 3 artifact files; {path}, "
        f"{args.batch} per call"
    )
    times, cpus = [], []
    for _ in range(args.repeat):
        seconds, counts, _ = run(args.n, profile=False, batch=args.batch, lite=args.lite)
        times.append(seconds)
        cpu = counts.pop("cpu_s")
        cpus.append(cpu)
        print(
            f"  {args.n / seconds:6.1f} children/s ({1000 * seconds / args.n:.1f} ms each, "
            f"{1000 * cpu / args.n:.1f} ms CPU)"
        )
    print(
        f"best: {args.n / min(times):.1f} children/s, {1000 * min(cpus) / args.n:.1f} ms CPU "
        "per child"
    )
    per = {k: round(v / args.n, 1) for k, v in counts.most_common()}
    print(f"per child: {per}")
    if args.profile:
        print(run(args.n, profile=True, batch=args.batch, lite=args.lite)[2])


if __name__ == "__main__":
    main()
