"""MLflow experiment tracking for the validation app (docs/tracking.md).

One name space for the app, built from four modules, one concept each:

- :mod:`validate.tracking_store`: the store (``tracking.uri`` resolution and checks, the
  embedded SQLite default, its first creation under a file lock, the experiment);
- :mod:`validate.tracking_flatten`: a config as params, metrics as flat numbers, tag texts;
- :mod:`validate.tracking_runs`: :class:`Tracker`, the run lifecycle through ``MlflowClient``;
- :mod:`validate.tracking_abandoned`: runs left RUNNING by a dead process, ended KILLED.

This module re-exports their public names and holds the multirun glue (the parent run id the
sweep callback publishes in the sweep directory). Order of work in the app: the run directory
is written first and logged afterwards, so a tracking failure loses no result.
"""

from __future__ import annotations

from pathlib import Path

from validate.keys import MAX_KEY_LENGTH, mlflow_key
from validate.tracking_abandoned import (
    _REAPED,
    HOST_TAG,
    PID_START_TAG,
    PID_TAG,
    close_abandoned_runs,
    process_alive,
    process_tags,
    socket_hostname,
)
from validate.tracking_flatten import (
    MAX_PARAM_VALUE_LENGTH,
    MAX_TAG_VALUE_LENGTH,
    flatten,
    standard_tags,
)
from validate.tracking_runs import (
    METRICS_PER_BATCH,
    PARAMS_TAGS_PER_BATCH,
    RUN_STATUSES,
    SKIPPED_METRICS_TAG,
    Tracker,
    git_commit,
    source_commit,
    status_for,
)
from validate.tracking_store import (
    CHECK_TIMEOUT_S,
    DEFAULT_EXPERIMENT,
    EXPERIMENT_KIND,
    EXPERIMENT_KIND_TAG,
    PROJECT_NAME,
    ROOT_ENV,
    SUPPORTED_SCHEMES,
    Store,
    TrackingURIError,
    _mlflow,
    check_uri,
    ensure_store,
    exclusive_lock,
    experiment_name,
    prepare,
    project_root,
    release_store,
    resolve_store,
)

#: Files the sweep callback leaves in a multirun's sweep directory.
PARENT_ID_FILE = ".mlflow_parent_run_id"


# ------------------------------------------------------------------------ multirun glue


def current_parent_id(sweep_dir: Path) -> str | None:
    """The parent run id the sweep callback wrote for this multirun, or None.

    ``sweep_dir`` is ``HydraConfig.get().sweep.dir`` (relative paths are taken against the
    working directory, which Hydra 1.3 jobs do not change).
    """
    path = Path(sweep_dir).resolve() / PARENT_ID_FILE
    try:
        text = path.read_text().strip()
    except OSError:
        return None
    return text or None


def multirun_parent_id() -> str | None:
    """The sweep's parent run id when called inside a Hydra multirun job, else None."""
    from hydra.core.hydra_config import HydraConfig
    from hydra.types import RunMode

    if not HydraConfig.initialized():
        return None
    hydra_cfg = HydraConfig.get()
    if hydra_cfg.mode != RunMode.MULTIRUN:
        return None
    return current_parent_id(Path(str(hydra_cfg.sweep.dir)))


__all__ = [
    "CHECK_TIMEOUT_S",
    "DEFAULT_EXPERIMENT",
    "EXPERIMENT_KIND",
    "EXPERIMENT_KIND_TAG",
    "HOST_TAG",
    "MAX_KEY_LENGTH",
    "MAX_PARAM_VALUE_LENGTH",
    "MAX_TAG_VALUE_LENGTH",
    "METRICS_PER_BATCH",
    "PARAMS_TAGS_PER_BATCH",
    "PARENT_ID_FILE",
    "PID_START_TAG",
    "PID_TAG",
    "PROJECT_NAME",
    "ROOT_ENV",
    "RUN_STATUSES",
    "SKIPPED_METRICS_TAG",
    "SUPPORTED_SCHEMES",
    "Store",
    "Tracker",
    "TrackingURIError",
    "_REAPED",
    "_mlflow",
    "check_uri",
    "close_abandoned_runs",
    "current_parent_id",
    "ensure_store",
    "exclusive_lock",
    "experiment_name",
    "flatten",
    "git_commit",
    "mlflow_key",
    "multirun_parent_id",
    "prepare",
    "process_alive",
    "process_tags",
    "project_root",
    "release_store",
    "resolve_store",
    "socket_hostname",
    "source_commit",
    "standard_tags",
    "status_for",
]
