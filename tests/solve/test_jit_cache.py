"""Numba compiled once: where the kernels are cached, and that a second process loads them."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from vbisim import _jit

SRC = Path(__file__).resolve().parents[2] / "src"


def test_user_setting_wins(monkeypatch, tmp_path):
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "mine"))
    assert _jit.choose_cache_dir() == ("user-set", tmp_path / "mine")


def test_in_tree_when_the_package_is_writable(monkeypatch, tmp_path):
    monkeypatch.delenv("NUMBA_CACHE_DIR", raising=False)
    (tmp_path / "pkg" / "solve").mkdir(parents=True)
    assert _jit.choose_cache_dir(tmp_path / "pkg") == ("in-tree", None)
    assert (tmp_path / "pkg" / "solve" / "__pycache__").is_dir()


def test_read_only_install_falls_back_to_the_user_cache(monkeypatch, tmp_path):
    """A package directory that cannot take a __pycache__ (here a file is in the way, which
    stops even root) sends the kernels to vbisim's user cache directory."""
    monkeypatch.delenv("NUMBA_CACHE_DIR", raising=False)
    monkeypatch.delenv("VBISIM_CACHE_DIR", raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    (tmp_path / "pkg" / "solve").mkdir(parents=True)
    (tmp_path / "pkg" / "solve" / "__pycache__").write_text("not a directory")
    how, where = _jit.choose_cache_dir(tmp_path / "pkg")
    assert (how, where) == ("user", tmp_path / "xdg" / "vbisim" / "numba")
    monkeypatch.setenv("VBISIM_CACHE_DIR", str(tmp_path / "vb"))
    assert _jit.choose_cache_dir(tmp_path / "pkg") == ("user", tmp_path / "vb" / "numba")


PROBE = r"""
import importlib, json, time
t0 = time.perf_counter()
import numpy as np
from vbisim import _jit
from vbisim.bridge import build_bridge
from vbisim.road.profile import RoadProfile
from vbisim.solve import Scenario, simulate
from vbisim.solve import coupled
newmark = importlib.import_module("vbisim.solve.newmark")
from vbisim.vehicle import sprung_mass
veh = sprung_mass(mass_kg=5750, stiffness_N_m=1595e3, damping_Ns_m=1e3)
beam = build_bridge({"model": "simple_beam", "span_m": 25.0, "EI_Nm2": 4.9e10,
                     "mass_per_m_kg": 18358.0, "n_modes": 5})
sc = Scenario(20.0, approach_m=2.0, run_m=25.0, dt_s=1e-3)
road = RoadProfile(np.array([-10.0, 40.0]), np.zeros(2), np.zeros(2))
t1 = time.perf_counter()
simulate(veh, road, sc, bridge=beam)
simulate(veh, road, Scenario(20.0, approach_m=2.0, run_m=25.0, dt_s=1e-3))
t2 = time.perf_counter()
stats = {f.__name__: [sum(f.stats.cache_hits.values()), sum(f.stats.cache_misses.values())]
         for f in (coupled._coupled_kernel, newmark._lti_kernel)}
print(json.dumps({"how": _jit.CACHE_HOW, "dir": str(_jit.CACHE_DIR), "stats": stats,
                  "import_s": t1 - t0, "first_simulate_s": t2 - t1}))
"""


@pytest.mark.slow
def test_second_process_never_recompiles_and_an_edited_kernel_file_compiles(tmp_path):
    """A copy of vbisim installed where no __pycache__ can be written: the first process
    compiles into the user cache, the second only loads (no cache miss); after an edit of
    the coupled kernel's file (where its helpers live, ``_contact_rows`` among them) the
    coupled kernel compiles again and the untouched Newmark kernel still loads. Prints the
    cost."""
    pkg = tmp_path / "site" / "vbisim"
    shutil.copytree(SRC / "vbisim", pkg, ignore=shutil.ignore_patterns("__pycache__"))
    (pkg / "solve" / "__pycache__").write_text("read-only install")
    env = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", "VBISIM_CACHE_DIR")}
    env.update(
        PYTHONPATH=os.pathsep.join([str(tmp_path / "site"), str(SRC)]),
        XDG_CACHE_HOME=str(tmp_path / "xdg"),
        PYTHONDONTWRITEBYTECODE="1",
    )

    def probe():
        out = subprocess.run(
            [sys.executable, "-c", PROBE], env=env, capture_output=True, text=True, check=True
        )
        return json.loads(out.stdout.strip().splitlines()[-1])

    first, second = probe(), probe()
    assert first["how"] == "user" and first["dir"] == str(tmp_path / "xdg" / "vbisim" / "numba")
    assert any(Path(first["dir"]).rglob("*.nbi")), "no index files in the user cache"
    for name, (hits, misses) in second["stats"].items():
        assert misses == 0 and hits >= 1, (name, second["stats"])
    for name, (_, misses) in first["stats"].items():
        assert misses >= 1, (name, first["stats"])  # it did compile the first time
    kernel_file = pkg / "solve" / "coupled_kernel.py"
    kernel_file.write_text(
        kernel_file.read_text().replace(
            "    nw, nm = P.shape\n", "    nw, nm = P.shape  # edited\n", 1
        )
    )
    edited = probe()
    assert edited["stats"]["_coupled_kernel"][1] >= 1, edited["stats"]  # compiled again
    assert edited["stats"]["_lti_kernel"] == [second["stats"]["_lti_kernel"][0], 0]
    print(
        f"\nfirst process: first simulate() {first['first_simulate_s']:.2f} s (compiles); "
        f"second: {second['first_simulate_s']:.2f} s (loads)"
    )


def run_probe(script: str, module_dir: Path):
    """``script`` run in a new interpreter with ``module_dir`` as its first argument and a
    numba cache of its own there (``module_dir/cache``); the JSON of its last line."""
    env = {**os.environ, "NUMBA_CACHE_DIR": str(module_dir / "cache")}
    env["PYTHONPATH"] = os.pathsep.join([str(SRC), env.get("PYTHONPATH", "")])
    out = subprocess.run(
        [sys.executable, "-c", script, str(module_dir)],
        env=env,
        capture_output=True,
        text=True,
        check=True,
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


STAMP_PROBE = r"""
import json, sys
sys.path.insert(0, sys.argv[1])
import probe_module
value = probe_module.kernel(1.0)
print(json.dumps([sum(probe_module.kernel.stats.cache_hits.values()),
                  sum(probe_module.kernel.stats.cache_misses.values()), value]))
"""

PROBE_MODULE = """from vbisim._jit import KERNEL, njit
@njit(inline="always", **KERNEL)
def _helper(x):
    return x + {increment}
@njit(**KERNEL)
def kernel(x):
    return 2.0 * _helper(x)
"""


def test_a_second_process_loads_the_kernel_and_an_edited_helper_compiles_it(tmp_path):
    """:func:`vbisim._jit.njit` caches on disk: a second process loads the kernel (a hit, no
    miss); an edit of a helper in the kernel's file (where vbisim keeps a kernel's helpers)
    compiles the kernel again, with the new helper, once."""
    module = tmp_path / "probe_module.py"
    module.write_text(PROBE_MODULE.format(increment=1.0))

    def hits_misses_value():
        return run_probe(STAMP_PROBE, tmp_path)

    assert hits_misses_value() == [0, 1, 4.0]  # compiled
    assert hits_misses_value() == [1, 0, 4.0]  # loaded
    module.write_text(PROBE_MODULE.format(increment=2.0))
    assert hits_misses_value() == [0, 1, 6.0]  # the helper changed: compiled again
    assert hits_misses_value() == [1, 0, 6.0]


def test_the_coupled_kernels_compiled_helpers_live_in_its_file():
    """Numba's cache hashes the compiled function's own file only: every compiled function
    the coupled kernel calls must be defined in ``coupled_kernel.py`` (a helper elsewhere
    could change without the cached kernel noticing)."""
    import dis

    from numba.extending import is_jitted

    from vbisim.solve import coupled_kernel

    called = {
        ins.argval
        for ins in dis.get_instructions(coupled_kernel._coupled_kernel.py_func)
        if ins.opname == "LOAD_GLOBAL"
    }
    jitted = {name for name in called if is_jitted(getattr(coupled_kernel, name, None))}
    assert {"_contact_rows", "_angles", "_outputs_at", "_solve_in_place"} <= jitted
    for name in jitted:
        func = getattr(coupled_kernel, name).py_func
        assert func.__module__ == coupled_kernel.__name__, name


def test_vbisim_kernels_run_without_the_global_lock():
    """``KERNEL`` compiles with ``nogil``: other threads of the process run beside a
    simulation."""
    import importlib

    coupled_kernel = importlib.import_module("vbisim.solve.coupled_kernel")
    newmark = importlib.import_module("vbisim.solve.newmark")
    for kernel in (coupled_kernel._coupled_kernel, newmark._lti_kernel):
        assert kernel.targetoptions.get("nogil") is True, kernel
