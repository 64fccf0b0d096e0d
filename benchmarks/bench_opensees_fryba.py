"""OpenSees moving-force transient against vbisim's modal solution on the FE simple beam, at
equal accuracy against Frýba's closed-form solution.

The problem (Frýba 1972; the ``fryba`` group of ``conf/case/verify.yaml``): a constant force
P = 100 kN crossing an undamped simply supported Euler-Bernoulli beam, span 40 m, EI =
2.594e9 N m^2, 10 t/m (f1 = 0.5 Hz), at ``v = 2 alpha f1 L`` (``--alpha``, default 0.2:
8 m/s, 28.8 km/h), from the entrance until the force leaves (``L / v`` = 5 s at alpha 0.2).
The reference: the midspan deflection history of the modal series of the continuous beam,
``w(L/2, t) = sum_n 2 P L^3 / (pi^4 n^4 EI) sin(n pi / 2) / (1 - (alpha / n)^2)
(sin(Omega_n t) - Omega_n / omega_n sin(omega_n t))``, ``Omega_n = n pi v / L``, over
``--terms`` odd n (the even ones vanish at midspan; 1 000 terms: a truncation far below 1e-8 of
the peak). Error of a run = the largest |w - w_Fryba| at its steps / the peak of w_Fryba.

Both tools get the same FE beam: ``n_elements`` Euler-Bernoulli (Hermite) elements in the
vertical plane, only the deflection and the rotation free at every node, a pin at x = 0 and a
roller at L, lumped translational mass (``m h`` per interior node, no rotary inertia; the
``method: fe`` simple beam of ``vbisim.bridge.simple_beam``), and the same step rule: Newmark
average acceleration with ``dt = (L / v) / n_steps``, n_steps = 32, 45, 64, ... 16 384
(factors of sqrt(2)).

* OpenSees (what a structural engineer does without vbisim): ``elasticBeamColumn`` elements
  (2D, ``Linear`` transformation, EI as E Iz), ``mass`` per node, ``fix`` of the axial DOFs and
  the supports; the moving force as nodal load time series of the two nodes of the element it
  is on, sampled at the steps, one ``Path`` series per loaded node and DOF holding the window
  in which the force is on the node's elements (zero outside). Two ways to share the force:
  ``lever`` (the lever rule, forces only: P (1 - s) and P s, the usual hand way) and
  ``consistent`` (the element's work-equivalent loads from its Hermite shape functions:
  forces and end moments, as vbisim's modal load of the same FE modes). Newmark 0.5/0.25,
  ``algorithm Linear -factorOnce``, the fastest of ``BandSPD``/``ProfileSPD``/``SparseSYM``
  systems, the midspan deflection by a ``Node`` recorder. Timed: model definition, the load
  series (their computation included), the analysis, reading the record. Searched:
  n_elements 4 ... 256 and n_steps.
* vbisim: ``build_bridge`` of ``{model: simple_beam, method: fe, n_modes, n_elements}`` (the
  modal analysis) and ``simulate()`` with ``moving_force`` (the library's Frýba verification
  set-up). Timed: ``simulate()`` alone (the modes from vbisim's cache, as in every run after
  the first) and with the modal analysis (``build_bridge`` uncached). Searched: n_modes 1 ...
  25, for each the fewest elements allowed (n_modes + 2, even), twice that and the library's
  default ``max(20, 4 n_modes)``, and n_steps.

Every configuration is run once (error and a first time); for each target error
(``--targets``, default 1 %, 0.5 %, 0.1 %, 0.01 %) the few cheapest that reach it are timed again,
best of ``--repeats`` (CPU ``process_time`` and wall ``perf_counter``; runs of milliseconds in
batches of at least 50 ms), and the cheapest kept. One thread for everything (threadpoolctl:
BLAS and OpenMP, OpenSees' included; numba one thread).

Run: ``PYTHONPATH=src python benchmarks/bench_opensees_fryba.py [--alpha 0.2] [--repeats 3]``
(needs OpenSeesPy, and Debian's libblas3 and liblapack3); about 70 s.
"""

from __future__ import annotations

import os

if __name__ == "__main__":  # not when a test imports the module: its process is not ours
    for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
        os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import openseespy.opensees as ops  # noqa: E402
from threadpoolctl import threadpool_limits  # noqa: E402

from peer_timing import best_times, run_linear_transient  # noqa: E402
from vbisim.bridge import build_bridge  # noqa: E402
from vbisim.road.profile import RoadProfile  # noqa: E402
from vbisim.solve import Scenario, simulate  # noqa: E402
from vbisim.vehicle import moving_force  # noqa: E402

# The beam and the force of the ``fryba`` run group of conf/case/verify.yaml.
SPAN, EI, MASS, FORCE = 40.0, 2.593822301243847e9, 1.0e4, 1.0e5
STEPS = tuple(round(32 * 2 ** (k / 2)) for k in range(19))  # steps per crossing, 32 .. 16 384
OPS_ELEMENTS = (4, 6, 8, 10, 12, 16, 20, 24, 32, 40, 48, 64, 80, 96, 128, 160, 192, 256)
VB_MODES = (1, 3, 5, 7, 9, 11, 13, 15, 19, 25)
LOADINGS = ("lever", "consistent")
SYSTEMS = ("BandSPD", "ProfileSPD", "SparseSYM")
MIN_BATCH_S = 0.05
FIRST_BATCH_S = 0.01  # the first pass times each configuration in batches of >= 10 ms
CANDIDATES = 5  # configurations re-timed per target and tool


def first_frequency_hz():
    return np.pi / (2 * SPAN**2) * np.sqrt(EI / MASS)


def crossing(alpha):
    """Speed [m/s] and crossing time [s] at speed parameter ``alpha = v / (2 f1 L)``."""
    speed = 2 * alpha * first_frequency_hz() * SPAN
    return speed, SPAN / speed


# ---- Frýba's series ------------------------------------------------------------------------
def fryba_midspan(t, speed, n_terms=1000):
    """Midspan deflection [m, down +] of the continuous beam at times ``t`` while the force is
    on the span: the modal series with ``n_terms`` odd modes, zero initial state."""
    n = np.arange(1, 2 * n_terms, 2, dtype=float)[None, :]
    omega = (n * np.pi / SPAN) ** 2 * np.sqrt(EI / MASS)
    big = n * np.pi * speed / SPAN
    coef = 2 * FORCE / (MASS * SPAN) * np.sin(n * np.pi / 2) / (omega**2 - big**2)
    t = np.asarray(t, dtype=float)
    out = np.empty(t.size)
    for s in range(0, t.size, 4096):
        tt = t[s : s + 4096, None]
        out[s : s + 4096] = (coef * (np.sin(big * tt) - big / omega * np.sin(omega * tt))).sum(1)
    return out


def fryba_peak(speed, duration, n_terms):
    t = np.linspace(0.0, duration, 200_001)
    w = fryba_midspan(t, speed, n_terms)
    k = int(np.argmax(w))  # refine about the grid's maximum
    fine = np.linspace(t[max(k - 1, 0)], t[min(k + 1, t.size - 1)], 2001)
    return float(max(w[k], fryba_midspan(fine, speed, n_terms).max()))


# ---- OpenSees ------------------------------------------------------------------------------
def nodal_loads(n_el, x_force, loading):
    """``(force, moment)`` histories (n_nodes, n_t) [N, N m; OpenSees' signs: y up, rz
    anticlockwise] of the moving force at ``x_force`` shared on its element's two nodes."""
    h = SPAN / n_el
    n_t = x_force.size
    e = np.clip((x_force // h).astype(int), 0, n_el - 1)
    s = np.clip(x_force / h - e, 0.0, 1.0)
    steps = np.arange(n_t)
    f = np.zeros((n_el + 1, n_t))
    m = np.zeros((n_el + 1, n_t))
    if loading == "lever":
        np.add.at(f, (e, steps), -FORCE * (1 - s))
        np.add.at(f, (e + 1, steps), -FORCE * s)
    else:  # work-equivalent: w = N1 w_i + N2 h theta_i + N3 w_j + N4 h theta_j
        np.add.at(f, (e, steps), -FORCE * (1 - 3 * s**2 + 2 * s**3))
        np.add.at(m, (e, steps), -FORCE * h * (s - 2 * s**2 + s**3))
        np.add.at(f, (e + 1, steps), -FORCE * (3 * s**2 - 2 * s**3))
        np.add.at(m, (e + 1, steps), -FORCE * h * (s**3 - s**2))
    return f, m


def opensees_run(n_el, speed, dt, n_steps, loading, system, record):
    """Midspan deflection history (n_steps + 1,) [m, down +], OpenSees transient."""
    h = SPAN / n_el
    ops.wipe()
    ops.model("basic", "-ndm", 2, "-ndf", 3)
    for k in range(n_el + 1):
        ops.node(k, k * h, 0.0)
        ops.mass(k, 0.0, MASS * h * (0.5 if k in (0, n_el) else 1.0), 0.0)
        ops.fix(k, 1, 1 if k in (0, n_el) else 0, 0)  # axial restrained as in vbisim's beam
    ops.geomTransf("Linear", 1)
    for e in range(n_el):
        ops.element("elasticBeamColumn", e, e, e + 1, 1.0, EI, 1.0, 1)  # A, E = EI, Iz = 1
    t = dt * np.arange(n_steps + 1)
    f, m = nodal_loads(n_el, speed * t, loading)
    tag = 0
    for node in range(n_el + 1):
        for dof, hist in ((1, f[node]), (2, m[node])):
            if node in (0, n_el) and dof == 1:
                continue  # a force on a support goes straight to the reaction (not its moment)
            nz = np.flatnonzero(hist)
            if nz.size == 0:
                continue
            k0, k1 = max(nz[0] - 1, 0), min(nz[-1] + 1, n_steps)  # zero at both window ends
            tag += 1
            ops.timeSeries("Path", tag, "-time", *t[k0 : k1 + 1].tolist(),
                           "-values", *hist[k0 : k1 + 1].tolist())  # fmt: skip
            ops.pattern("Plain", tag, tag)
            load = [0.0, 0.0, 0.0]
            load[dof] = 1.0
            ops.load(node, *load)
    ops.recorder("Node", "-file", str(record), "-node", n_el // 2, "-dof", 2, "disp")
    run_linear_transient(ops, n_steps, dt, system)  # wipes the model: the record is closed
    return np.concatenate([[0.0], -np.loadtxt(record, ndmin=1)])  # recorded after each step


# ---- vbisim --------------------------------------------------------------------------------
def beam_params(n_modes, n_el):
    return {"model": "simple_beam", "name": "fryba_fe", "span_m": SPAN, "EI_Nm2": EI,
            "mass_per_m_kg": MASS, "damping_ratio": 0.0, "n_modes": n_modes, "method": "fe",
            "n_elements": n_el}  # fmt: skip


def vb_elements(n_modes):
    """The element counts tried with ``n_modes``: the fewest allowed, twice that, the default."""
    least = max(4, n_modes + 2 + (n_modes % 2))
    return sorted({least, 2 * least, max(20, 4 * n_modes)})


def vbisim_run(bridge, speed, dt):
    sc = Scenario(speed, approach_m=0.0, run_m=SPAN, exit_m=0.0, dt_s=dt)
    road = RoadProfile(np.array([-1.0, SPAN + 1.0]), np.zeros(2), np.zeros(2), "smooth")
    return simulate(moving_force(force_N=FORCE), road, sc, bridge=bridge).response_w_m[:, 0]


# ---- the search ----------------------------------------------------------------------------
class Search:
    """First pass over one tool's configurations: error and a first CPU time each (one batch of
    >= 10 ms). The step loop of a configuration stops at the first step count that reaches the
    smallest target (finer steps only cost more)."""

    def __init__(self, targets):
        self.goal = min(targets)
        self.rows = []  # (config, n_steps, error, cpu of one run)

    def sweep(self, config, run, errors):
        for n_steps in STEPS:
            cpu, _, w = best_times(lambda n=n_steps: run(n), 1, FIRST_BATCH_S)
            err = errors(w, n_steps)
            self.rows.append((config, n_steps, err, cpu))
            if err <= self.goal:
                break

    def error(self, config, n_steps):
        return next((r[2] for r in self.rows if r[:2] == (config, n_steps)), None)


def cheapest(rows, target, cost, timer, k=CANDIDATES):
    """Re-time the ``k`` cheapest (by ``cost`` of the first pass) rows that reach ``target``
    with ``timer(row) -> (cpu, wall)``; the best of them, or None."""
    ok = sorted((r for r in rows if r[2] <= target), key=cost)[:k]
    timed = [(row, *timer(row)) for row in ok]
    return min(timed, key=lambda r: r[1]) if timed else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--alpha", type=float, default=0.2, help="speed parameter v / (2 f1 L)")
    ap.add_argument("--targets", type=float, nargs="+", default=[1e-2, 5e-3, 1e-3, 1e-4])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--terms", type=int, default=1000, help="odd terms of Frýba's series")
    a = ap.parse_args()
    with threadpool_limits(1), tempfile.TemporaryDirectory() as tmp:
        run(a, Path(tmp))


def run(a, tmp):
    t_start = time.perf_counter()
    speed, duration = crossing(a.alpha)
    peak = fryba_peak(speed, duration, a.terms)
    static = FORCE * SPAN**3 / (48 * EI)
    coarse = fryba_peak(speed, duration, a.terms // 4)
    print(
        f"Frýba: P = {FORCE / 1e3:g} kN on L = {SPAN:g} m, EI = {EI:.4g} N m^2, m = {MASS:g} "
        f"kg/m (f1 = {first_frequency_hz():.3g} Hz), alpha = {a.alpha:g} (v = {speed:.3g} m/s, "
        f"crossing {duration:.3g} s); peak midspan deflection {peak * 1e3:.4f} mm, DAF "
        f"{peak / static:.5f} ({a.terms} odd terms; {a.terms // 4} terms differ by "
        f"{abs(coarse / peak - 1):.1e})"
    )
    reference = {}

    def err(w, n_steps):
        if n_steps not in reference:
            reference[n_steps] = fryba_midspan(duration / n_steps * np.arange(n_steps + 1),
                                               speed, a.terms)  # fmt: skip
        ref = reference[n_steps]
        if w.shape != ref.shape:
            raise RuntimeError(f"{w.size} samples for {n_steps} steps")
        return float(np.abs(w - ref).max() / peak)

    record = tmp / "mid.out"

    def ops_fn(n_el, n_steps, loading, system):
        return lambda: opensees_run(n_el, speed, duration / n_steps, n_steps, loading, system,
                                    record)  # fmt: skip

    # OpenSees' linear system: the fastest at a mid-size run
    systems = {s: best_times(ops_fn(32, 2048, "lever", s), 3)[0] for s in SYSTEMS}
    system = min(systems, key=systems.get)
    tried = ", ".join(f"{k} {v * 1e3:.1f} ms" for k, v in systems.items())
    print(f"OpenSees system: {system} ({tried}; 32 elements, 2 048 steps)")

    ops_search = {}
    for loading in LOADINGS:
        search = ops_search[loading] = Search(a.targets)
        for n_el in OPS_ELEMENTS:
            search.sweep(n_el, lambda n, e=n_el, ld=loading: ops_fn(e, n, ld, system)(), err)

    simulate_warm = vbisim_run(build_bridge(beam_params(3, 8), use_cache=False), speed, 0.1)
    assert simulate_warm.size > 1  # numba's first dispatch, outside every timer
    bridges, build_cpu = {}, {}
    vb_search = Search(a.targets)
    for n_modes in VB_MODES:
        for n_el in vb_elements(n_modes):
            params = beam_params(n_modes, n_el)
            cpu, _, bridge = best_times(
                lambda p=params: build_bridge(p, use_cache=False), 1, FIRST_BATCH_S
            )
            bridges[n_modes, n_el], build_cpu[n_modes, n_el] = bridge, cpu
            vb_search.sweep(
                (n_modes, n_el), lambda n, b=bridge: vbisim_run(b, speed, duration / n), err
            )
    print_errors(ops_search, vb_search)

    # re-time the cheapest configurations of each target
    timings = {}

    def timed(key, fn):
        if key not in timings:
            timings[key] = best_times(fn, a.repeats, MIN_BATCH_S)[:2]
        return timings[key]

    def ops_timer(loading):
        return lambda r: timed(("ops", loading, r[0], r[1]), ops_fn(r[0], r[1], loading, system))

    def vb_sim_timer(r):
        b = bridges[r[0]]
        return timed(("sim", *r[0], r[1]), lambda: vbisim_run(b, speed, duration / r[1]))

    def vb_build_timer(cfg):
        return timed(("build", *cfg), lambda: build_bridge(beam_params(*cfg), use_cache=False))

    def vb_cold_timer(r):
        sim, build = vb_sim_timer(r), vb_build_timer(r[0])
        return sim[0] + build[0], sim[1] + build[1]

    summary = []
    for target in a.targets:
        ops_best = {ld: cheapest(ops_search[ld].rows, target, lambda r: r[3], ops_timer(ld))
                    for ld in LOADINGS}  # fmt: skip
        warm = cheapest(vb_search.rows, target, lambda r: r[3], vb_sim_timer)
        cold = cheapest(vb_search.rows, target, lambda r: r[3] + build_cpu[r[0]], vb_cold_timer)
        summary.append((target, ops_best, warm, cold))
    print_summary(summary, duration)
    print(f"\n(benchmark: {time.perf_counter() - t_start:.0f} s wall)")


def fmt_err(e):
    return f"{e:8.1e}" if e is not None else " " * 8


def print_errors(ops_search, vb_search):
    head = "".join(f"{n:>8d}" for n in STEPS)
    for loading, search in ops_search.items():
        print(f"\nOpenSees, {loading} loads: error against Frýba; rows elements, columns steps "
              f"(blank: not run, a coarser step reached {search.goal:g})")  # fmt: skip
        print(f"  {'':>9}{head}")
        for n_el in OPS_ELEMENTS:
            print(f"  {n_el:9d}" + "".join(fmt_err(search.error(n_el, n)) for n in STEPS))
    print("\nvbisim: error against Frýba; rows modes/elements, columns steps")
    print(f"  {'':>9}{head}")
    for n_modes in VB_MODES:
        for n_el in vb_elements(n_modes):
            cfg = (n_modes, n_el)
            print(f"  {n_modes:4d}/{n_el:<4d}" + "".join(fmt_err(vb_search.error(cfg, n))
                                                         for n in STEPS))  # fmt: skip


def print_summary(summary, duration):
    def ms(x):
        return f"{x * 1e3:.2f} ms"

    print("\nCheapest configuration per target (CPU / wall, best of the repeats):")
    for target, ops_best, warm, cold in summary:
        print(f"  error <= {target:.1e}:")
        for loading, best in ops_best.items():
            if best is None:
                print(f"    OpenSees, {loading} loads: not reached")
                continue
            (n_el, n_steps, e, _), cpu, wall = best
            print(f"    OpenSees, {loading} loads: {n_el} elements, {n_steps} steps "
                  f"(dt {duration / n_steps * 1e3:.3g} ms), error {e:.2e}: {ms(cpu)} / "
                  f"{ms(wall)}")  # fmt: skip
        for label, best in (("modes cached", warm), ("with the modal analysis", cold)):
            if best is None:
                print(f"    vbisim ({label}): not reached")
                continue
            ((n_modes, n_el), n_steps, e, _), cpu, wall = best
            print(f"    vbisim ({label}): {n_modes} modes, {n_el} elements, {n_steps} steps, "
                  f"error {e:.2e}: {ms(cpu)} / {ms(wall)}")  # fmt: skip
    print("\nRatio OpenSees / vbisim, CPU (wall):")
    print(
        "  target     lever, cached   lever, with modal   consistent, cached   "
        "consistent, with modal"
    )
    for target, ops_best, warm, cold in summary:
        cells = []
        for loading in LOADINGS:
            for vb in (warm, cold):
                o = ops_best[loading]
                if o is None or vb is None:
                    cells.append("-")
                else:
                    cells.append(f"{o[1] / vb[1]:.1f} x ({o[2] / vb[2]:.1f} x)")
        print(f"  {target:.1e}  " + "".join(f"{c:>20}" for c in cells))


if __name__ == "__main__":
    main()
