"""Whole-process benchmarks (pytest-benchmark): what a user waits for.

    .venv/bin/python -m pytest benchmarks/test_bench_process.py --benchmark-only
    .venv/bin/python -m pytest benchmarks/test_bench_process.py --benchmark-only -k cold

Each command benchmark runs ``python -m validate ...`` in a fresh interpreter from a scratch
project root (its own ``mlruns/``), one warm-up round first (numba's on-disk cache, the page
cache), then ``VBISIM_BENCH_ROUNDS`` rounds (default 3); pytest-benchmark's table gives min,
mean and max of the wall times. ``VBISIM_BENCH_SRC=/path/to/other/src`` runs the same
commands against another checkout (e.g. main before a change), which is how the before/after
figures of docs/performance_process.md were taken. The in-process benchmarks compare the
numpy Welch / dominant frequency and the YAML loaders against the former ways and print the
ratio. The compiled kernels have their own scripts (bench_coupled.py, bench_rigid.py).

Targets (issue 9): ``--help`` and a bad-input refusal <= 2 s; ``+case=tno`` <= 8 s warm on
2 cores.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pytest_benchmark", reason="pip install -e '.[bench]'")

ROOT = Path(__file__).resolve().parents[1]
SRC = Path(os.environ.get("VBISIM_BENCH_SRC", ROOT / "src")).resolve()
ROUNDS = int(os.environ.get("VBISIM_BENCH_ROUNDS", "3"))

TNO_SINGLE = ["vehicle=tno_7dof", "road=scr", "speed_kmh=75.68", "scenario.run_m=18.8"]
TNO_SINGLE += ["scenario.approach_m=500"]
BRIDGE_SINGLE = ["vehicle=dump_8dof", "road=uer", "bridge=umeda_steel_40m", "speed_kmh=22"]

COMMANDS = {
    # cold start: answered from the config alone
    "cold_help": (["--help"], 0, 2.0),
    "cold_cfg_job": (["--cfg", "job"], 0, 2.0),
    "cold_refusal": (["speed_kmh=-1"], 2, 2.0),
    # one simulation, whole process (tracking off)
    "single_tno": ([*TNO_SINGLE, "tracking=off"], 0, None),
    "single_tno_no_plots": ([*TNO_SINGLE, "tracking=off", "output.plots=false"], 0, None),
    "single_tno_tracked": (TNO_SINGLE, 0, None),
    "single_bridge": ([*BRIDGE_SINGLE, "tracking=off"], 0, None),
    # cases (exit 1 is a failed acceptance gate, still a complete run)
    "case_tno": (["+case=tno"], (0, 1), 8.0),
    "case_tno_tracking_off": (["+case=tno", "tracking=off"], (0, 1), None),
    "case_umeda": (["+case=umeda"], (0, 1), None),
}


@pytest.fixture(scope="module")
def project(tmp_path_factory):
    """A scratch project root shared by the command benchmarks (one MLflow store)."""
    return tmp_path_factory.mktemp("bench_project")


def run_command(project: Path, args: list[str], expect) -> float:
    env = {**os.environ, "PYTHONPATH": str(SRC), "VBISIM_ROOT": str(project)}
    env.pop("HYDRA_FULL_ERROR", None)
    t0 = time.perf_counter()
    proc = subprocess.run(
        [sys.executable, "-m", "validate", *args, f"hydra.run.dir={project}/out/run"]
        if not args[0].startswith("--")
        else [sys.executable, "-m", "validate", *args],
        cwd=project,
        env=env,
        capture_output=True,
        text=True,
        timeout=900,
    )
    seconds = time.perf_counter() - t0
    codes = expect if isinstance(expect, tuple) else (expect,)
    assert proc.returncode in codes, proc.stderr[-2000:]
    return seconds


@pytest.mark.parametrize("name", list(COMMANDS))
def test_command(benchmark, project, name):
    args, expect, target = COMMANDS[name]
    benchmark.group = "process"
    benchmark.extra_info["command"] = "python -m validate " + " ".join(args)
    benchmark.extra_info["src"] = str(SRC)
    benchmark.pedantic(
        run_command, args=(project, args, expect), rounds=ROUNDS, iterations=1, warmup_rounds=1
    )
    best = benchmark.stats.stats.min
    if target is not None:
        benchmark.extra_info["target_s"] = target
        print(f"\n{name}: best {best:.2f} s, target {target:g} s, ratio {best / target:.2f}")


# ----------------------------------------------------------------------- in-process parts


def _record(n: int, fs: float, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    t = np.arange(n) / fs
    return np.sin(2 * np.pi * 2.7 * t) + 0.5 * rng.standard_normal(n)


def _old_dominant(x, fs):
    from scipy import signal as sps

    nfft = max(x.size, int(2 ** np.ceil(np.log2(fs / 0.01))))
    f, p = sps.welch(x, fs=fs, window="hann", nperseg=x.size, noverlap=0, nfft=nfft)
    sel = f > 0
    return f[sel][np.argmax(p[sel])]


@pytest.mark.parametrize("n", [900, 8400])
def test_dominant_frequency(benchmark, n):
    """One channel's dominant frequency (the case computes 177-288 of them): the numpy Welch
    with the chirp refinement against the former 131 072-point zero-padded scipy Welch."""
    from vbisim import signals

    fs = 1000.0
    x = _record(n, fs)
    benchmark.group = "signals"
    new = benchmark(signals.dominant_frequency, x, fs)
    old_s = min(_time(lambda: _old_dominant(x, fs)) for _ in range(5))
    assert new == pytest.approx(_old_dominant(x, fs), abs=1e-9)
    ratio = old_s / benchmark.stats.stats.min
    benchmark.extra_info["speedup_vs_zero_padded"] = ratio
    print(f"\ndominant frequency, {n} samples: {ratio:.1f}x faster than the 131072-point FFT")


def test_catalogue_yaml(benchmark):
    """The reference catalogue with libyaml's C loader against the pure-Python loader."""
    import yaml

    from validate.reference import loading

    benchmark.group = "catalogue"
    benchmark(loading.load_catalogue)
    loader = loading._YAML_LOADER
    try:
        loading._YAML_LOADER = yaml.SafeLoader
        python_s = min(_time(loading.load_catalogue) for _ in range(3))
    finally:
        loading._YAML_LOADER = loader
    ratio = python_s / benchmark.stats.stats.min
    benchmark.extra_info["speedup_vs_python_loader"] = ratio
    print(f"\ncatalogue: {ratio:.1f}x faster with {loader.__name__}")


def _time(fn) -> float:
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0
