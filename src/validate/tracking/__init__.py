"""MLflow experiment tracking through MLflow's public API (docs/tracking.md): the store
(:mod:`.store`), runs through ``MlflowClient`` (:mod:`.runs`), one invocation's runs on one
thread (:mod:`.session`), run names, tags and descriptions (:mod:`.notes`).

One experiment per case, a parent run per case invocation or multirun sweep, a child per
simulation. Every run directory is written before anything is logged, so a tracking failure
loses no result. Importing this package does not import MLflow.
"""

from __future__ import annotations

# the names imported below are this package's face (validate.tracking.X)
# ruff: noqa: F401
from collections.abc import Mapping
from pathlib import Path

from validate.config_tools import ROOT_ENV, project_root
from validate.tracking.notes import (
    ERROR_TAG,
    case_note,
    case_tags,
    failure_tags,
    simulation_name,
    simulation_note,
)
from validate.tracking.runs import (
    NOTE_TAG,
    PARENT_TAG,
    Tracker,
    flatten,
    process_alive,
    process_tags,
    split_metrics,
    status_for,
)
from validate.tracking.session import CASE_KEY_TAG, SIM_TAG, Session
from validate.tracking.store import (
    DEFAULT_EXPERIMENT,
    Store,
    TrackingURIError,
    check_uri,
    experiment_name,
    open_experiment,
    resolve_store,
)

#: The file the sweep callback leaves in a multirun's sweep directory: the parent run's id.
PARENT_ID_FILE = ".mlflow_parent_run_id"


def enabled(cfg: Mapping) -> bool:
    return bool((cfg.get("tracking") or {}).get("enabled", False))


def store_of(cfg: Mapping) -> Store:
    return resolve_store((cfg.get("tracking") or {}).get("uri"))


def start_session(cfg: Mapping) -> Session | None:
    """A :class:`Session` for the config's store and experiment (opening in its thread), or
    None with tracking off."""
    return Session(store_of(cfg), experiment_name(cfg)) if enabled(cfg) else None


def current_parent_id(sweep_dir: Path) -> str | None:
    """The parent run id the sweep callback wrote in ``sweep_dir``, or None."""
    try:
        return (Path(sweep_dir).resolve() / PARENT_ID_FILE).read_text().strip() or None
    except OSError:
        return None


def multirun_parent_id() -> str | None:
    """The sweep's parent run id inside a Hydra multirun job, else None."""
    from hydra.core.hydra_config import HydraConfig
    from hydra.types import RunMode

    if not HydraConfig.initialized() or HydraConfig.get().mode != RunMode.MULTIRUN:
        return None
    return current_parent_id(Path(str(HydraConfig.get().sweep.dir)))
