"""Timings of the bridge model: build (uncached / memory / disk), wheel-path evaluation,
calibration. Runs on one core (BLAS threads pinned to 1 before numpy loads).

    .venv/bin/python benchmarks/bench_bridge.py [--calibrate]

Targets (issue 4): the 40.4 m preset with 30 modes builds in < 3 s; a cached build takes
< 0.1 s; ``modal_load`` for 1e5 points x 30 modes well under 1 s.
"""

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from validate.presets import load_preset  # noqa: E402
from vbisim.bridge import build_bridge, clear_memory_cache  # noqa: E402
from vbisim.bridge.build import girder_modal_bridge  # noqa: E402
from vbisim.bridge.calibrate import calibrate_frequencies  # noqa: E402
from vbisim.bridge.girder import build_girder_fe  # noqa: E402
from vbisim.bridge.girder_params import read_girder_params  # noqa: E402
from vbisim.bridge.modal import solve_modes  # noqa: E402


def best_of(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out


def bench_preset(name, repeat):
    params = load_preset("bridge", name)
    spec = read_girder_params(params)
    t_fe, model = best_of(lambda: build_girder_fe(spec), repeat)
    t_eig, modes = best_of(lambda: solve_modes(model.fe, spec.n_modes), repeat)
    t_rest, _ = best_of(lambda: girder_modal_bridge(model, modes), repeat)
    t_total, bridge = best_of(lambda: build_bridge(params, use_cache=False), repeat)
    fe = model.fe
    n_plate = (model.x_nodes.size - 1) * (model.y_nodes.size - 1)
    n_beams = sum(s.shape[0] for s, _ in model.members.values())
    print(f"\n{name}: span {spec.span_m} m, {spec.n_modes} modes")
    print(
        f"  mesh: deck grid {model.x_nodes.size - 1} x {model.y_nodes.size - 1} plate elements "
        f"({n_plate}), {n_beams} beam elements, {fe.nodes.shape[0]} nodes, {fe.free.size} free DOFs"
    )
    print(
        f"  uncached build {t_total:.3f} s  (assembly {t_fe:.3f} s, eigsh + Ritz {t_eig:.3f} s, "
        f"mode fields/classification {t_rest:.3f} s)"
    )
    with tempfile.TemporaryDirectory() as tmp:
        os.environ["VBISIM_CACHE_DIR"] = tmp
        clear_memory_cache()
        build_bridge(params)  # builds and writes the disk cache
        t_mem, _ = best_of(lambda: build_bridge(params), repeat)

        def from_disk():
            clear_memory_cache()
            return build_bridge(params)

        t_disk, _ = best_of(from_disk, repeat)
    print(f"  cached build: memory {t_mem * 1e6:.0f} us, disk (npz) {t_disk * 1e3:.1f} ms")
    x = np.linspace(-5.0, spec.span_m + 5.0, 100_000)
    t_first, _ = best_of(lambda: (bridge.field._lines.clear(), bridge.modal_load(x, 0.9)), repeat)
    t_again, _ = best_of(lambda: bridge.modal_load(x, 0.9), repeat)
    t_slope, _ = best_of(lambda: bridge.modal_load_slope(x, 0.9), repeat)
    print(
        f"  modal_load 1e5 points x {bridge.n_modes} modes: {t_first * 1e3:.1f} ms "
        f"(new y), {t_again * 1e3:.1f} ms (same y); slope {t_slope * 1e3:.1f} ms"
    )
    print(f"  frequencies [Hz]: {np.array2string(bridge.freq_hz[:6], precision=3)} ...")
    return params


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--calibrate", action="store_true", help="also time the calibrations")
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    print("single core: OMP/OPENBLAS/MKL threads =", os.environ["OMP_NUM_THREADS"])
    for name in ("umeda_steel_40m", "pc_18m"):
        params = bench_preset(name, args.repeat)
        if args.calibrate:
            start = {**params, "calibration": {**params["calibration"],
                     "girder_bending_scale": 1.0, "torsion_scale": 1.0}}  # fmt: skip
            t0 = time.perf_counter()
            result = calibrate_frequencies(start)
            print(
                f"  calibration from factors 1, 1: {time.perf_counter() - t0:.1f} s, "
                f"{result.n_evaluations} evaluations, factors {result.factors}"
            )


if __name__ == "__main__":
    main()
