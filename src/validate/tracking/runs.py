"""Runs through ``MlflowClient``'s public API, each call naming its run id (no global active
run, so parallel jobs and nested runs cannot collide): :class:`Tracker`, a config as params,
finite metrics (the others listed in ``skipped_nonfinite_metrics``), runs of dead processes.
"""

from __future__ import annotations

import json
import math
import os
import socket
import sys
import time
from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any

from validate.config_tools import git_commit, to_plain
from validate.keys import MAX_KEY_LENGTH, mlflow_key

#: MLflow's limits: a param value, a tag value; entities per ``log_batch`` request.
MAX_PARAM_VALUE_LENGTH, MAX_TAG_VALUE_LENGTH = 6000, 8000
PARAMS_TAGS_PER_BATCH, METRICS_PER_BATCH = 100, 1000
RUN_STATUSES = ("FINISHED", "FAILED", "KILLED")
PARENT_TAG = "mlflow.parentRunId"
#: MLflow's run description (markdown, shown on the run page).
NOTE_TAG = "mlflow.note.content"
SKIPPED_METRICS_TAG = "skipped_nonfinite_metrics"
#: Tags naming the process that opened a run: a later invocation tells a run left RUNNING by
#: a process that died (SIGKILL, power loss) from one in progress.
HOST_TAG, PID_TAG, PID_START_TAG = "host", "pid", "pid_start"
KILLED_BY_TAG, ABANDONED = "killed_by", "abandoned: its process no longer exists"
_TRUNCATION_MARK = "...[truncated]"


def _truncate(text: str, limit: int) -> str:
    return text if len(text) <= limit else text[: limit - len(_TRUNCATION_MARK)] + _TRUNCATION_MARK


def _text(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, list | tuple):
        if any(isinstance(v, Mapping | list | tuple) for v in value):
            return json.dumps(value, default=str, separators=(", ", ": "))
        return ", ".join(_text(v) for v in value) if value else "[]"
    return str(value)


def flatten(cfg: Mapping) -> dict[str, str]:
    """A config as MLflow params: dotted keys (:func:`mlflow_key`) to text: lists of scalars
    joined with ", ", nested lists as JSON, ``[]``/``{}``/``null``/``true``; cut to MLflow's
    6000 characters with a ``...[truncated]`` mark; a top-level ``hydra`` left out;
    idempotent."""
    out: dict[str, str] = {}

    def walk(node: Any, prefix: str) -> None:
        if isinstance(node, Mapping):
            if not node and prefix:
                put(prefix, "{}")
            for key, value in node.items():
                if prefix or key != "hydra":
                    walk(value, f"{prefix}.{key}" if prefix else str(key))
        else:
            put(prefix, _text(node))

    def put(key: str, text: str) -> None:
        key = unique = mlflow_key(key)
        n = 1
        while unique in out:
            n += 1
            unique = f"{key[: MAX_KEY_LENGTH - 8]}_{n}"
        out[unique] = _truncate(text, MAX_PARAM_VALUE_LENGTH)

    walk(to_plain(cfg, drop=()), "")
    return out


def split_metrics(metrics: Mapping) -> tuple[dict[str, float], dict[str, str]]:
    """Flat metric keys (nested mappings give dotted keys) to finite values, and the
    non-finite ones as text; a value that is not a number raises TypeError."""
    finite: dict[str, float] = {}
    skipped: dict[str, str] = {}

    def walk(node: Mapping, prefix: str) -> None:
        for key, value in node.items():
            name = f"{prefix}.{key}" if prefix else str(key)
            if isinstance(value, Mapping):
                walk(value, name)
                continue
            try:
                number = float(value)
            except (TypeError, ValueError):
                raise TypeError(f"metric {name!r} is not a number: {value!r}") from None
            if math.isfinite(number):
                finite[mlflow_key(name)] = number
            else:
                skipped[mlflow_key(name)] = str(number)

    walk(to_plain(metrics, drop=()) or {}, "")
    return finite, skipped


def status_for(exc: BaseException) -> str:
    """The status an exception ends a run with: KILLED for an interrupt, else FAILED
    (FINISHED for a clean ``SystemExit``)."""
    if isinstance(exc, KeyboardInterrupt):
        return "KILLED"
    if isinstance(exc, SystemExit) and exc.code in (0, None):
        return "FINISHED"
    return "FAILED"


def process_tags() -> dict[str, str]:
    """``host``, ``pid`` and ``pid_start`` (the process's creation time, from psutil) of this
    process, as run tags."""
    import psutil

    me = psutil.Process()
    return {
        HOST_TAG: socket.gethostname(),
        PID_TAG: str(me.pid),
        PID_START_TAG: repr(me.create_time()),
    }


def process_alive(pid: str | None, start: str | None = None) -> bool:
    """Whether process ``pid`` of this host still runs and, with ``start`` (its
    :data:`PID_START_TAG`), is the same process, not a later one with its id. Unknown: True."""
    import psutil

    try:
        process = psutil.Process(int(str(pid)))
        alive = process.status() != psutil.STATUS_ZOMBIE
        return alive and (start is None or abs(float(start) - process.create_time()) < 0.01)
    except psutil.NoSuchProcess:
        return False
    except (TypeError, ValueError, psutil.Error):
        return True


def _chunks(items: list, size: int) -> Iterator[list]:
    for start in range(0, len(items), size):
        yield items[start : start + size]


class Tracker:
    """Runs of one experiment, through ``client`` (an ``MlflowClient``)."""

    def __init__(self, client, experiment_id: str):
        self.client, self.experiment_id = client, experiment_id
        self._skipped: dict[str, dict[str, str]] = {}

    def start_run(
        self,
        name: str,
        parent_id: str | None = None,
        tags: Mapping[str, Any] | None = None,
        params: Mapping | None = None,
    ) -> str:
        """A new run (a child of ``parent_id`` if given) with its tags, the process tags and
        ``git_commit``, and ``params`` flattened; its id."""
        texts = {"git_commit": git_commit(), **process_tags(), **self._tags(tags)}
        if parent_id:
            texts[PARENT_TAG] = parent_id
        run_id = self.client.create_run(self.experiment_id, tags=texts, run_name=name).info.run_id
        if params:
            self.log(run_id, params=params)
        return run_id

    def log(
        self,
        run_id: str,
        metrics: Mapping | None = None,
        params: Mapping | None = None,
        tags: Mapping[str, Any] | None = None,
    ) -> None:
        """Metrics (finite ones; the others in the skipped tag), params (flattened) and tags
        in the fewest ``log_batch`` requests MLflow accepts."""
        from mlflow.entities import Metric, Param, RunTag

        finite, skipped = split_metrics(metrics or {})
        tags = self._tags(tags)
        if skipped:
            seen = self._skipped.setdefault(run_id, {})
            seen.update(skipped)
            tags[SKIPPED_METRICS_TAG] = ", ".join(f"{k}={v}" for k, v in sorted(seen.items()))
        stamp = int(time.time() * 1000)
        numbers = [Metric(k, v, stamp, 0) for k, v in finite.items()]
        small = [Param(k, v) for k, v in flatten(params or {}).items()]
        small += [RunTag(k, v) for k, v in tags.items()]
        while small or numbers:
            part, small = small[:PARAMS_TAGS_PER_BATCH], small[PARAMS_TAGS_PER_BATCH:]
            room = METRICS_PER_BATCH - len(part)
            take, numbers = numbers[:room], numbers[room:]
            self.client.log_batch(
                run_id,
                metrics=take,
                params=[x for x in part if isinstance(x, Param)],
                tags=[x for x in part if isinstance(x, RunTag)],
            )

    def log_files(self, run_id: str, paths: Sequence[Path], base_dir: Path | None = None) -> None:
        """Upload files and folders; a path inside ``base_dir`` keeps its place relative to
        it (``<base_dir>/plots/a.png`` -> ``plots/a.png``), others land at the root."""
        base = os.path.abspath(base_dir) if base_dir is not None else None
        for path in map(Path, paths):
            rel = None
            if base is not None and os.path.abspath(path).startswith(base + os.sep):
                rel = Path(os.path.relpath(os.path.abspath(path), base))
            if path.is_dir():
                target = rel.as_posix() if rel is not None else path.name
                self.client.log_artifacts(run_id, str(path), artifact_path=target)
            else:
                folder = rel.parent.as_posix() if rel is not None else "."
                self.client.log_artifact(
                    run_id, str(path), artifact_path=None if folder == "." else folder
                )

    def end(self, run_id: str, status: str = "FINISHED") -> None:
        if status not in RUN_STATUSES:
            raise ValueError(f"status must be one of {RUN_STATUSES}, got {status!r}")
        self.client.set_terminated(run_id, status)

    def search(self, filter_string: str, all_experiments: bool = False) -> list:
        """Every run matching ``filter_string`` (all pages), oldest first."""
        from mlflow.entities import ViewType

        ids = [self.experiment_id]
        if all_experiments:
            ids = [e.experiment_id for e in self.client.search_experiments()]
        runs: list = []
        for chunk in _chunks(ids, 100):
            token = None
            while True:
                page = self.client.search_runs(
                    chunk,
                    filter_string=filter_string,
                    run_view_type=ViewType.ACTIVE_ONLY,
                    max_results=1000,
                    order_by=["attributes.start_time ASC"],
                    page_token=token,
                )
                runs.extend(page)
                token = page.token
                if not token:
                    break
        return runs

    def children(self, parent_id: str) -> list:
        return self.search(f"tags.`{PARENT_TAG}` = '{parent_id}'")

    def close_abandoned_runs(self, announce: bool = True) -> int:
        """End KILLED every RUNNING run, in any experiment, that a process of this host opened
        and that process no longer exists; one line on stderr if any; how many."""
        host = socket.gethostname()
        found = self.search(
            f"attributes.status = 'RUNNING' and tags.{HOST_TAG} = '{host}'", all_experiments=True
        )
        closed: dict[str, int] = {}
        for run in found:
            tags = run.data.tags
            if process_alive(tags.get(PID_TAG), tags.get(PID_START_TAG)):
                continue
            # read again now that its process is known dead: it may have ended the run between
            # the search and the check, and can write nothing more after it
            if self.client.get_run(run.info.run_id).info.status != "RUNNING":
                continue
            self.client.set_terminated(run.info.run_id, "KILLED")
            self.client.set_tag(run.info.run_id, KILLED_BY_TAG, ABANDONED)
            closed[tags.get(PID_TAG, "?")] = closed.get(tags.get(PID_TAG, "?"), 0) + 1
        if closed and announce:
            print(
                f"note: marked {sum(closed.values())} run(s) KILLED that were left RUNNING by "
                f"process(es) {', '.join(sorted(closed))} on {host}, which no longer exist",
                file=sys.stderr,
                flush=True,
            )
        return sum(closed.values())

    @staticmethod
    def _tags(tags: Mapping[str, Any] | None) -> dict[str, str]:
        out = {}
        for key, value in (tags or {}).items():
            if value is not None:
                name = key if key.startswith("mlflow.") else mlflow_key(key)
                out[name] = _truncate(_text(value), MAX_TAG_VALUE_LENGTH)
        return out
