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
def test_second_process_never_recompiles(tmp_path):
    """A copy of vbisim installed where no __pycache__ can be written: the first process
    compiles into the user cache, the second only loads (no cache miss). Prints the cost."""
    pkg = tmp_path / "site" / "vbisim"
    shutil.copytree(SRC / "vbisim", pkg, ignore=shutil.ignore_patterns("__pycache__"))
    (pkg / "solve" / "__pycache__").write_text("read-only install")
    env = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", "VBISIM_CACHE_DIR")}
    env.update(
        PYTHONPATH=os.pathsep.join([str(tmp_path / "site"), str(SRC)]),
        XDG_CACHE_HOME=str(tmp_path / "xdg"),
        PYTHONDONTWRITEBYTECODE="1",
    )
    runs = []
    for _ in range(2):
        out = subprocess.run(
            [sys.executable, "-c", PROBE], env=env, capture_output=True, text=True, check=True
        )
        runs.append(json.loads(out.stdout.strip().splitlines()[-1]))
    first, second = runs
    assert first["how"] == "user" and first["dir"] == str(tmp_path / "xdg" / "vbisim" / "numba")
    assert any(Path(first["dir"]).rglob("*.nbi")), "no index files in the user cache"
    for name, (hits, misses) in second["stats"].items():
        assert misses == 0 and hits >= 1, (name, second["stats"])
    for name, (_, misses) in first["stats"].items():
        assert misses >= 1, (name, first["stats"])  # it did compile the first time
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
probe_module.f(1)
print(json.dumps([sum(probe_module.f.stats.cache_hits.values()),
                  sum(probe_module.f.stats.cache_misses.values())]))
"""


def test_a_changed_helper_file_recompiles_the_kernel_that_depends_on_it(tmp_path):
    """Numba's cache checks only the compiled function's own file; ``depends`` (and this
    package's ``_jit.py``, the compile options) enter its stamp too, so a changed helper file
    recompiles the function once, and the next process loads it again."""
    helper = tmp_path / "helper.py"
    helper.write_text("A = 1\n")
    (tmp_path / "probe_module.py").write_text(
        "from vbisim._jit import njit\n"
        f"@njit(depends=({str(helper)!r},))\n"
        "def f(x):\n    return x + 1\n"
    )

    def hits_misses():
        return run_probe(STAMP_PROBE, tmp_path)

    assert hits_misses() == [0, 1]  # compiled
    assert hits_misses() == [1, 0]  # loaded
    helper.write_text("A = 2\n")
    assert hits_misses() == [0, 1]  # the helper changed: compiled again
    assert hits_misses() == [1, 0]


def test_the_coupled_kernel_is_stamped_with_its_helpers():
    """numba's internals the stamp relies on are where :func:`vbisim._jit.njit` expects them
    (else it leaves the stamp alone, and this fails)."""
    from vbisim.solve import coupled_kernel

    stamp = coupled_kernel._coupled_kernel._cache._cache_file._source_stamp
    assert isinstance(stamp, tuple) and len(stamp) == 2 and len(stamp[1]) == 64


REFRESH_PROBE = r"""
import json, sys
sys.path.insert(0, sys.argv[1])
import numpy as np
import probe_module
out = {"value": float(probe_module.f(np.arange(4.0)))}
out["stats"] = [sum(probe_module.f.stats.cache_hits.values()),
                sum(probe_module.f.stats.cache_misses.values())]
# numba imports these while it refreshes its context, and not before
out["refreshed"] = "numba.cpython.listobj" in sys.modules
import numba
from numba.typed import List
@numba.njit(cache=False)
def other(n):  # another function of the process, using a feature of the refresh
    xs = List()
    for i in range(n):
        xs.append(i * 0.5)
    return xs[n - 1]
out["other"] = other(5)
out["refreshed_after"] = "numba.cpython.listobj" in sys.modules
print(json.dumps(out))
"""


def test_a_cached_kernel_loads_without_numbas_context_refresh(tmp_path):
    """A process that only loads cached kernels skips numba's context refresh (0.25-0.4 s:
    ``vbisim._jit._load_without_refresh``); the loaded code gives the compiled result, and a
    function compiled later in the same process gets the full context as before."""
    (tmp_path / "probe_module.py").write_text(
        "from vbisim._jit import njit\n"
        "@njit\n"
        "def f(x):\n    s = 0.0\n    for v in x:\n        s += v * v\n    return s\n"
    )
    compiled, loaded = run_probe(REFRESH_PROBE, tmp_path), run_probe(REFRESH_PROBE, tmp_path)
    assert compiled["stats"] == [0, 1] and compiled["refreshed"]  # a compilation refreshes
    assert loaded["stats"] == [1, 0]
    assert not loaded["refreshed"]
    assert loaded["value"] == compiled["value"] == 14.0
    assert loaded["other"] == compiled["other"] == 2.0
    assert loaded["refreshed_after"]


def test_vbisim_kernels_load_without_the_refresh():
    """numba's internals are where ``_load_without_refresh`` expects them (else it leaves the
    cache alone, and this fails)."""
    import importlib

    coupled_kernel = importlib.import_module("vbisim.solve.coupled_kernel")
    newmark = importlib.import_module("vbisim.solve.newmark")
    for kernel in (coupled_kernel._coupled_kernel, newmark._lti_kernel):
        assert "load_overload" in vars(kernel._cache), kernel


LOAD_HOOK_PROBE = r"""
import json, sys, threading, time
sys.path.insert(0, sys.argv[1])
from vbisim import _jit
calls = []
def first():
    calls.append("first")
def broken():
    raise RuntimeError("ignored")
def withdrawn():
    calls.append("withdrawn")
for fn in (first, broken, withdrawn):
    _jit.on_next_load(fn)
_jit.cancel_next_load(withdrawn)
import probe_module
probe_module.spin(10)
probe_module.spin(10)  # loaded once: nothing more is called
# the kernel holds no global lock: this thread counts while it runs
count, running = [0], threading.Event()
def counter():
    running.set()
    while running.is_set():
        count[0] += 1
t = threading.Thread(target=counter)
t.start()
running.wait()
t0, c0 = time.perf_counter(), count[0]
time.sleep(0.1)  # the counter alone
rate = (count[0] - c0) / (time.perf_counter() - t0)
t0, c0 = time.perf_counter(), count[0]
probe_module.spin(20_000_000)
during, kernel_s = count[0] - c0, time.perf_counter() - t0
running.clear()
t.join()
print(json.dumps({"calls": calls, "left": len(_jit._ON_NEXT_LOAD), "during": during,
                  "kernel_s": kernel_s, "rate": rate}))
"""


def test_on_next_load_is_called_once_as_a_cached_kernel_loads(tmp_path):
    """``_jit.on_next_load`` runs its functions once, right after a kernel's machine code is
    loaded from the cache (nothing when it is compiled instead), ignores their exceptions and
    skips a withdrawn one; the kernel (``KERNEL``: ``nogil``) lets another thread run."""
    (tmp_path / "probe_module.py").write_text(
        "import math\nfrom vbisim._jit import KERNEL, njit\n"
        "@njit(**KERNEL)\n"
        "def spin(n):\n    s = 1.0\n    for i in range(n):\n"
        "        s = math.sqrt(s + i)\n    return s\n"  # a chain: not vectorised
    )
    compiled, loaded = run_probe(LOAD_HOOK_PROBE, tmp_path), run_probe(LOAD_HOOK_PROBE, tmp_path)
    assert compiled["calls"] == []  # compiled: no load, nothing called
    assert loaded["calls"] == ["first"]
    assert loaded["left"] == 0  # the broken one was called (and its error ignored) too
    # the other thread counts during the kernel at a good part of its rate alone; a kernel
    # holding the lock lets it count only while the caller waits for the lock, before the call
    assert loaded["kernel_s"] > 0.05, loaded  # long enough to tell
    assert loaded["during"] > 0.3 * loaded["rate"] * loaded["kernel_s"], loaded


def test_vbisim_kernels_run_without_the_global_lock():
    import importlib

    coupled_kernel = importlib.import_module("vbisim.solve.coupled_kernel")
    newmark = importlib.import_module("vbisim.solve.newmark")
    for kernel in (coupled_kernel._coupled_kernel, newmark._lti_kernel):
        assert kernel.targetoptions.get("nogil") is True, kernel
