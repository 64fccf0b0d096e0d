"""Hydra callbacks: one MLflow parent run per multirun sweep, and the input checks
(:class:`validate.preflight.PreflightCallback`, re-exported here, where ``conf/config.yaml``
names it).

The launching process opens the sweep's parent run and writes its id to
``<sweep dir>/.mlflow_parent_run_id``, where each job finds it to log its simulation as a child.
The parent ends FINISHED when every job completed and every child FINISHED, else FAILED (tag
``error``: the first failed job's). Hydra skips ``on_multirun_end`` when a job raises or the
sweep is interrupted, so the parent, and any child a dead job left RUNNING, is also closed at
interpreter exit: FAILED, or KILLED after SIGINT/SIGTERM.
"""

from __future__ import annotations

import atexit
import contextlib
import csv
import io
import json
import math
import os
import signal
import statistics
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from filelock import FileLock
from hydra.core.utils import JobReturn, JobStatus
from hydra.experimental.callback import Callback
from omegaconf import DictConfig, OmegaConf

from validate import tracking
from validate.preflight import PreflightCallback as PreflightCallback
from validate.preflight import _task_overrides, count_jobs

SWEEP_FILE = ".mlflow_sweep.json"
JOBS_DIR = ".sweep_jobs"
SUMMARY_FILE = "sweep_summary.csv"
#: Metric families summarised over a sweep (the metric keys of docs/architecture.md).
DEFAULT_SUMMARY_PREFIXES = ("rms_kN.", "static_kN.", "dif.", "domfreq_hz.", "score.")
COMPLETED = JobStatus.COMPLETED.name


def _write_atomic(path: Path, text: str) -> None:
    scratch = path.with_name(f"{path.name}.{os.getpid()}.tmp")
    scratch.write_text(text)
    os.replace(scratch, path)


def _read_json(path: Path) -> dict:
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return {}


def _job_error(job_return: JobReturn) -> BaseException | None:
    """The exception a failed job raised (the public ``JobReturn.return_value`` re-raises it;
    its "Error executing job" line is muted, Hydra prints it itself when it re-raises)."""
    try:
        with contextlib.redirect_stderr(io.StringIO()):
            job_return.return_value  # noqa: B018 - the property raises the job's exception
    except Exception as exc:  # noqa: BLE001 - any job error is recorded, none is raised here
        return exc
    return None


def _outcome_tags(
    status: str, records: list[dict], total: int | None, finished: int, interrupted: bool
) -> dict:
    """The sweep parent's closing description and, when it ends FAILED, the first job's
    error (tag ``error``)."""
    failed = [r for r in records if r.get("status") != COMPLETED]
    expected = total if total is not None else len(records)
    lines = [
        f"**Sweep {status}**: {len(records) - len(failed)} of {expected} jobs completed, "
        f"{len(failed)} failed; {finished} child runs FINISHED."
    ]
    tags: dict[str, str] = {}
    first = next((r for r in failed if r.get("error")), None)
    if interrupted:
        lines.append("Interrupted (SIGINT or SIGTERM).")
    elif status == "FAILED" and first is not None:
        job = " ".join(first.get("overrides") or []) or f"job {first.get('num')}"
        tags[tracking.ERROR_TAG] = f"{first['error']} (job {job})"
        lines.append(f"First failure, job `{job}`: `{first['error']}`.")
    elif status == "FAILED" and len(records) < expected:
        lines.append(f"{expected - len(records)} job(s) never reported: the sweep stopped early.")
    tags[tracking.NOTE_TAG] = "\n\n".join(lines)
    return tags


class MlflowSweepCallback(Callback):
    """One MLflow parent run per Hydra multirun sweep, plus one progress line per job.

    Parameters
    ----------
    summary_prefixes : sequence of str
        Metric key prefixes summarised in ``sweep_summary.csv`` and aggregated on the parent
        (``mean.<key>``, ``min.<key>``, ``max.<key>``).
    progress : bool
        Print ``[k/N] <overrides> done in <t> s`` to stderr when each job ends.
    """

    def __init__(
        self, summary_prefixes: Sequence[str] = DEFAULT_SUMMARY_PREFIXES, progress: bool = True
    ):
        self.summary_prefixes = tuple(summary_prefixes)
        self.progress = bool(progress)
        self._reset()

    def _reset(self) -> None:
        self._sweep: dict[str, Any] | None = None
        self._interrupted = False
        self._finalised = False
        self._previous_handlers: dict[int, Any] = {}
        self._job_started: float | None = None

    # The instance travels to joblib's worker processes with Hydra's context: send only the
    # settings, never the launching process's run state.
    def __getstate__(self) -> dict:
        return {"summary_prefixes": self.summary_prefixes, "progress": self.progress}

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        self._reset()

    def on_multirun_start(self, config: DictConfig, **kwargs: Any) -> None:
        self._reset()
        sweep_dir = Path(str(config.hydra.sweep.dir)).resolve()
        jobs_dir = sweep_dir / JOBS_DIR
        jobs_dir.mkdir(parents=True, exist_ok=True)
        for stale in [sweep_dir / tracking.PARENT_ID_FILE, *jobs_dir.glob("*")]:
            stale.unlink(missing_ok=True)
        sweep: dict[str, Any] = {"total_jobs": count_jobs(config), "parent_run_id": None}
        _write_atomic(sweep_dir / SWEEP_FILE, json.dumps(sweep))
        if not OmegaConf.select(config, "tracking.enabled", default=False):
            return

        store = tracking.resolve_store(OmegaConf.select(config, "tracking.uri"))
        experiment = tracking.experiment_name(config)
        case = OmegaConf.select(config, "case")
        overrides = " ".join(_task_overrides(config))
        launcher = str(OmegaConf.select(config, "hydra.launcher._target_") or "").rsplit(".")[-1]
        jobs = f"{sweep['total_jobs']} jobs" if sweep["total_jobs"] is not None else "its jobs"
        tags = {
            **tracking.case_tags({"case": OmegaConf.to_container(case)} if case else {}),
            "sweep_dir": str(sweep_dir),
            "sweep_overrides": overrides,
            "launcher": launcher,
            tracking.NOTE_TAG: f"**Multirun sweep** ({launcher or 'basic'} launcher), {jobs}: "
            f"`{overrides or '(no overrides)'}`. One child run per job; "
            "`sweep_summary.csv` lists them.",
        }
        run_name = f"sweep {overrides}" if overrides else f"sweep {sweep_dir.name}"
        client, experiment_id = tracking.open_experiment(store, experiment)
        tracker = tracking.Tracker(client, experiment_id)
        tracker.close_abandoned_runs()
        parent_id = tracker.start_run(run_name[:200], tags=tags)
        sweep.update(
            parent_run_id=parent_id, tracking_uri=store.tracking_uri, experiment=experiment
        )
        self._sweep = {**sweep, "sweep_dir": sweep_dir, "tracker": tracker}
        # The close-at-exit guard is armed before the id is published, so a sweep that dies
        # from here on cannot leave the parent RUNNING.
        atexit.register(self._close_at_exit)
        for signum in (signal.SIGINT, signal.SIGTERM):  # an ignored signal stays ignored
            previous = signal.getsignal(signum)
            if previous != signal.SIG_IGN:
                with contextlib.suppress(ValueError, OSError):  # not the main thread
                    signal.signal(signum, self._on_signal)
                    self._previous_handlers[signum] = previous
        _write_atomic(sweep_dir / SWEEP_FILE, json.dumps(sweep))
        _write_atomic(sweep_dir / tracking.PARENT_ID_FILE, parent_id + "\n")

    def on_multirun_end(self, config: DictConfig, **kwargs: Any) -> None:
        self._finalise(sweep_completed=True)

    def on_job_start(self, config: DictConfig, **kwargs: Any) -> None:
        self._job_started = time.perf_counter()

    def on_job_end(self, config: DictConfig, job_return: JobReturn, **kwargs: Any) -> None:
        from hydra.types import RunMode

        if OmegaConf.select(config, "hydra.mode") != RunMode.MULTIRUN:
            return
        seconds = time.perf_counter() - self._job_started if self._job_started else math.nan
        jobs_dir = Path(str(config.hydra.sweep.dir)).resolve() / JOBS_DIR
        num = OmegaConf.select(config, "hydra.job.num", default=0)
        failed = job_return.status != JobStatus.COMPLETED
        error = _job_error(job_return) if failed else None
        record = {
            "num": num,
            "overrides": list(job_return.overrides or []),
            "status": job_return.status.name,
            "seconds": seconds,
            "error": f"{type(error).__name__}: {error}" if error is not None else None,
        }
        jobs_dir.mkdir(parents=True, exist_ok=True)
        with FileLock(jobs_dir / ".lock"):
            _write_atomic(jobs_dir / f"{num:06d}.json", json.dumps(record))
            done = len(list(jobs_dir.glob("*.json")))
        if self.progress:
            total = _read_json(jobs_dir.parent / SWEEP_FILE).get("total_jobs") or "?"
            outcome = f"FAILED ({record['error']})" if failed else "done"
            line = " ".join(record["overrides"]) or f"job {num}"
            minutes, rest = divmod(seconds, 60)
            took = f"{seconds:.1f} s" if seconds < 60 else f"{int(minutes)} min {rest:.0f} s"
            print(f"[{done}/{total}] {line} {outcome} in {took}", file=sys.stderr, flush=True)

    def _on_signal(self, signum: int, frame: Any) -> None:
        self._interrupted = True
        previous = self._previous_handlers.get(signum)
        if callable(previous):
            previous(signum, frame)
        elif signum == signal.SIGINT:
            raise KeyboardInterrupt
        else:  # SIGTERM with the default action: exit, running the close-at-exit guard
            raise SystemExit(128 + signum)

    def _close_at_exit(self) -> None:
        try:
            self._finalise(sweep_completed=False)
        except Exception as exc:  # noqa: BLE001 - nothing can be raised at interpreter exit
            print(f"warning: could not close the sweep's MLflow run: {exc}", file=sys.stderr)

    def _finalise(self, sweep_completed: bool) -> None:
        """End the parent run (and any child left RUNNING) and log the sweep summary."""
        if self._sweep is None or self._finalised:
            return
        self._finalised = True
        atexit.unregister(self._close_at_exit)
        for signum, previous in self._previous_handlers.items():
            with contextlib.suppress(ValueError, OSError, TypeError):
                signal.signal(signum, previous)
        self._previous_handlers = {}
        sweep, sweep_dir = self._sweep, self._sweep["sweep_dir"]
        parent_id, tracker = sweep["parent_run_id"], sweep["tracker"]
        if tracker.client.get_run(parent_id).info.status != "RUNNING":
            return
        abandoned = "KILLED" if self._interrupted else "FAILED"
        for child in tracker.children(parent_id):
            if child.info.status == "RUNNING":
                tracker.client.set_terminated(child.info.run_id, abandoned)
        children = tracker.children(parent_id)
        records = [_read_json(p) for p in sorted((sweep_dir / JOBS_DIR).glob("*.json"))]
        records = sorted((r for r in records if r), key=lambda r: r.get("num", 0))
        jobs_failed = sum(r.get("status") != COMPLETED for r in records)
        total = sweep.get("total_jobs")
        finished = [c for c in children if c.info.status == "FINISHED"]
        all_done = (
            sweep_completed
            and not self._interrupted
            and jobs_failed == 0
            and (total is None or len(records) == total)
            and len(finished) == len(children)
        )
        status = "FINISHED" if all_done else abandoned
        metrics = {
            **self._aggregate(finished),
            "sweep.jobs_total": float(total if total is not None else len(records)),
            "sweep.jobs_completed": float(len(records) - jobs_failed),
            "sweep.jobs_failed": float(jobs_failed),
            "sweep.children_finished": float(len(finished)),
        }
        artifacts = [self._write_summary(sweep_dir, children)]
        if (sweep_dir / "multirun.yaml").is_file():
            artifacts.append(sweep_dir / "multirun.yaml")
        tags = _outcome_tags(status, records, total, len(finished), self._interrupted)
        tracker.log(parent_id, metrics=metrics, tags=tags)
        tracker.log_files(parent_id, artifacts)
        tracker.end(parent_id, status)

    def _aggregate(self, runs: list) -> dict[str, float]:
        values: dict[str, list[float]] = {}
        for run in runs:
            for key, value in run.data.metrics.items():
                if key.startswith(self.summary_prefixes):
                    values.setdefault(key, []).append(value)
        stats = (("mean", statistics.fmean), ("min", min), ("max", max))
        return {f"{name}.{key}": f(series) for key, series in values.items() for name, f in stats}

    def _write_summary(self, sweep_dir: Path, children: list) -> Path:
        """``sweep_summary.csv``: per child its name, id, status, varying params, key metrics."""
        param_keys = sorted({k for c in children for k in c.data.params})
        varying = [k for k in param_keys if len({c.data.params.get(k) for c in children}) > 1]
        prefixes = self.summary_prefixes
        metric_keys = sorted(
            {k for c in children for k in c.data.metrics if k.startswith(prefixes)}
        )
        path = sweep_dir / SUMMARY_FILE
        with open(path, "w", newline="") as handle:
            writer = csv.writer(handle)
            writer.writerow(["run_name", "run_id", "status", *varying, *metric_keys])
            for child in children:
                writer.writerow(
                    [child.info.run_name, child.info.run_id, child.info.status]
                    + [child.data.params.get(k, "") for k in varying]
                    + [child.data.metrics.get(k, "") for k in metric_keys]
                )
        return path
