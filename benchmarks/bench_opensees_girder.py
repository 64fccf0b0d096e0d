"""OpenSees moving-load transient against vbisim's modal solution on the 40.4 m girder bridge,
at equal accuracy of the girders' midspan deflections (issue 9, "a peer measured side by
side").

The FE model is the one the eigen cross-check test hands to OpenSees
(``tests/bridge/test_opensees_crosscheck.py``): the ``umeda_steel_40m`` preset as a grillage
(``deck.model: none``: girders, cross beams, bracing as beam elements, the deck's mass lumped
on the girder lines), 172 nodes, 1 012 free DOFs; Rayleigh damping with vbisim's ``alpha,
beta`` (2 % in modes 1 and 2). The load: the 8-DOF dump truck's six static wheel loads
(200.6 kN) at their positions (axle offsets, wheel tracks +-0.90/0.93 m), moving at
``--speed-kmh`` from the first axle at the entrance until the last wheel has left.

* OpenSees (what a structural engineer does without vbisim): the full model, each wheel load
  shared among the four nodes of its deck cell by the bilinear weights vbisim's deck field
  uses (Eq. 3), one ``Path`` time series per loaded node, Newmark average acceleration,
  ``algorithm Linear -factorOnce``, the fastest of the ``BandSPD``/``SparseSYM``/``UmfPack``
  systems, midspan vertical
  displacements by a ``Node`` recorder. Timed: model definition, load series, analysis,
  reading the record.
* vbisim: the modal bridge of the same FE model (``n_modes`` modes) and ``simulate()`` with
  the same six loads as massless moving forces (the coupled kernel with a vehicle of no DOF).
  Timed twice: ``simulate()`` alone (the modes come from vbisim's cache, as in every run
  after the first) and with the modal analysis (``build_bridge`` uncached).

Accuracy: each tool against its own converged answer (OpenSees at ``dt_ref``; vbisim with
``--ref-modes`` modes at ``dt_ref``), error = the largest midspan deflection difference of
any girder at any instant / the largest converged deflection; and, stricter for vbisim (its
modal truncation counts), both against OpenSees' converged answer of the FE model. For each
target (1 %, 0.1 %) the cheapest configuration that reaches it (time steps from 32 ms
halving, mode counts 5..240) is timed, best of ``--repeats`` (CPU time, one thread each),
and the ratio printed. The two converged answers are compared too (the modal truncation of
vbisim's model).

Run: ``PYTHONPATH=src python benchmarks/bench_opensees_girder.py [--speed-kmh 22]``
(needs OpenSeesPy, and Debian's libblas3 and liblapack3).
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import argparse  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "tests" / "bridge"), str(ROOT / "tests")]

import openseespy.opensees as ops  # noqa: E402
from test_opensees_crosscheck import build_opensees_grillage  # noqa: E402

from peer_timing import best_time, run_linear_transient  # noqa: E402
from validate.presets import load_preset  # noqa: E402
from vbisim.bridge import build_bridge  # noqa: E402
from vbisim.bridge.girder import build_girder_fe, read_girder_params  # noqa: E402
from vbisim.road.profile import RoadProfile  # noqa: E402
from vbisim.solve import Scenario, simulate  # noqa: E402
from vbisim.vehicle import build_vehicle  # noqa: E402
from vbisim.vehicle.model import Tyre, Vehicle  # noqa: E402

MODES = (5, 10, 20, 40, 60, 80, 120, 160, 240)


def grillage_params(n_modes):
    params = load_preset("bridge", "umeda_steel_40m")
    return {**params, "n_modes": n_modes, "deck": {**params["deck"], "model": "none"}}


def moving_loads():
    """The dump truck's six static wheel loads as massless moving forces at its wheels."""
    truck = build_vehicle(load_preset("vehicle", "dump_8dof"))
    tyres = tuple(
        Tyre(wid, None, side, fixed_load_N=float(p), x_m=float(off))
        for wid, side, p, off in zip(
            truck.wheel_ids, truck.wheel_sides, truck.static_load_N, truck.wheel_offset_m,
            strict=True,
        )
    )  # fmt: skip
    loads = Vehicle("dump_8dof_static_loads", (), (), tyres)
    loads.wheel_y_m = truck.wheel_y_m.copy()  # a fixed-load contact has no part to place it
    return loads


def path_x(loads, span, speed, dt):
    sc = Scenario(speed, approach_m=0.0, run_m=span, exit_m=0.0, dt_s=dt)
    return sc, sc.front_axle_path(loads.length_m)


# ---- OpenSees ------------------------------------------------------------------------------
def nodal_load_histories(model, loads, x_front):
    """``{node: F(t)}`` [N, downward]: each wheel load on the 4 nodes of its deck cell with the
    bilinear weights of the deck field (Eq. 3)."""
    X, Y = model.x_nodes, model.y_nodes
    out = {}
    for w in range(loads.n_wheels):
        xw = x_front + loads.wheel_offset_m[w]
        on = (xw >= 0.0) & (xw <= X[-1])
        k = np.flatnonzero(on)
        i = np.clip(np.searchsorted(X, xw[on], side="right") - 1, 0, X.size - 2)
        s = (xw[on] - X[i]) / (X[i + 1] - X[i])
        j = int(np.clip(np.searchsorted(Y, loads.wheel_y_m[w], side="right") - 1, 0, Y.size - 2))
        t = (loads.wheel_y_m[w] - Y[j]) / (Y[j + 1] - Y[j])
        P = loads.static_load_N[w]
        for di, dj, weight in (
            (0, 0, (1 - s) * (1 - t)), (1, 0, s * (1 - t)), (0, 1, (1 - s) * t), (1, 1, s * t),
        ):  # fmt: skip
            nodes = model.node(i + di, j + dj)
            for node in np.unique(nodes):
                sel = nodes == node
                hist = out.setdefault(int(node), np.zeros(x_front.size))
                np.add.at(hist, k[sel], P * weight[sel])
    return out


def opensees_run(model, alpha, beta, loads, speed, dt, system, record_dir):
    """Midspan deflections (n_t, n_girders) [m, down +] of the girders, OpenSees transient."""
    _, x = path_x(loads, model.spec.span_m, speed, dt)
    build_opensees_grillage(model)
    ops.rayleigh(alpha, beta, 0.0, 0.0)
    for tag, (node, hist) in enumerate(nodal_load_histories(model, loads, x).items(), start=1):
        ops.timeSeries("Path", tag, "-dt", dt, "-values", *hist.tolist())
        ops.pattern("Plain", tag, tag)
        ops.load(node, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0)
    mid = [int(model.node(model.midspan_row, j)) for j in model.girder_columns]
    out = Path(record_dir) / "mid.out"
    ops.recorder("Node", "-file", str(out), "-node", *mid, "-dof", 3, "disp")
    run_linear_transient(ops, x.size - 1, dt, system)  # wipes the model: the record is closed
    w = -np.loadtxt(out, ndmin=2)
    return np.vstack([np.zeros((1, len(mid))), w])  # the record starts after the first step


# ---- vbisim --------------------------------------------------------------------------------
def vbisim_run(bridge, loads, speed, dt):
    sc, _ = path_x(loads, bridge.span_m, speed, dt)
    x0, x1 = sc.road_range(loads.length_m)
    road = RoadProfile(np.array([x0 - 1.0, x1 + 1.0]), np.zeros(2), np.zeros(2), "smooth")
    return simulate(loads, road, sc, bridge=bridge).response_w_m


def error(w, ref, step):
    """Largest |w - ref| over the girders and the common instants / largest |ref|."""
    r = ref[::step]
    n = min(len(r), len(w))
    return float(np.abs(w[:n] - r[:n]).max() / np.abs(ref).max())


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--speed-kmh", type=float, default=22.0)
    ap.add_argument("--dt-ref-ms", type=float, default=0.125)
    ap.add_argument("--ref-modes", type=int, default=400)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--targets", type=float, nargs="+", default=[1e-2, 1e-3])
    a = ap.parse_args()
    speed = a.speed_kmh / 3.6
    loads = moving_loads()
    model = build_girder_fe(read_girder_params(grillage_params(30)))
    with tempfile.TemporaryDirectory() as cache:
        ref_bridge = build_bridge(grillage_params(a.ref_modes), cache_dir=cache)
    alpha, beta = ref_bridge.rayleigh_alpha_per_s, ref_bridge.rayleigh_beta_s
    dt_ref = a.dt_ref_ms * 1e-3
    dts = [dt_ref * 2**k for k in range(8, 0, -1)]  # 32 ms .. 0.25 ms with the default ref
    print(
        f"grillage of umeda_steel_40m: {model.fe.nodes.shape[0]} nodes, {model.fe.free.size} "
        f"free DOFs; six static wheel loads ({loads.static_load_N.sum() / 1e3:.1f} kN) at "
        f"{a.speed_kmh:g} km/h; Rayleigh alpha {alpha:.4g} 1/s, beta {beta:.4g} s"
    )

    with tempfile.TemporaryDirectory() as rec:
        systems = {}
        for system in ("BandSPD", "SparseSYM", "UmfPack"):
            t, _ = best_time(lambda s=system: opensees_run(model, alpha, beta, loads, speed, 4e-3,
                                                           s, rec), 1)  # fmt: skip
            systems[system] = t
        system = min(systems, key=systems.get)
        tried = ", ".join(f"{k} {v:.2f} s" for k, v in systems.items())
        print(f"OpenSees system: {system} ({tried} at dt = 4 ms)")
        ops_ref = opensees_run(model, alpha, beta, loads, speed, dt_ref, system, rec)
        ops_rows = []
        for dt in dts:
            t, w = best_time(lambda d=dt: opensees_run(model, alpha, beta, loads, speed, d,
                                                       system, rec), a.repeats)  # fmt: skip
            ops_rows.append((dt, t, error(w, ops_ref, round(dt / dt_ref))))
    vb_ref = vbisim_run(ref_bridge, loads, speed, dt_ref)
    gap = float(np.abs(vb_ref - ops_ref[: len(vb_ref)]).max() / np.abs(ops_ref).max())
    print(f"converged answers: peak midspan deflection OpenSees {ops_ref.max() * 1e3:.3f} mm, "
          f"vbisim ({a.ref_modes} modes) {vb_ref.max() * 1e3:.3f} mm; largest difference "
          f"{gap:.2e} of the peak")  # fmt: skip

    print("\nOpenSees: dt [ms], CPU [s], error")
    for dt, t, e in ops_rows:
        print(f"  {dt * 1e3:7.3f} {t:8.3f} {e:9.2e}")
    vb_rows = []
    print("vbisim: modes, dt [ms], simulate CPU [s], modal analysis CPU [s], error (own), "
          "error (against OpenSees' converged answer)")  # fmt: skip
    for n_modes in MODES:
        t_build, bridge = best_time(
            lambda n=n_modes: build_bridge(grillage_params(n), use_cache=False), 1
        )
        for dt in dts:
            t, w = best_time(lambda d=dt, b=bridge: vbisim_run(b, loads, speed, d), a.repeats)
            e = error(w, vb_ref, round(dt / dt_ref))
            e_fe = error(w, ops_ref, round(dt / dt_ref))
            vb_rows.append((n_modes, dt, t, t_build, e, e_fe))
            print(f"  {n_modes:4d} {dt * 1e3:7.3f} {t:8.4f} {t_build:8.3f} {e:9.2e} {e_fe:9.2e}")

    for col, how in ((4, "each against its own converged answer"),
                     (5, "both against OpenSees' converged answer of the FE model")):  # fmt: skip
        print(f"\nat equal accuracy ({how}):")
        summary(ops_rows, vb_rows, col, a.targets)
    print("  target (issue 9): >= 50 x")


def summary(ops_rows, vb_rows, col, targets):
    for target in targets:
        o = [r for r in ops_rows if r[2] <= target]
        v = [r for r in vb_rows if r[col] <= target]
        if not o or not v:
            print(f"  {target:.1e}: not reached by {'OpenSees' if not o else 'vbisim'}")
            continue
        o_best = min(o, key=lambda r: r[1])
        v_best = min(v, key=lambda r: r[2])
        v_cold = min(v, key=lambda r: r[2] + r[3])
        print(
            f"  error <= {target:.1e}: OpenSees dt {o_best[0] * 1e3:g} ms {o_best[1]:.3f} s; "
            f"vbisim {v_best[0]} modes dt {v_best[1] * 1e3:g} ms {v_best[2]:.4f} s -> "
            f"{o_best[1] / v_best[2]:.0f} x (modes cached); with the modal analysis "
            f"({v_cold[0]} modes, dt {v_cold[1] * 1e3:g} ms, {v_cold[2] + v_cold[3]:.3f} s) "
            f"{o_best[1] / (v_cold[2] + v_cold[3]):.1f} x"
        )


if __name__ == "__main__":
    main()
