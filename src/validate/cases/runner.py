"""Parallel, resumable execution of a case's simulations through the simulation cache.

Each simulation's files live in its cache entry (:mod:`validate.cases.cache`), keyed by its
resolved config and the solution code; the case's ``sims/<key>`` folders link to the entries.
A case started again after an interrupt (Ctrl-C, a kill, a power loss) with the same config
reuses the entries that verify and runs only the rest, so its scorecard is the one an
uninterrupted run gives. An entry that does not verify is named in one warning line and
computed again.

Where the simulations run (``case.executor``, :mod:`validate.cases.executors`): ``local``
worker processes (``case.n_jobs``) or a Dask scheduler (``case.dask_address``). Cache:
``case.cache_dir`` or ``<project root>/.vbisim_cache/sims``; ``case.resume: false``
recomputes everything.
"""

from __future__ import annotations

import math
import os
import shutil
import sys
import time
import weakref
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from validate.cases import executors
from validate.cases.cache import (  # noqa: F401 - part of this module's interface
    RESULT_FILES,
    InvalidEntry,
    case_key,
    code_hash,
    compute_entry,
    read_entry,
    simulation_hash,
)
from validate.cases.executors import available_cores, resolve_n_jobs  # noqa: F401
from validate.errors import ConfigError


def default_cache_dir() -> Path:
    """``<project root>/.vbisim_cache/sims`` (the project root as for the tracking store)."""
    from validate.tracking import project_root

    return project_root() / ".vbisim_cache" / "sims"


@dataclass(frozen=True)
class ChannelIds:
    """The channel names of a result, without its histories."""

    wheel_ids: tuple[str, ...]
    response_ids: tuple[str, ...]
    dof_names: tuple[str, ...]


@dataclass
class RunRecord:
    """What one simulation produced, as a case uses it: the summary metrics in memory, the
    full :class:`~vbisim.result.SimulationResult` read from the entry on use of
    :attr:`result` (``case.keep_results``)."""

    run_dir: Path
    summary: dict
    seconds: float
    artifacts: list[Path]
    reused: bool = False
    #: run tags that come from the models (bridge mode types, time-step advice)
    tags: dict = field(default_factory=dict)
    key: str = ""
    sim: Any = field(default=None, repr=False)
    _result: Any = field(default=None, repr=False)
    _ids: Any = field(default=None, repr=False)

    @property
    def models(self):
        """The simulation's models (:class:`validate.build.Models`), built on first use."""
        return getattr(self.sim, "models", None)

    @property
    def result(self):
        """The full result, read from the entry's Parquet and JSON files. Only a weak
        reference is kept: the case's scoring holds one long history at a time."""
        from validate.outputs import load_result

        result = self._result() if self._result is not None else None
        if result is None:
            if not (self.run_dir / RESULT_FILES[0]).is_file():
                raise RuntimeError(
                    f"{self.run_dir}: the full result was not kept (case.keep_results: false); "
                    "this case's items and plots must use summary metrics"
                )
            result = load_result(self.run_dir)
            self._result = weakref.ref(result)
            self._ids = ChannelIds(
                tuple(result.wheel_ids), tuple(result.response_ids), tuple(result.dof_names)
            )
        return result

    @property
    def channel_ids(self) -> ChannelIds:
        """The result's wheel, response-point and DOF names."""
        if self._ids is None:
            self.result  # noqa: B018 - reads them
        return self._ids


def _record(entry: Path, data: dict, reused: bool, key: str) -> RunRecord:
    artifacts = [entry / name for name in data.get("artifacts", []) if (entry / name).exists()]
    return RunRecord(
        entry, data["summary"], float(data.get("seconds", 0.0)), artifacts, reused,
        data.get("tags", {}), key,
    )  # fmt: skip


@dataclass
class Plan:
    """Where each simulation's entry lives, its key, and which are done."""

    entries: list[Path]
    keys: list[str]
    records: list[RunRecord | None]

    @property
    def n_reused(self) -> int:
        return sum(r is not None for r in self.records)


def plan_entries(
    sims: Sequence, cache_dir: Path, resume: bool = True, keep_results: bool = False, stream=None
) -> Plan:
    """Each simulation's entry, and the record of those that verify (``resume``); an entry
    that does not is named in one warning line on ``stream`` and planned to run again."""
    stream = stream or sys.stderr
    entries, keys, records = [], [], []
    for sim in sims:
        key = simulation_hash(sim.cfg)
        entry = cache_dir / key
        record = None
        if resume:
            try:
                data = read_entry(entry, key, keep_results)
            except InvalidEntry as why:
                print(f"warning: cache entry {entry} is not used ({why}); computing it again",
                      file=stream, flush=True)  # fmt: skip
            else:
                record = _record(entry, data, True, key) if data is not None else None
        entries.append(entry)
        keys.append(key)
        records.append(record)
    return Plan(entries, keys, records)


def plan_case(sims: Sequence, case: Mapping | None = None) -> Plan:
    """:func:`plan_entries` in the cache a case config names (``case.cache_dir``,
    ``case.resume``, ``case.keep_results``); refused if that folder cannot be written."""
    case = case or {}
    cache = Path(case["cache_dir"]) if case.get("cache_dir") is not None else default_cache_dir()
    why = "not writable"
    try:
        cache.mkdir(parents=True, exist_ok=True)
        writable = os.access(cache, os.W_OK | os.X_OK)
    except OSError as exc:
        writable, why = False, exc.strerror or str(exc)
    if not writable:
        raise ConfigError(
            "case.cache_dir", str(cache), "a folder this process can create and write", why
        )
    return plan_entries(
        sims, cache, bool(case.get("resume", True)), bool(case.get("keep_results", True))
    )


def _fmt_seconds(s: float) -> str:
    if not math.isfinite(s):
        return "?"
    s = int(round(s))
    return f"{s // 60}m{s % 60:02d}s" if s >= 60 else f"{s}s"


class Progress:
    """One line per finished simulation, with elapsed time and an ETA from the fresh runs."""

    def __init__(self, total: int, reused: int, stream=sys.stderr):
        self.total, self.reused, self.stream = total, reused, stream
        self.done, self.fresh = reused, 0
        self.t0 = time.perf_counter()

    def line(self, key: str, seconds: float) -> str:
        self.done += 1
        self.fresh += 1
        elapsed = time.perf_counter() - self.t0
        eta = elapsed / self.fresh * (self.total - self.done)
        reused = f", {self.reused} reused" if self.reused else ""
        return (
            f"[{self.done}/{self.total}] {key} done in {seconds:.2f} s "
            f"(elapsed {_fmt_seconds(elapsed)}, ETA {_fmt_seconds(eta)}{reused})"
        )

    def report(self, key: str, seconds: float) -> None:
        print(self.line(key, seconds), file=self.stream, flush=True)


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
    stream=None,
    plan: Plan | None = None,
) -> list[RunRecord]:
    """Run (or reuse) every simulation of ``sims``; their records in plan order.

    ``on_done(sim, record)`` is called here for each simulation as it finishes (reused ones
    first); one progress line per finished simulation goes to ``stream``. ``plan``: the
    :func:`plan_entries` of ``sims`` if the caller has it.
    """
    stream = stream or sys.stderr
    cache = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    cache.mkdir(parents=True, exist_ok=True)
    if plan is None:
        plan = plan_entries(sims, cache, resume, keep_results, stream)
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
        run_dir = _link(Path(sims_dir) / sims[i].key, plan.entries[i])
        record.artifacts = [run_dir / p.relative_to(plan.entries[i]) for p in record.artifacts]
        record.run_dir, record.sim = run_dir, sims[i]
        records[i] = record
        if on_done is not None:
            on_done(sims[i], record)

    for i, record in enumerate(records):
        if record is not None:
            finish(i, record)
    if not todo:
        return records
    progress = Progress(len(sims), plan.n_reused, stream)
    # identical simulations (one content key) run once; the others reuse the entry
    first: dict[Path, int] = {}
    twins: dict[int, list[int]] = {}
    for i in todo:
        if plan.entries[i] in first:
            twins.setdefault(first[plan.entries[i]], []).append(i)
        else:
            first[plan.entries[i]] = i
    order = interleaved(
        list(first.values()), [sims[i].labels.get("variant") for i in first.values()]
    )

    def collect(i: int, computed: bool) -> None:
        """Record the finished entry of simulation ``i`` (and of its identical twins)."""
        data = read_entry(plan.entries[i], plan.keys[i], keep_results)  # twins share it
        if data is None:
            raise RuntimeError(f"simulation {sims[i].key}: no entry at {plan.entries[i]}")
        for j in (i, *twins.get(i, ())):
            finish(j, _record(plan.entries[j], data, not computed, plan.keys[j]))
            progress.report(sims[j].key, float(data.get("seconds", 0.0)))

    tasks = {
        i: (sims[i].cfg, str(plan.entries[i]), plan.keys[i], keep_results, not resume)
        for i in order
    }
    if executor == "dask":
        names = {i: f"vbisim-{plan.keys[i]}" for i in order}
        executors.run_dask(compute_entry, tasks, names, dask_address, collect)
    elif executor != "local":
        raise ValueError(f"case.executor must be local or dask, got {executor!r}")
    elif jobs == 1 or len(order) == 1:
        for i, args in tasks.items():
            collect(i, compute_entry(*args))
    else:
        executors.run_pool(compute_entry, tasks, min(jobs, len(order)), collect)
    return records


def interleaved(indices: Sequence[int], groups: Sequence) -> list[int]:
    """``indices`` in the order they run: the members of each group (a case's run variant:
    a truck, a road, a reading ...) spread evenly over the whole run, each group in its own
    order, so every stretch of the run holds its share of each (the ETA holds from the first
    lines on, and a case interrupted half way has done half of each variant)."""
    members: dict = {}
    for i, g in zip(indices, groups, strict=True):
        members.setdefault(g, []).append(i)
    placed = []
    for group in members.values():
        placed.extend(((k + 0.5) / len(group), i) for k, i in enumerate(group))
    return [i for _, i in sorted(placed, key=lambda p: p[0])]
