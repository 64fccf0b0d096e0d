"""Time and memory of a whole ``python -m validate`` process, its worker processes included.

    python benchmarks/proc_measure.py [--repeats 3] [--shared-store] [--] ARG ...
                                                                 e.g.  -- +case=verify

Runs ``python -m validate ARG ...`` (the code of this checkout, or of ``VBISIM_BENCH_SRC``)
``--repeats`` times, each in a fresh scratch project root (``VBISIM_ROOT``: nothing reused from
a case's simulation cache; numba's cache and the bridge-mode cache are the user's, so a
warm-up run fills them), and prints for each run and the best:

* wall time, and the CPU time of the whole process tree (``RUSAGE_CHILDREN``: user + system
  of every process that ended, workers included);
* ``peak RSS, largest process``: the largest ``ru_maxrss`` of any one process of the tree
  (exact, from the kernel);
* ``peak RSS, tree``: the largest sum of the resident sizes of every process of the tree at
  one instant, sampled every ``--interval`` s (shared library pages are counted once per
  process, so this over-counts what the tree really holds);
* ``peak anon, tree``: the same sum of anonymous (non-file-backed) resident memory, i.e.
  without the pages of shared libraries (numba/LLVM, scipy, pyarrow, matplotlib); a forked
  worker's copy-on-write pages still count once per process;
* ``peak PSS, tree``: the same sum of proportional set sizes (each shared page divided among
  the processes that map it): the physical memory the tree holds, counted once; and each
  process's share at that instant (``app``, ``fork server``, ``worker``, ``spawned``: the
  tracking worker, if it is spawned, ...).

CPU: ``RUSAGE_CHILDREN`` only counts processes that were waited for up the chain; a worker
its parent never reaps is missing there, so the sampled sum of every process's CPU time
(``/proc/<pid>/stat``, last sample before it ended) is printed beside it.

``--shared-store`` logs every run into one store that the warm-up run creates, so that the
measured runs go into an existing store and experiment, as every run after a project's first
does.

The app's own process is the one Python starts; the case runner's workers fork from
multiprocessing's fork server: all are descendants and are counted.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import psutil

ROOT = Path(__file__).resolve().parents[1]
SRC = Path(os.environ.get("VBISIM_BENCH_SRC", ROOT / "src")).resolve()
"""The checkout whose code is measured (``VBISIM_BENCH_SRC`` for another one, e.g. main before
a change); put first on ``PYTHONPATH`` as an absolute path, ahead of any installed copy."""
PAGE = os.sysconf("SC_PAGE_SIZE")


TICK = os.sysconf("SC_CLK_TCK")


def _role(p: psutil.Process, roles: dict[int, str], root: int) -> str:
    """What process ``p`` of the tree is: ``app`` (the root), ``fork server``, ``worker`` (forked
    by the fork server), ``spawned`` (e.g. MLflow's tracking worker), ``resource tracker``,
    ``tracking worker`` (forked from the app, SQLAlchemy loaded) or ``forked`` (forked from the
    app: a case worker); remembered per pid once known."""
    if p.pid in roles:
        return roles[p.pid]
    if p.pid == root:
        role = "app"
        try:
            roles["cmd"] = " ".join(p.cmdline())
        except psutil.Error:
            pass
    else:
        try:
            cmd = " ".join(p.cmdline())
            parent = p.ppid()
        except psutil.Error:
            return "?"
        if "resource_tracker" in cmd:
            role = "resource tracker"
        elif roles.get(parent) == "fork server":
            role = "worker"
        elif "forkserver" in cmd:
            role = "fork server"
        elif "spawn_main" in cmd:
            role = "spawned"
        elif parent == root and cmd == roles.get("cmd"):
            role = "forked"  # from the app: told apart by :func:`_forked_role` at a peak
        else:
            role = "other"
    roles[p.pid] = role
    return role


def _forked_role(pid: int) -> str:
    """A process forked from the app: ``tracking worker`` once it has loaded SQLAlchemy (MLflow's
    store), else ``worker`` (a case worker)."""
    try:
        with open(f"/proc/{pid}/maps") as f:
            return "tracking worker" if "sqlalchemy" in f.read() else "worker"
    except OSError:
        return "forked"


def _tree_sample(
    proc: psutil.Process, cpu_seen: dict, roles: dict | None = None, parts: list | None = None
) -> tuple[int, int, int]:
    """``(rss, anon, pss)`` bytes summed over ``proc`` and its descendants at this instant;
    ``cpu_seen[pid]`` is updated with each process's CPU seconds so far; ``parts``, if given,
    receives ``(role, pid, pss)`` of each process."""
    rss = anon = pss = 0
    try:
        procs = [proc, *proc.children(recursive=True)]
    except psutil.NoSuchProcess:
        return 0, 0, 0
    roles = {} if roles is None else roles
    for p in sorted(procs, key=lambda q: q.pid):
        try:
            with open(f"/proc/{p.pid}/statm") as f:
                fields = f.read().split()
            with open(f"/proc/{p.pid}/smaps_rollup") as f:
                rollup = f.read()
            with open(f"/proc/{p.pid}/stat") as f:
                stat = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        resident, shared = int(fields[1]) * PAGE, int(fields[2]) * PAGE
        rss += resident
        anon += resident - shared
        for line in rollup.splitlines():
            if line.startswith("Pss:"):
                own = int(line.split()[1]) * 1024
                pss += own
                if parts is not None:
                    parts.append((_role(p, roles, proc.pid), p.pid, own))
                break
        cpu_seen[p.pid] = (int(stat[11]) + int(stat[12])) / TICK  # utime + stime
    return rss, anon, pss


def machine_speed_s(n: int = 5_000_000) -> float:
    """Seconds per million additions of a fixed pure-Python loop (``n`` of them), best of 3:
    printed beside the measurements, so figures taken while the machine is slower (other
    tenants of the host, its clock) can be told apart from a change in the code. About 0.05 s
    per million on the 2-vCPU machine of ``docs/performance.md`` at its fastest, 0.07-0.08 on
    its slow days. It takes about 1 s."""
    times = []
    for _ in range(3):
        t0 = time.perf_counter()
        total = 0
        for i in range(n):
            total += i
        times.append(time.perf_counter() - t0)
    return min(times) / (n / 1e6)


def machine_line() -> str:
    """One line naming the machine's speed now (:func:`machine_speed_s`) and its load."""
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    return (
        f"machine: {machine_speed_s():.3f} s per million Python additions "
        "(0.04-0.05 at the fastest on the 2-vCPU machine of docs/performance.md), "
        f"load average {load:.1f}"
    )


def run_measured(args, cwd=None, env=None, interval=0.01, python=sys.executable) -> dict:
    """Run ``python -m validate *args`` once; returns wall, cpu, returncode and the peaks.

    The source tree's modules are compiled to bytecode once and reused, as an installed
    package's are (``PYTHONDONTWRITEBYTECODE`` is dropped for the measured process: set, every
    run would compile some 200 modules of ``src`` again)."""
    env = {**os.environ, **(env or {})}
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    env["PYTHONPATH"] = str(SRC)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    child = subprocess.Popen(
        [python, "-m", "validate", *args],
        cwd=cwd,
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    proc = psutil.Process(child.pid)
    peak = {"rss": 0, "anon": 0, "pss": 0}
    cpu_seen: dict[int, float] = {}
    roles: dict[int, str] = {}
    at_peak: list = []  # (role, pid, pss) of each process when the PSS sum peaked
    done = threading.Event()

    def sample():
        while not done.is_set():
            parts: list = []
            sampled = _tree_sample(proc, cpu_seen, roles, parts)
            if sampled[2] > peak["pss"]:
                at_peak[:] = [
                    (_forked_role(pid) if role == "forked" else role, pid, own)
                    for role, pid, own in parts
                ]
            for key, value in zip(("rss", "anon", "pss"), sampled, strict=True):
                peak[key] = max(peak[key], value)
            time.sleep(interval)

    sampler = threading.Thread(target=sample, daemon=True)
    sampler.start()
    _, err = child.communicate()
    wall = time.perf_counter() - t0
    done.set()
    sampler.join()
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    # RUSAGE_CHILDREN's ru_maxrss: the largest of any waited-for descendant (KiB), cumulative
    # over this process's life: a run's own value is only reliable when it is the largest yet.
    return {
        "wall_s": wall,
        "cpu_s": cpu,
        "cpu_sampled_s": sum(cpu_seen.values()),
        "returncode": child.returncode,
        "max_process_rss_mb": after.ru_maxrss / 1024,
        "tree_rss_mb": peak["rss"] / 1e6,
        "tree_anon_mb": peak["anon"] / 1e6,
        "tree_pss_mb": peak["pss"] / 1e6,
        "pss_at_peak_mb": [[role, pid, own / 1e6] for role, pid, own in at_peak],
        "stderr_tail": err.strip().splitlines()[-3:],
    }


def measure(args, repeats=3, warmup=True, interval=0.01, label=None, python=sys.executable):
    """``repeats`` measured runs (after one warm-up run), each in a fresh scratch project root
    (so a case reuses no simulation from its content-keyed cache); prints each and returns
    the list of results. Each run is measured from a short-lived helper process of its own,
    so that ``max_process_rss_mb`` (``RUSAGE_CHILDREN``) is that run's."""
    label = label or " ".join(args)
    results = []
    for k in range(repeats + bool(warmup)):
        with tempfile.TemporaryDirectory(prefix="vbisim-bench-") as root:
            r = _isolated(args, root, {"VBISIM_ROOT": root}, interval, python)
        if k or not warmup:
            results.append(r)
    for r in results:
        print(
            f"  {label}: exit {r['returncode']}, {r['wall_s']:.2f} s wall, {r['cpu_s']:.2f} s CPU "
            f"(reaped tree; {r['cpu_sampled_s']:.2f} s sampled), peak RSS "
            f"{r['max_process_rss_mb']:.0f} MB (largest process); tree, sampled: RSS "
            f"{r['tree_rss_mb']:.0f} MB, anon {r['tree_anon_mb']:.0f} MB, PSS "
            f"{r['tree_pss_mb']:.0f} MB"
        )
        parts = ", ".join(f"{role} {mb:.0f}" for role, _, mb in r.get("pss_at_peak_mb", ()))
        print(f"    PSS at the tree's peak [MB]: {parts}")
    return results


def _isolated(args, root, env, interval, python):
    """One measured run inside a helper process of its own (its RUSAGE_CHILDREN is fresh)."""
    cmd = [sys.executable, __file__, "--one", "--root", root, "--interval", str(interval)]
    cmd += ["--python", python, "--", *args]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True, env={**os.environ, **env})
    return json.loads(out.stdout.strip().splitlines()[-1])


def best(results, key):
    return min(r[key] for r in results)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--interval", type=float, default=0.01, help="sampling period [s]")
    ap.add_argument("--one", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--root", help=argparse.SUPPRESS)
    ap.add_argument("--python", default=sys.executable, help=argparse.SUPPRESS)
    ap.add_argument(
        "--shared-store",
        action="store_true",
        help="log every run into one store (tracking.uri), which the warm-up run creates:\n"
        "the measured runs go into an existing store and experiment, as every run after a\n"
        "project's first does; default: a new store per run",
    )
    ap.add_argument("args", nargs="*", help="arguments of python -m validate")
    a = ap.parse_args()
    if a.one:  # a helper: one run, its figures as JSON
        res = run_measured(a.args, cwd=a.root, interval=a.interval, python=a.python)
        print(json.dumps(res))
        return
    print(machine_line())
    with tempfile.TemporaryDirectory(prefix="vbisim-store-") as shared:
        args = list(a.args)
        if a.shared_store:
            args.append(f"tracking.uri=sqlite:///{Path(shared).resolve() / 'mlflow.db'}")
        res = measure(args, repeats=a.repeats, interval=a.interval, label=" ".join(a.args))
    print(machine_line())
    print(
        f"best: {best(res, 'wall_s'):.2f} s wall, {best(res, 'cpu_s'):.2f} s CPU; peak RSS "
        f"{max(r['max_process_rss_mb'] for r in res):.0f} MB (largest process), "
        f"{max(r['tree_rss_mb'] for r in res):.0f} MB (tree), "
        f"{max(r['tree_anon_mb'] for r in res):.0f} MB anon (tree), "
        f"{max(r['tree_pss_mb'] for r in res):.0f} MB PSS (tree)"
    )


if __name__ == "__main__":
    main()
