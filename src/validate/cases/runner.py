"""Parallel, resumable execution of a case's simulations.

Every simulation of a case is keyed by a hash of its resolved config (without the ``case``,
``tracking`` and ``hydra`` nodes, which do not change what is simulated) and of the code
version (:func:`code_version`: the package version and the source of ``vbisim`` and
``validate``). Its files are written into ``<cache>/<key>/`` through a temporary directory
that is renamed into place only when the simulation is complete, so an entry either exists
whole or not at all. A case started again after an interrupt (Ctrl-C, a kill, a power loss)
with the same config finds the entries that finished and runs only the rest; the reused
entries give bit-identical summaries, so the scorecard is the same as from an uninterrupted
run. The case's own ``sims/<key>`` folders link to the entries.

Executors (``case.executor``, :mod:`validate.cases.executors`): ``local`` worker
processes (``case.n_jobs``) or a Dask scheduler (``case.dask_address``).

Cache: ``case.cache_dir`` or ``<project root>/.vbisim_cache/sims``; ``case.resume: false``
recomputes everything (and overwrites the entries).
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import pickle
import shutil
import sys
import time
import weakref
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

from validate.cases import executors
from validate.cases.executors import (  # noqa: F401 - part of this module's interface
    available_cores,
    resolve_n_jobs,
    start_fork_server,
)

RECORD_FILE = "record.json"
RESULT_FILE = "result.pkl"
#: Config nodes that do not change what a simulation computes.
NOT_HASHED = ("case", "tracking", "hydra")


# ----------------------------------------------------------------------------- keys


@lru_cache(maxsize=1)
def code_version() -> str:
    """A hash of the package version and of every ``.py`` file of vbisim and validate."""
    import validate
    import vbisim

    digest = hashlib.sha256()
    try:
        from importlib.metadata import version

        digest.update(version("vbisim").encode())
    except Exception:  # noqa: BLE001 - an uninstalled source tree has no metadata
        digest.update(b"unversioned")
    for package in (vbisim, validate):
        root = Path(package.__file__).resolve().parent
        for path in sorted(root.rglob("*.py")):
            digest.update(path.relative_to(root).as_posix().encode())
            digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def _canonical(value: Any) -> Any:
    if isinstance(value, Mapping):
        return {str(k): _canonical(v) for k, v in sorted(value.items(), key=lambda kv: str(kv[0]))}
    if isinstance(value, list | tuple):
        return [_canonical(v) for v in value]
    if isinstance(value, float):
        return repr(value)  # exact, and NaN/inf survive
    return value


def simulation_hash(cfg: Mapping) -> str:
    """The content key of one simulation: its resolved config and the code version."""
    payload = {k: v for k, v in cfg.items() if k not in NOT_HASHED}
    text = json.dumps(_canonical(payload), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(f"{code_version()}\n{text}".encode()).hexdigest()[:24]


def case_key(cfg: Mapping) -> str:
    """The key of a case invocation: its config (without ``tracking`` and ``hydra``) and the
    code version. A parent run carries it, so that the same case started again after an
    interrupt reopens its parent (:mod:`validate.tracking_worker`)."""
    payload = {k: v for k, v in cfg.items() if k not in ("tracking", "hydra")}
    text = json.dumps(_canonical(payload), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(f"{code_version()}\n{text}".encode()).hexdigest()[:24]


def default_cache_dir() -> Path:
    """``<project root>/.vbisim_cache/sims`` (the project root as for the tracking store)."""
    from validate.tracking import project_root

    return project_root() / ".vbisim_cache" / "sims"


# --------------------------------------------------------------------------- records


@dataclass(frozen=True)
class ChannelIds:
    """The channel names of a result, without its histories."""

    wheel_ids: tuple[str, ...]
    response_ids: tuple[str, ...]
    dof_names: tuple[str, ...]


@dataclass
class RunRecord:
    """What one simulation produced, as a case uses it.

    The summary metrics are in memory; the full :class:`~vbisim.result.SimulationResult` is
    loaded on first use of :attr:`result` (kept only for cases with ``case.keep_results``).
    """

    run_dir: Path
    summary: dict
    seconds: float
    artifacts: list[Path]
    reused: bool = False
    #: run tags that depend on the models (bridge mode types, time-step advice), kept in
    #: ``record.json`` so that a reused simulation's child run needs no models built
    tags: dict = field(default_factory=dict)
    sim: Any = field(default=None, repr=False)
    _result: Any = field(default=None, repr=False)
    _ids: Any = field(default=None, repr=False)

    @property
    def models(self):
        """The simulation's models (:class:`validate.build.Models`), built on first use for a
        reused simulation (its config was built and checked when the entry was made)."""
        return getattr(self.sim, "models", None)

    @property
    def result(self):
        """The full result, loaded from ``result.pkl``. Only a weak reference is kept here:
        the result stays in memory while its user holds it (an item being scored, a figure)
        and is read again by the next one, so a case's scoring holds one long history at a
        time, not every one it has looked at (the crawl of ``+case=verify`` is 80 MB)."""
        result = self._result() if self._result is not None else None
        if result is None:
            path = self.run_dir / RESULT_FILE
            if not path.is_file():
                raise RuntimeError(
                    f"{self.run_dir}: the full result was not kept (case.keep_results: false); "
                    "this case's items and plots must use summary metrics"
                )
            with open(path, "rb") as handle:
                result = pickle.load(handle)
            self._result = weakref.ref(result)
            self._ids = ChannelIds(
                tuple(result.wheel_ids), tuple(result.response_ids), tuple(result.dof_names)
            )
        return result

    @property
    def channel_ids(self) -> ChannelIds:
        """The result's wheel, response-point and DOF names, kept once the result has been
        read (the result itself is not: :attr:`result`)."""
        if self._ids is None:
            self.result  # noqa: B018 - reads them
        return self._ids


def _summary_from_json(path: Path) -> dict:
    raw = json.loads(path.read_text())
    return {k: (float("nan") if v is None else v) for k, v in raw.items()}


def load_record(entry: Path) -> RunRecord | None:
    """The finished entry ``entry`` as a record, or None if it is absent or incomplete."""
    meta_path = entry / RECORD_FILE
    if not meta_path.is_file():
        return None
    try:
        meta = json.loads(meta_path.read_text())
        summary = _summary_from_json(entry / "summary.json")
    except (OSError, ValueError):
        return None
    artifacts = [entry / name for name in meta.get("artifacts", []) if (entry / name).exists()]
    seconds = float(meta.get("seconds", 0.0))
    return RunRecord(entry, summary, seconds, artifacts, reused=True, tags=meta.get("tags", {}))


# --------------------------------------------------------------------------- the work


def simulate_entry(cfg: Mapping, entry: str, keep_result: bool) -> dict:
    """Run one simulation into the cache entry ``entry`` (atomically); return its record.

    Runs in a worker process (or in the parent for ``n_jobs: 1``). The files are written into
    ``<entry>.tmp-<pid>`` and that folder is renamed to ``entry`` when complete.
    """
    from validate.run import simulate_config
    from validate.tracking_glue import case_tags

    target = Path(entry)
    tmp = target.with_name(f"{target.name}.tmp-{os.getpid()}")
    shutil.rmtree(tmp, ignore_errors=True)
    out = simulate_config(cfg, tmp, make_plots=False)
    if keep_result:
        with open(tmp / RESULT_FILE, "wb") as handle:
            pickle.dump(out.result, handle, protocol=pickle.HIGHEST_PROTOCOL)
    names = [p.relative_to(tmp).as_posix() for p in out.artifacts]
    meta = {
        "seconds": out.seconds,
        "artifacts": names,
        "code_version": code_version(),
        "tags": case_tags({}, models=out.models),  # the tags that come from the models
    }
    (tmp / RECORD_FILE).write_text(json.dumps(meta))
    if target.exists():  # an older entry (resume off) or a twin finished first
        shutil.rmtree(target, ignore_errors=True)
    try:
        tmp.replace(target)
    except OSError:
        shutil.rmtree(tmp, ignore_errors=True)
    return meta


def _fmt_seconds(s: float) -> str:
    if not math.isfinite(s):
        return "?"
    s = int(round(s))
    return f"{s // 60}m{s % 60:02d}s" if s >= 60 else f"{s}s"


class Progress:
    """One line per finished simulation, with elapsed time and an ETA from the fresh runs."""

    def __init__(self, total: int, reused: int, stream=sys.stderr):
        self.total, self.reused, self.stream = total, reused, stream
        self.done = reused
        self.fresh = 0
        self.t0 = time.perf_counter()

    def line(self, key: str, seconds: float) -> str:
        self.done += 1
        self.fresh += 1
        elapsed = time.perf_counter() - self.t0
        remaining = self.total - self.done
        eta = elapsed / self.fresh * remaining if self.fresh else math.inf
        reused = f", {self.reused} reused" if self.reused else ""
        return (
            f"[{self.done}/{self.total}] {key} done in {seconds:.2f} s "
            f"(elapsed {_fmt_seconds(elapsed)}, ETA {_fmt_seconds(eta)}{reused})"
        )

    def report(self, key: str, seconds: float) -> None:
        print(self.line(key, seconds), file=self.stream, flush=True)


@dataclass
class Plan:
    """Where each simulation's entry lives and which are already done."""

    entries: list[Path]
    records: list[RunRecord | None]

    @property
    def n_reused(self) -> int:
        return sum(r is not None for r in self.records)


def plan_entries(sims: Sequence, cache_dir: Path, resume: bool = True) -> Plan:
    entries, records = [], []
    for sim in sims:
        entry = cache_dir / simulation_hash(sim.cfg)
        entries.append(entry)
        records.append(load_record(entry) if resume else None)
    return Plan(entries, records)


def plan_case(sims: Sequence, case: Mapping | None = None) -> Plan:
    """:func:`plan_entries` in the cache a case config names (``case.cache_dir``,
    ``case.resume``): which simulations are already done."""
    case = case or {}
    cache_dir = case.get("cache_dir")
    cache = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    try:
        cache.mkdir(parents=True, exist_ok=True)
        writable = os.access(cache, os.W_OK | os.X_OK)
    except OSError as exc:
        writable, why = False, exc.strerror or str(exc)
    else:
        why = "not writable"
    if not writable:
        from validate.errors import ConfigError

        raise ConfigError(
            "case.cache_dir", str(cache), "a folder this process can create and write", why
        )
    return plan_entries(sims, cache, bool(case.get("resume", True)))


def _link(run_dir: Path, entry: Path) -> Path:
    """``run_dir`` -> ``entry`` as a symbolic link (a copy where links are not possible)."""
    run_dir.parent.mkdir(parents=True, exist_ok=True)
    if run_dir.is_symlink() or run_dir.is_file():
        run_dir.unlink()
    elif run_dir.is_dir():
        shutil.rmtree(run_dir)
    try:
        run_dir.symlink_to(entry.resolve(), target_is_directory=True)
    except OSError:
        shutil.copytree(entry, run_dir)
    return run_dir


def run_simulations(
    sims: Sequence,
    sims_dir: Path,
    on_done: Callable | None = None,
    n_jobs=None,
    resume: bool = True,
    cache_dir: Path | None = None,
    keep_results: bool = True,
    executor: str = "local",
    dask_address: str | None = None,
    stream=sys.stderr,
    plan: Plan | None = None,
) -> list[RunRecord]:
    """Run (or reuse) every simulation of ``sims``; return their records in plan order.

    ``on_done(sim, record)`` is called in the parent for each simulation as it finishes
    (reused ones first). Progress goes to ``stream``, one line per finished simulation.
    ``plan``: the :func:`plan_entries` of ``sims`` in ``cache_dir`` if the caller has it.
    """
    cache = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    cache.mkdir(parents=True, exist_ok=True)
    if plan is None:
        plan = plan_entries(sims, cache, resume)
    records: list[RunRecord | None] = list(plan.records)
    todo = [i for i, r in enumerate(records) if r is None]
    jobs = resolve_n_jobs(n_jobs)
    where = f"{min(jobs, len(todo))} worker(s)" if executor == "local" else f"dask {dask_address}"
    print(
        f"{len(sims)} simulations: {plan.n_reused} reused from {cache}, {len(todo)} to run "
        f"on {where}",
        file=stream,
        flush=True,
    )

    def finish(i: int, record: RunRecord) -> None:
        record.sim = sims[i]
        records[i] = record
        _link(Path(sims_dir) / sims[i].key, plan.entries[i])
        record.run_dir = Path(sims_dir) / sims[i].key
        record.artifacts = [
            record.run_dir / p.relative_to(plan.entries[i]) for p in record.artifacts
        ]
        if on_done is not None:
            on_done(sims[i], record)

    for i, record in enumerate(records):
        if record is not None:
            finish(i, record)

    progress = Progress(len(sims), plan.n_reused, stream)

    if not todo:
        return records
    # Identical simulations (the same content key) run once; the others reuse the entry.
    first: dict[Path, int] = {}
    twins: dict[int, list[int]] = {}
    for i in todo:
        if plan.entries[i] in first:
            twins.setdefault(first[plan.entries[i]], []).append(i)
        else:
            first[plan.entries[i]] = i
    todo = interleaved(
        list(first.values()), [sims[i].labels.get("variant") for i in first.values()]
    )

    def collect(i: int) -> None:
        """Record the finished entry of simulation ``i`` (and of its identical twins)."""
        for j in (i, *twins.get(i, ())):
            record = load_record(plan.entries[j])
            if record is None:
                raise RuntimeError(
                    f"simulation {sims[j].key}: its entry {plan.entries[j]} is incomplete"
                )
            record.reused = False
            finish(j, record)
            progress.report(sims[j].key, record.seconds)

    tasks = {i: (sims[i].cfg, str(plan.entries[i]), keep_results) for i in todo}
    if executor == "dask":
        executors.release_started()
        names = {i: f"vbisim-{plan.entries[i].name}" for i in todo}
        executors.run_dask(simulate_entry, tasks, names, dask_address, collect)
    elif executor != "local":
        raise ValueError(f"case.executor must be local or dask, got {executor!r}")
    elif jobs == 1 or len(todo) == 1:
        executors.release_started()  # the workers forked at the start are not needed
        for i, args in tasks.items():
            simulate_entry(*args)
            collect(i)
    else:
        executors.run_pool(simulate_entry, tasks, min(jobs, len(todo)), collect)
    return records


def interleaved(indices: Sequence[int], groups: Sequence) -> list[int]:
    """``indices`` in the order they run: the members of each group (a case's run variant:
    a truck, a road, a reading ...) spread evenly over the whole run, each group in its own
    order. The simulations of one variant cost alike and another's may cost twice as much, so
    every stretch of the run then holds its share of each: the ETA holds from the first lines
    on, and a case interrupted half way has done half of its work, whichever variants the
    plan lists last. The records keep the plan's order."""
    members: dict = {}
    for i, g in zip(indices, groups, strict=True):
        members.setdefault(g, []).append(i)
    placed = []
    for group in members.values():
        n = len(group)
        placed.extend(((k + 0.5) / n, i) for k, i in enumerate(group))
    return [i for _, i in sorted(placed, key=lambda p: p[0])]
