"""A single run on a long measured road file: time and peak memory of the whole process.

    python benchmarks/bench_road_file.py [--mb 200] [--keep DIR]

Writes a CSV road profile of about ``--mb`` megabytes (``x_m,left_m,right_m``, 0.01 m
steps, 0.1 mm elevations: 9 million rows for 200 MB) and runs ``python -m validate road=file
road.path=<it> tracking=off output.plots=false`` through ``proc_measure.py`` (wall time, CPU,
peak RSS), then the same run on the smooth road for the process's own floor. The crossing
needs some 600 m of the road; the reader keeps only that part (docs/road.md, Long files).
``VBISIM_BENCH_SRC=/path/to/other/src`` measures another checkout (proc_measure.py), e.g.
main before a change. Figures on 2 busy cores (2026-12-24), 200 MB, 8.5 M rows: the whole
file read line by line, 122 s wall, 52 s CPU, peak RSS 3456 MB; read in blocks keeping the
crossing's part, 5.3 s wall, 3.7 s CPU, 307 MB (the smooth road: 2.2 s, 1.0 s CPU, 242 MB).
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
BYTES_PER_ROW = 23.4  # "1234.56,-0.0012,0.0004\n", on average over the file


def write_profile(path: Path, megabytes: float) -> int:
    """A CSV profile of about ``megabytes`` MB at ``path``; returns its number of rows."""
    rows = int(megabytes * 1e6 / BYTES_PER_ROW)
    rng = np.random.default_rng(2)
    with path.open("w") as fh:
        fh.write("x_m,left_m,right_m\n")
        for start in range(0, rows, 1_000_000):
            i = np.arange(start, min(rows, start + 1_000_000))
            block = np.column_stack(
                [
                    np.round(-600.0 + 0.01 * i, 2),
                    np.round(rng.normal(0, 2e-3, i.size), 4),
                    np.round(rng.normal(0, 2e-3, i.size), 4),
                ]
            )
            np.savetxt(fh, block, fmt="%.10g", delimiter=",")
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--mb", type=float, default=200.0, help="file size [MB]")
    parser.add_argument("--keep", type=Path, help="write the file here and keep it")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as scratch:
        folder = args.keep or Path(scratch)
        folder.mkdir(parents=True, exist_ok=True)
        path = folder / f"road_{args.mb:g}MB.csv"
        if not path.exists():
            rows = write_profile(path, args.mb)
            print(f"wrote {path} ({path.stat().st_size / 1e6:.0f} MB, {rows} rows)", flush=True)
        common = ["tracking=off", "output.plots=false"]
        for label, extra in (
            ("road file", ["road=file", f"road.path={path}"]),
            ("smooth road", []),
        ):
            print(f"--- {label}", flush=True)
            measure = [sys.executable, str(HERE / "proc_measure.py"), "--repeats", "1", "--"]
            subprocess.run([*measure, *extra, *common], check=True)


if __name__ == "__main__":
    main()
