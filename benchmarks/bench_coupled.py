"""Coupled bridge-vehicle kernel throughput against the dense per-step reference (issue 9).

Prints, on one core (one BLAS thread, one numba thread), best of --repeats:

* the compiled kernel's steps/s for the 8-DOF dump truck on the 40.4 m steel girder bridge
  (30 modes, bilinear deck tables) and on a simple beam (30 closed-form sine modes), every
  wheel on the deck for every step; the whole ``simulate()`` call on the same run;
* two per-step numpy loops of the same equations, timed in the same run on a few hundred
  steps, and the kernel's ratio to each: the dense reference with its contact vectors
  precomputed outside the timer (``coupled_matrices`` and ``newmark_varying``: forms and
  solves the (n_dof + n_modes) system every step), and the plain loop
  (:func:`vbisim.solve.dense.plain_loop`), which also evaluates the contact vectors at every
  step from the bridge's ``modal_load``, as the kernel does (and a user's loop would);
* the flops per step of the kernel (counted from its loops) and the rate they make;
* with --scaling: steps/s against the number of modes (5-100), of wheels (1, 4, 6) and the run
  length, with the peak memory that ``simulate()`` allocates (tracemalloc).

Run: ``python benchmarks/bench_coupled.py [--steps 200000] [--scaling]``.
"""

from __future__ import annotations

import argparse
import os
import time
import tracemalloc

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from threadpoolctl import threadpool_limits  # noqa: E402

from validate.presets import load_preset  # noqa: E402
from vbisim.bridge import build_bridge  # noqa: E402
from vbisim.bridge.wheel_lines import WheelLines  # noqa: E402
from vbisim.road.profile import RoadProfile  # noqa: E402
from vbisim.solve import Scenario, newmark_varying, simulate  # noqa: E402
from vbisim.solve import coupled as cpl  # noqa: E402
from vbisim.vehicle import build_vehicle, sprung_mass  # noqa: E402


class OnDeck:
    """A girder bridge's modes repeated along x, so every wheel stays on a deck for the whole
    run (the kernel's work per step is the on-deck one). Same modes, frequencies, damping."""

    def __init__(self, bridge, length_m):
        self.b = bridge
        self.n_rep = int(np.ceil(length_m / bridge.span_m))
        self.span_m = self.n_rep * bridge.span_m
        names = ("name", "n_modes", "omega_rad_s", "damping_ratio", "girder_ids", "freq_hz")
        for name in (*names, "deck_y_range_m"):
            setattr(self, name, getattr(bridge, name))

    def wheel_lines(self, ys):
        one = self.b.wheel_lines(ys)
        L, X = self.b.span_m, one.knots_m
        knots = np.concatenate([X[:-1] + j * L for j in range(self.n_rep)] + [[self.span_m]])
        reps = [one.values[:, :-1]] * self.n_rep + [one.values[:, -1:]]
        sreps = [one.slopes[:, :-1]] * self.n_rep + [one.slopes[:, -1:]]
        return WheelLines(
            one.kind, self.span_m, one.line_y_m, knots, np.concatenate(reps, axis=1),
            np.concatenate(sreps, axis=1), one.n_modes,
        )  # fmt: skip

    def modal_load(self, x, y):
        return self.b.modal_load(np.mod(x, self.b.span_m), y)

    def modal_load_slope(self, x, y):
        return self.b.modal_load_slope(np.mod(x, self.b.span_m), y)

    def girder_midspan_modes(self):
        return self.b.girder_midspan_modes()

    def girder_midspan_strain_modes(self):
        return self.b.girder_midspan_strain_modes()


def simple_beam(span_m, n_modes):
    """A simple beam with the girder bridge's first frequency order of magnitude."""
    return build_bridge(
        {
            "model": "simple_beam",
            "name": f"beam_{span_m:g}m_{n_modes}modes",
            "span_m": span_m,
            "EI_Nm2": 4.865e10,
            "mass_per_m_kg": 18358.0,
            "damping_ratio": 0.02,
            "n_modes": n_modes,
            "bottom_fibre_m": 0.738,
        }
    )


def rough_road(sc, length_m, seed=1):
    x0, x1 = sc.road_range(length_m)
    x = np.arange(x0 - 1, x1 + 1, 0.05)
    rng = np.random.default_rng(seed)
    return RoadProfile(x, 1e-3 * rng.standard_normal(x.size), 1e-3 * rng.standard_normal(x.size))


CLOCK = time.process_time
"""CPU time of this process: on a shared machine the wall clock also counts the time other
processes hold the core (``--wall`` switches to it)."""


def best_of(fn, repeats, setup=None):
    best = np.inf
    for _ in range(repeats):
        arg = setup() if setup else None
        t0 = CLOCK()
        fn(arg) if setup else fn()
        best = min(best, CLOCK() - t0)
    return best


def kernel_time(veh, road, sc, bridge, repeats, touch=True):
    """Best time of the kernel alone (inputs prepared outside the timer) and its step count.
    ``touch``: the output arrays' pages are written once before the timer starts (first-touch
    page faults are then not counted; they are part of the ``simulate()`` figure)."""
    args, out = cpl.kernel_setup(veh, road, sc, bridge)
    cpl._coupled_kernel(*args)  # compiled or loaded from the cache

    def setup():
        a, o = cpl.kernel_setup(veh, road, sc, bridge)
        if touch:
            for name in ("q", "qd", "qdd", "a", "wc", "load", "racc", "rstat", "w", "strain"):
                if o[name] is not None:
                    o[name][1:] = 0.0
        return a, o

    t = best_of(lambda a: cpl._coupled_kernel(*a[0]), repeats, setup=setup)
    return t, out["x"].size


def flops_per_step(nv, nw, nm, ng, kind, nu=None):
    """Floating-point operations of one kernel step, counted from its loops (FMA = 2).
    ``nu`` wheels of the ``nw`` have contact rows of their own (the others' are copies, and
    so are their products in ``beta`` and ``E``: the axles of a truck on a beam); default
    all."""
    nu = nw if nu is None else nu
    rows = {"linear": 3, "hermite": 16, "sine": 8}[kind] * nm * nw
    f = rows
    f += 5 * nv + 11 * nm  # history terms
    f += nw * (2 * nm + 2 * nv + 8)  # road input, phi . ca, b . cq
    f += 4 * nm * nw + nm  # modal loads and static modal force
    f += 4 * nm * nw  # P / D and h_w
    f += 2 * nm * nu + 2 * nm * nu * nu  # beta and E
    f += 6 * nv * nv + 2 * nv * nw + 2 * nv * nw  # vehicle predictor, sigma
    f += 2 * nw**3 + 2 * nw * nw + (2 * nw**3) // 3 + nw * nw  # A, rhs, solve
    f += 4 * nv * nw + 2 * nm * nw  # q, sn, a
    f += 8 * (nv + nm)  # Newmark updates
    f += nw * (2 * nm + 2 * nv + 8) + 8 * ng * nm  # outputs (acc, static, deflection, strain)
    return f


def distinct_rows(veh, road, sc, bridge) -> int:
    """How many wheels have contact rows of their own in the kernel (``copies``)."""
    import inspect

    args, _ = cpl.kernel_setup(veh, road, sc, bridge)
    copies = args[list(inspect.signature(cpl._coupled_kernel.py_func).parameters).index("copies")]
    return veh.n_wheels if copies is None else int((copies < 0).sum())


def dense_rate(veh, bridge, sc, road, m=300):
    """Steps/s of the dense per-step reference over ``m`` steps (contact vectors precomputed
    outside the timer, so only the per-step assembly and solve are timed)."""
    xf = sc.front_axle_path(veh.length_m)[: m + 1]
    r, rd = cpl.wheel_road_input(veh, road, xf, sc.speed_m_s)
    phi, dphi = cpl.wheel_paths(bridge, veh, xf, 0.0)
    omega = np.asarray(bridge.omega_rad_s)
    xi = 2 * np.asarray(bridge.damping_ratio) * omega
    v = sc.speed_m_s

    def dense():
        newmark_varying(
            lambda k, t: cpl.coupled_matrices(veh, omega, xi, phi[:, k], dphi[:, k], v),
            lambda k, t: cpl.coupled_force(veh, phi[:, k], r[k], rd[k]),
            sc.dt_s,
            m,
            np.zeros(veh.n_dof + omega.size),
        )

    return m / best_of(dense, 2)


def plain_rate(veh, bridge, sc, road, m=300):
    """Steps/s of the plain per-step loop (contact vectors evaluated in the loop)."""
    from vbisim.solve.dense import plain_loop

    return m / best_of(lambda: plain_loop(veh, road, sc, bridge, n_steps=m), 2)


def peak_alloc(fn):
    """Peak bytes allocated (numpy and Python, tracemalloc) while ``fn`` runs."""
    tracemalloc.start()
    tracemalloc.reset_peak()
    fn()
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    return peak


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--steps", type=int, default=200_000)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--scaling", action="store_true", help="modes, wheels and run-length tables")
    ap.add_argument("--wall", action="store_true", help="time by the wall clock, not CPU time")
    args = ap.parse_args()
    global CLOCK
    if args.wall:
        CLOCK = time.perf_counter
    veh = build_vehicle(load_preset("vehicle", "dump_8dof"))
    girder = build_bridge(load_preset("bridge", "umeda_steel_40m"))
    speed, dt = 20.0, 1e-3
    length = args.steps * dt * speed
    sc = Scenario(speed, approach_m=0.0, run_m=length, dt_s=dt)
    road = rough_road(sc, veh.length_m)
    cases = [
        ("girder bridge umeda_steel_40m, 30 modes", OnDeck(girder, length + 2 * veh.length_m)),
        ("simple beam, 30 sine modes", simple_beam(length + 2 * veh.length_m, 30)),
    ]
    print(
        f"8-DOF truck ({veh.n_wheels} wheels) + 30 bridge modes, {args.steps:,} steps, dt = 1 ms, "
        f"every wheel on the deck; best of {args.repeats}; 1 BLAS thread, 1 numba thread; "
        f"{'wall' if args.wall else 'CPU'} time"
    )
    with threadpool_limits(1):
        for label, bridge in cases:
            t_k, n = kernel_time(veh, road, sc, bridge, args.repeats)
            t_kf, _ = kernel_time(veh, road, sc, bridge, args.repeats, touch=False)
            t_sim = best_of(lambda b=bridge: simulate(veh, road, sc, bridge=b), args.repeats)
            ref = dense_rate(veh, bridge, sc, road)
            plain = plain_rate(veh, bridge, sc, road)
            kind = cpl.wheel_line_tables(bridge, veh, 0.0)[0].kind
            nu = distinct_rows(veh, road, sc, bridge)
            fl = flops_per_step(veh.n_dof, veh.n_wheels, 30, len(bridge.girder_ids), kind, nu)
            print(f"  {label} ({kind} wheel-line tables)")
            print(f"    kernel          : {n / t_k:>12,.0f} steps/s ({t_k:.3f} s)")
            print(f"    kernel, 1st touch: {n / t_kf:>11,.0f} steps/s (output pages faulted in)")
            print(f"    whole simulate  : {n / t_sim:>12,.0f} steps/s ({t_sim:.3f} s)")
            print(f"    dense reference : {ref:>12,.0f} steps/s")
            print(f"    plain loop      : {plain:>12,.0f} steps/s (contact vectors in the loop)")
            print(f"    kernel / dense  : {(n / t_k) / ref:>12,.0f} x")
            print(f"    kernel / plain  : {(n / t_k) / plain:>12,.0f} x   (target >= 250 x)")
            print(f"    work            : {fl:,} flop/step -> {fl * n / t_k / 1e9:.2f} GFlop/s")
        print("  requirement: kernel >= 1,000,000 steps/s")
        if args.scaling:
            scaling(veh, args.repeats)


def scaling(veh, repeats):
    speed, dt = 20.0, 1e-3
    n = 100_000
    sc = Scenario(speed, approach_m=0.0, run_m=n * dt * speed, dt_s=dt)
    road = rough_road(sc, veh.length_m)
    span = sc.run_m + 2 * veh.length_m
    print("\nmodes (8-DOF truck, simple beam, 1e5 steps): n_modes, kernel steps/s, GFlop/s")
    for nm in (5, 10, 20, 30, 50, 100):
        bridge = simple_beam(span, nm)
        t, k = kernel_time(veh, road, sc, bridge, repeats)
        fl = flops_per_step(
            veh.n_dof, veh.n_wheels, nm, 1, "sine", distinct_rows(veh, road, sc, bridge)
        )
        print(f"  {nm:>4d} {k / t:>12,.0f} {fl * k / t / 1e9:>8.2f}")
    print("\nwheels (30-mode simple beam, 1e5 steps): vehicle, wheels, kernel steps/s")
    vehicles = [
        ("sprung mass", sprung_mass(mass_kg=5750, stiffness_N_m=1595e3, damping_Ns_m=0.0)),
        ("tno_7dof", build_vehicle(load_preset("vehicle", "tno_7dof"))),
        ("dump_8dof", veh),
    ]
    for name, v in vehicles:
        sc_v = Scenario(speed, approach_m=0.0, run_m=n * dt * speed, dt_s=dt)
        road_v = rough_road(sc_v, v.length_m)
        t, k = kernel_time(v, road_v, sc_v, simple_beam(sc_v.run_m + 2 * v.length_m, 30), repeats)
        print(f"  {name:<12s} {v.n_wheels:>3d} {k / t:>12,.0f}")
    print("\nrun length (8-DOF, 30-mode 40.4 m simple beam, 1 ms): speed, steps, simulate s, "
          "steps/s, peak allocated MB, of which outputs MB")  # fmt: skip
    beam = simple_beam(40.4, 30)
    for speed_kmh in (100.0, 10.0, 1.0):
        sc_l = Scenario(speed_kmh / 3.6, approach_m=50.0, run_m=40.4, dt_s=dt)
        road_l = rough_road(sc_l, veh.length_m)
        nt = sc_l.front_axle_path(veh.length_m).size
        t = best_of(lambda s=sc_l, r=road_l: simulate(veh, r, s, bridge=beam), 1)
        peak = peak_alloc(lambda s=sc_l, r=road_l: simulate(veh, r, s, bridge=beam))
        # q, qd, qdd, load, road, rd, contact, x, t, 4 channels per response point
        # (deflection, acceleration, static deflection, strain); no modal history
        ng = len(beam.girder_ids)
        outputs = nt * 8 * (3 * veh.n_dof + 4 * veh.n_wheels + 2 + 4 * ng)
        print(f"  {speed_kmh:>6.1f} km/h {nt:>9,d} {t:>8.3f} {nt / t:>12,.0f} "
              f"{peak / 1e6:>9.1f} {outputs / 1e6:>9.1f}")  # fmt: skip


if __name__ == "__main__":
    main()
