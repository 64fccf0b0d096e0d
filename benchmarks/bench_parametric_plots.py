"""Time of the parametric study's figures on a full-size table, one core.

    .venv/bin/python benchmarks/bench_parametric_plots.py RUN_DIR [--speeds 10] [--seeds 5]

RUN_DIR is a finished (possibly reduced) ``+case=parametric`` run directory holding
``sweep_summary.csv`` and ``sims/<key>/psd.parquet``. Its rows are replicated onto ``--speeds``
speeds from 10 to 100 km/h x ``--seeds`` seeds (each new row a copy of the nearest-speed row
of a stored seed, metrics multiplied by 1 + 5 % noise; its PSD file the copied row's), so the
figures are drawn from a table of the full study's size (800 rows by default).
Target (issue 8): the whole ``study_plots`` call well under 60 s on one core.
"""

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from validate.cases.parametric.plots import LABEL_COLUMNS, study_plots  # noqa: E402

BUDGET_S = 60.0


def replicate(run_dir: Path, n_speeds: int, n_seeds: int, rng) -> tuple[pd.DataFrame, dict]:
    base = pd.read_csv(run_dir / "sweep_summary.csv")
    stored_speeds = np.sort(base["speed_kmh"].unique())
    stored_seeds = np.sort(base["seed"].unique())
    metrics = [c for c in base.columns if c not in LABEL_COLUMNS and base[c].dtype.kind == "f"]
    metrics = [c for c in metrics if c not in ("bridge", "variant")]
    rows, psd = [], {}
    for speed in np.linspace(10.0, 100.0, n_speeds):
        near = stored_speeds[np.argmin(np.abs(stored_speeds - speed))]
        for seed in range(1, n_seeds + 1):
            src_seed = stored_seeds[(seed - 1) % stored_seeds.size]
            pick = base[(base["speed_kmh"] == near) & (base["seed"] == src_seed)].copy()
            noise = 1.0 + 0.05 * rng.standard_normal((len(pick), len(metrics)))
            pick[metrics] = pick[metrics].to_numpy(float) * noise
            old_keys = pick["key"].tolist()
            pick["speed_kmh"], pick["seed"] = speed, seed
            pick["key"] = [f"{k}_v{speed:g}_s{seed}" for k in old_keys]
            for old, new in zip(old_keys, pick["key"], strict=True):
                psd[new] = run_dir / "sims" / old / "psd.parquet"
            rows.append(pick)
    return pd.concat(rows, ignore_index=True), psd


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir", type=Path)
    ap.add_argument("--speeds", type=int, default=10)
    ap.add_argument("--seeds", type=int, default=5)
    args = ap.parse_args()
    table, psd = replicate(args.run_dir, args.speeds, args.seeds, np.random.default_rng(0))
    with tempfile.TemporaryDirectory() as tmp:
        c0, w0 = time.process_time(), time.perf_counter()
        paths = study_plots(table, psd, Path(tmp))
        cpu, wall = time.process_time() - c0, time.perf_counter() - w0
    print(f"table: {len(table)} rows, {len(set(psd.values()))} distinct PSD files")
    print(f"study_plots: {len(paths)} PNGs, CPU {cpu:.1f} s, wall {wall:.1f} s")
    print(
        f"throughput: {len(paths) / cpu:.2f} figures per CPU second, {len(table) / cpu:.0f} rows/s"
    )
    print(f"CPU time / {BUDGET_S:.0f} s budget = {cpu / BUDGET_S:.2f}")
    print(f"(wall / CPU = {wall / cpu:.2f}: above 1 means the core was shared)")


if __name__ == "__main__":
    main()
