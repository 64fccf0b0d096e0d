"""Input checks before anything exists (:class:`PreflightCallback`), and the jobs a basic
sweep will launch.

The config of a run, or of every job of a sweep, is checked before Hydra creates a directory or
a tracking record exists, so bad input exits 2 leaving nothing behind; a run whose input turns
out bad only while it runs has its new run directory removed (:func:`remove_run_dir`).
"""

from __future__ import annotations

import contextlib
import itertools
import logging
import shutil
from pathlib import Path
from typing import Any

from hydra.experimental.callback import Callback
from omegaconf import DictConfig, OmegaConf

from validate.errors import ConfigError, Refused

#: The basic sweeper's ``hydra.sweeper._target_``: a config value, nothing is imported from it.
BASIC_SWEEPER = "hydra._internal.core_plugins.basic_sweeper.BasicSweeper"


def _task_overrides(config: DictConfig) -> list[str]:
    return [str(o) for o in OmegaConf.select(config, "hydra.overrides.task", default=[]) or []]


def job_overrides(config: DictConfig) -> list[list[str]] | None:
    """The task overrides of every job the basic sweeper will launch, or None when they cannot
    be known here (another sweeper, a glob or interval sweep, an override Hydra will refuse).

    Hydra hands a callback no sweep's jobs before they launch, so they are formed here with the
    public override parser, as the basic sweeper forms them (``hydra.sweeper.params`` first,
    the last override of a key wins, the cartesian product of the swept keys).
    """
    from hydra.core.override_parser.overrides_parser import OverridesParser

    if OmegaConf.select(config, "hydra.sweeper._target_") not in (None, BASIC_SWEEPER):
        return None
    params = OmegaConf.select(config, "hydra.sweeper.params") or {}
    arguments = [f"{key}={value}" for key, value in params.items()] + _task_overrides(config)
    per_key: dict[str, list[str]] = {}
    try:
        for override in OverridesParser.create().parse_overrides(arguments):
            key = override.get_key_element()
            if not override.is_sweep_override():
                per_key[key] = [f"{key}={override.get_value_element_as_str()}"]
            elif override.is_discrete_sweep():
                per_key[key] = [f"{key}={value}" for value in override.sweep_string_iterator()]
            else:
                return None
    except Exception:  # noqa: BLE001 - Hydra reports these itself when it sweeps
        return None
    return [list(job) for job in itertools.product(*per_key.values())]


def count_jobs(config: DictConfig) -> int | None:
    """Number of jobs the basic sweeper will launch, or None (:func:`job_overrides`)."""
    jobs = job_overrides(config)
    return None if jobs is None else len(jobs)


_RUN_DIR: dict[str, Path | None] = {}


def remove_run_dir() -> None:
    """Remove what a single run that failed on bad input created: its run directory and the
    parent folders it made while they are empty, or, if the directory existed before, only
    Hydra's ``.hydra/`` files of this run."""
    run_dir, first_new = _RUN_DIR.get("path"), _RUN_DIR.get("first_new")
    if run_dir is None or not run_dir.exists():
        return
    for handler in list(logging.getLogger().handlers):
        filename = getattr(handler, "baseFilename", None)
        if filename and Path(filename).is_relative_to(run_dir):
            logging.getLogger().removeHandler(handler)
            handler.close()
    if first_new is None:
        for name in ("config.yaml", "hydra.yaml", "overrides.yaml"):
            (run_dir / ".hydra" / name).unlink(missing_ok=True)
        with contextlib.suppress(OSError):
            (run_dir / ".hydra").rmdir()
        return
    shutil.rmtree(run_dir, ignore_errors=True)
    folder = run_dir.parent
    while folder.is_relative_to(first_new):
        try:
            folder.rmdir()
        except OSError:
            break
        folder = folder.parent


class PreflightCallback(Callback):
    """Check every input before Hydra creates a directory or the sweep opens a run."""

    def on_run_start(self, config: DictConfig, **kwargs: Any) -> None:
        # the run directory and the first of its folders that does not exist yet
        run_dir = Path(str(OmegaConf.select(config, "hydra.run.dir"))).absolute()
        first_new, folder = None, run_dir
        while not folder.exists() and folder != folder.parent:
            first_new, folder = folder, folder.parent
        _RUN_DIR.update(path=run_dir, first_new=first_new)
        from validate import schema

        try:
            schema.check_config(config)
        except ConfigError as exc:
            raise Refused(exc) from None

    def on_multirun_start(self, config: DictConfig, **kwargs: Any) -> None:
        from hydra import compose

        from validate import schema

        config_name = kwargs.get("config_name") or "config"
        for num, overrides in enumerate(job_overrides(config) or []):
            try:
                job_cfg = compose(config_name=config_name, overrides=overrides)
            except Exception:  # noqa: BLE001 - Hydra reports composition errors itself
                return
            try:
                schema.check_config(job_cfg, check_tracking=num == 0)
            except ConfigError as exc:
                raise Refused(exc) from None
