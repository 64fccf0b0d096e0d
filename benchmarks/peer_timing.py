"""Helpers shared by the OpenSees peer benchmarks (``bench_opensees_girder.py``,
``bench_opensees_fryba.py``): CPU time best of n, and the transient analysis both run."""

from __future__ import annotations

import math
import time

import numpy as np

CLOCK = time.process_time
FACTOR_ONCE = ["-factorOnce"]
"""``algorithm Linear -factorOnce``: the effective stiffness of a linear model with a constant
step is factorised once (without it OpenSees refactorises every step, 10x slower here)."""


def best_time(fn, repeats):
    """``(best CPU time [s] of ``repeats`` calls, the last call's result)``."""
    best = np.inf
    for _ in range(repeats):
        t0 = CLOCK()
        out = fn()
        best = min(best, CLOCK() - t0)
    return best, out


def best_times(fn, repeats, min_cpu_s=0.0):
    """``(CPU [s], wall [s], result)`` of one call of ``fn``, each the best of ``repeats``.

    Calls that take milliseconds are timed in batches of ``number`` calls (a batch lasts at
    least ``min_cpu_s`` of CPU, judged from a first call) and the batch divided by ``number``,
    so that the clocks' and the scheduler's granularity do not dominate."""
    t0, w0 = CLOCK(), time.perf_counter()
    out = fn()
    first = max(CLOCK() - t0, 1e-6)
    number = max(1, math.ceil(min_cpu_s / first)) if min_cpu_s > 0 else 1
    best_cpu, best_wall = (first, time.perf_counter() - w0) if number == 1 else (np.inf, np.inf)
    for _ in range(repeats if number > 1 else repeats - 1):
        t0, w0 = CLOCK(), time.perf_counter()
        for _ in range(number):
            out = fn()
        best_cpu = min(best_cpu, (CLOCK() - t0) / number)
        best_wall = min(best_wall, (time.perf_counter() - w0) / number)
    return best_cpu, best_wall, out


def run_linear_transient(ops, n_steps: int, dt: float, system: str) -> None:
    """The transient both benchmarks hand OpenSees once the model, its loads and its recorder
    exist: plain constraints, RCM numbering, ``system``, a linear algorithm factorised once
    (:data:`FACTOR_ONCE`), Newmark average acceleration, ``n_steps`` steps of ``dt``; the
    model is wiped afterwards, which closes the recorder."""
    ops.constraints("Plain")
    ops.numberer("RCM")
    ops.system(system)
    ops.algorithm("Linear", *FACTOR_ONCE)
    ops.integrator("Newmark", 0.5, 0.25)
    ops.analysis("Transient")
    ops.analyze(n_steps, dt)
    ops.wipe()
