"""Complete child runs of a :class:`validate.tracking_runs.Tracker`, several at a time.

:class:`ChildRuns` holds :meth:`~ChildRuns.log_child` and :meth:`~ChildRuns.log_children`:
in a SQL store the children are written straight into its tables, up to
:data:`validate.tracking_sql.MAX_BATCH` per transaction (:mod:`validate.tracking_sql`);
everywhere else, and for any child that path cannot write, through the client API
(``Tracker._log_child_api``). What MLflow's client reads back is the same either way: a
child's content is built here with the helpers the client API path sends with (flattened
params, the finite metrics and the ``skipped_nonfinite_metrics`` tag, the artifact targets).
"""

from __future__ import annotations

import math
import os
import shutil
import warnings
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from validate.tracking_flatten import _flat_numbers, flatten

#: Environment switch: "0" logs child runs through the client API even into a SQL store.
FAST_ENV = "VBISIM_TRACKING_FAST"
SKIPPED_METRICS_TAG = "skipped_nonfinite_metrics"


def _split_metrics(metrics: Mapping) -> tuple[dict[str, float], dict[str, str]]:
    """Flat metric keys to finite values, and the non-finite ones as text; a value that is
    not a number raises TypeError."""
    finite, skipped = {}, {}
    for key, value in _flat_numbers(metrics).items():
        try:
            number = float(value)
        except (TypeError, ValueError):
            raise TypeError(f"metric {key!r} is not a number: {value!r}") from None
        if math.isfinite(number):
            finite[key] = number
        else:
            skipped[key] = str(number)
    return finite, skipped


def _skipped_text(skipped: Mapping[str, str]) -> str:
    """The ``skipped_nonfinite_metrics`` tag: ``key=value`` pairs in key order."""
    return ", ".join(f"{k}={v}" for k, v in sorted(skipped.items()))


def _artifact_targets(
    paths: Sequence[Path], base_dir: Path | None = None
) -> list[tuple[Path, str | None, bool]]:
    """``(path, artifact_path, is_dir)`` for each artifact, as ``log_artifact(s)`` take them
    (:meth:`Tracker.log_artifacts`); a missing path raises FileNotFoundError."""
    base = Path(base_dir).resolve() if base_dir is not None else None
    out = []
    for raw in paths:
        path = Path(raw).resolve()
        if not path.exists():
            raise FileNotFoundError(f"artifact {path} does not exist")
        is_dir = path.is_dir()
        if base is not None and path != base and path.is_relative_to(base):
            relative = path.relative_to(base)
            if is_dir:
                target = relative.as_posix()
            else:
                target = None if relative.parent == Path(".") else relative.parent.as_posix()
        else:
            target = path.name if is_dir else None
        out.append((path, target, is_dir))
    return out


def copy_artifacts(root: str, targets: Sequence[tuple[Path, str | None, bool]]) -> None:
    """Copy artifacts into a run's local artifact folder ``root`` as MLflow's local artifact
    repository places them (``log_artifact`` a file into ``root/<artifact_path>``,
    ``log_artifacts`` a folder's contents, its sub-folders made as needed); ``targets`` as
    :func:`_artifact_targets` gives them. A target outside ``root`` raises ValueError."""
    made: set[str] = set()
    for path, target, is_dir in targets:
        folder = os.path.join(root, os.path.normpath(target)) if target else root
        if not os.path.abspath(folder).startswith(os.path.abspath(root)):
            raise ValueError(f"artifact path {target!r} leaves the run's artifact folder")
        if folder not in made:
            os.makedirs(folder, exist_ok=True)
            made.add(folder)
        if is_dir:
            for dirpath, dirnames, filenames in os.walk(path):
                rel = os.path.relpath(dirpath, path)
                here = folder if rel == "." else os.path.join(folder, rel)
                for name in dirnames:
                    os.makedirs(os.path.join(here, name), exist_ok=True)
                for name in filenames:
                    shutil.copy2(os.path.join(dirpath, name), os.path.join(here, name))
        else:
            shutil.copy2(path, os.path.join(folder, path.name))


class ChildRuns:
    """The complete-child methods of :class:`validate.tracking_runs.Tracker`.

    The host provides ``client``, ``_writer`` (the SQL writer: None until it is tried, False
    where it is not used), ``fast_unavailable``, ``_experiment_of``, ``_creation_tags`` and
    ``_log_child_api`` (one child through the client API).
    """

    def log_child(
        self,
        parent_id: str,
        run_name: str,
        params: Mapping | None = None,
        metrics: Mapping | None = None,
        artifacts: Sequence[Path] = (),
        tags: Mapping[str, Any] | None = None,
        base_dir: Path | None = None,
    ) -> str:
        """One simulation as a complete child run of ``parent_id``; return its id.

        The run (tag ``mlflow.parentRunId``, in the parent's experiment) gets ``params``
        (flattened, :func:`flatten`), the finite ``metrics``, ``artifacts`` (see
        :meth:`log_artifacts`) and ends FINISHED. In a SQL store it is written in one
        transaction (:meth:`log_children`); otherwise, or should that not be possible, through
        the client API (:meth:`_log_child_api`): there, if anything raises, the run ends
        FAILED (KILLED for KeyboardInterrupt) and the exception propagates.
        """
        child = dict(
            run_name=run_name,
            params=params,
            metrics=metrics,
            artifacts=artifacts,
            tags=tags,
            base_dir=base_dir,
        )
        return self.log_children(parent_id, [child])[0]

    def log_children(self, parent_id: str, children: Sequence[Mapping[str, Any]]) -> list[str]:
        """Several complete child runs of ``parent_id`` (each a mapping of
        :meth:`log_child`'s keyword arguments); return their ids, in order.

        In a SQL store the children are written straight into MLflow's tables, up to
        :data:`validate.tracking_sql.MAX_BATCH` per transaction, each all or nothing
        (:mod:`validate.tracking_sql`); what MLflow's client reads back is the same as for
        :meth:`_log_child_api`, which logs them otherwise (a tracking server), and which takes
        over for any child the fast path cannot write, before anything of it is committed.
        A child that fails there raises; the children after it are not logged.
        """
        if not parent_id:
            raise ValueError(
                "a child run needs the parent run id (Tracker.start_parent, Tracker.parent_run "
                "or, in a multirun, multirun_parent_id())"
            )
        from validate import tracking_sql

        ids: list[str] = []
        pending: list[tuple[Mapping[str, Any], Any]] = []

        def flush() -> None:
            while pending:
                batch = pending[: tracking_sql.MAX_BATCH]
                del pending[: tracking_sql.MAX_BATCH]
                ids.extend(self._write_fast(parent_id, batch))

        for child in children:
            payload = None
            if self._fast_writer() is not None:
                try:
                    payload = self._payload(parent_id, **child)
                except Exception:  # noqa: BLE001 - the client API reports it as it always did
                    payload = None
            if payload is None:
                flush()
                ids.append(self._log_child_api(parent_id, **child))
            else:
                pending.append((child, payload))
        flush()
        return ids

    def _write_fast(self, parent_id: str, batch: list[tuple[Mapping[str, Any], Any]]) -> list:
        """Write ``batch`` through the SQL writer; children it could not write go through
        the client API, in order."""
        from validate import tracking_sql

        writer = self._fast_writer()
        if writer is None:
            return [self._log_child_api(parent_id, **child) for child, _ in batch]
        try:
            return writer.write(self._experiment_of(parent_id), [p for _, p in batch])
        except tracking_sql.WriteFailed as failed:
            if not isinstance(failed.cause, OSError):  # not an artifact file: stop using it
                self._fast_off(f"{type(failed.cause).__name__}: {failed.cause}")
            ids = []
            for (child, _), run_id in zip(batch, self._match(batch, failed.written), strict=True):
                ids.append(run_id or self._log_child_api(parent_id, **child))
            return ids

    @staticmethod
    def _match(batch: list, written: list[str]) -> list[str | None]:
        """The run id of each child of ``batch`` that is in the store after a failed commit
        (all or none of a batch, as one transaction commits or not), else None."""
        if len(written) == len(batch):
            return list(written)
        return [None] * len(batch)

    def _fast_writer(self):
        """The SQL writer of this store (:mod:`validate.tracking_sql`), or None where the
        client API logs the children (``VBISIM_TRACKING_FAST=0``, a server, an unsupported
        MLflow release or schema)."""
        if self._writer is None:
            from validate import tracking_sql

            if os.environ.get(FAST_ENV, "1").strip().lower() in ("0", "false", "no", "off"):
                self._writer = False
            else:
                try:
                    self._writer = tracking_sql.open_writer(self.client)
                except tracking_sql.Unsupported as exc:
                    self._writer, self.fast_unavailable = False, str(exc)
                except Exception as exc:  # noqa: BLE001 - the client API still works
                    self._writer, self.fast_unavailable = False, f"{type(exc).__name__}: {exc}"
        return self._writer or None

    def _fast_off(self, reason: str) -> None:
        if self._writer:
            warnings.warn(
                f"child runs are logged through the MLflow client API from now on ({reason})",
                stacklevel=3,
            )
        self._writer, self.fast_unavailable = False, reason

    def _payload(
        self,
        parent_id: str,
        run_name: str,
        params: Mapping | None = None,
        metrics: Mapping | None = None,
        artifacts: Sequence[Path] = (),
        tags: Mapping[str, Any] | None = None,
        base_dir: Path | None = None,
    ):
        """The child as :meth:`_log_child_api` would log it: the tags of ``create_run``
        (with ``mlflow.runName``) and of the non-finite metrics, the flattened params, the
        finite metrics, the artifacts and where they go (:class:`ChildPayload`)."""
        from validate.tracking_sql import ChildPayload

        if not run_name:
            raise ValueError("a child run needs a name")
        texts = self._creation_tags({**(tags or {}), "mlflow.parentRunId": parent_id})
        texts["mlflow.runName"] = run_name
        finite, skipped = _split_metrics(metrics or {})
        if skipped:
            texts[SKIPPED_METRICS_TAG] = _skipped_text(skipped)
        return ChildPayload(
            run_name=run_name,
            tags=texts,
            params=flatten(params or {}),
            metrics=finite,
            artifacts=_artifact_targets(artifacts, base_dir),
        )
