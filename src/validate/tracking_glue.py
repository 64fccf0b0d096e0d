"""Connects the app to the tracking layer (:mod:`validate.tracking`).

Every call here comes after the run directory is complete, so a tracking failure loses no
result; with ``tracking=off`` (``tracking.enabled: false``) nothing is sent anywhere.
"""

from __future__ import annotations

from collections.abc import Mapping

from validate import tracking


def enabled(cfg: Mapping) -> bool:
    return bool((cfg.get("tracking") or {}).get("enabled", False))


def tracker_for(cfg: Mapping) -> tracking.Tracker:
    return tracking.Tracker(tracking.resolve_store((cfg.get("tracking") or {}).get("uri")))


def simulation_name(cfg: Mapping) -> str:
    """A readable run name: vehicle, road (and seed), bridge, speed."""
    road = cfg["road"]
    seed = f" seed {road['seed']}" if road.get("seed") is not None else ""
    return (
        f"{cfg['vehicle'].get('name', 'vehicle')} {road.get('name') or road['type']}{seed} "
        f"{cfg['bridge'].get('name', cfg['bridge'].get('model'))} {cfg['speed_kmh']:g} km/h"
    )


def case_tags(cfg: Mapping, gate=None, models=None) -> dict:
    """case / suite / gate tags, and the bridge's mode types when there is a bridge."""
    case = cfg.get("case") or {}
    tags = tracking.standard_tags(case.get("name"), case.get("suite"), gate)
    bridge = getattr(models, "bridge", None)
    if bridge is not None and hasattr(bridge, "mode_type_tags"):
        tags.update(bridge.mode_type_tags())
    advice = getattr(models, "time_step", None)
    if advice is not None:
        tags.update(advice.tags())
    return tags


def start_background(cfg: Mapping):
    """A :class:`~validate.tracking_worker.BackgroundTracker` for a single run outside a
    multirun (its worker imports MLflow while the app imports the simulation), else None.
    A multirun job logs in its own process: its (loky) worker imports MLflow once for all
    its jobs."""
    from hydra.core.hydra_config import HydraConfig
    from hydra.types import RunMode

    multirun = HydraConfig.initialized() and HydraConfig.get().mode == RunMode.MULTIRUN
    if not enabled(cfg) or multirun:
        return None
    from validate.tracking_worker import BackgroundTracker

    uri = (cfg.get("tracking") or {}).get("uri")
    tracking.resolve_store(uri)  # a malformed tracking.uri is refused before any work
    return BackgroundTracker(uri)


def log_single(cfg: Mapping, out, draw_plots=None, background=None) -> str | None:
    """Log one simulation: a child of the sweep's parent in a multirun, else a run of its own.

    ``draw_plots`` (optional) draws the run's plots and returns their files: it is called
    after the params and metrics are logged (with tracking off, right away), and the plots
    are added to the same run. ``background`` (from :func:`start_background`) does the
    logging in its worker process: params and metrics are queued before the plots are drawn.
    """
    if not enabled(cfg):
        if draw_plots is not None:
            draw_plots()
        return None
    name = simulation_name(cfg)
    parent = tracking.multirun_parent_id()
    if background is not None and not parent:
        tags = case_tags(cfg, models=out.models)
        background.start_parent(tracking.experiment_name(cfg), name, tags, cfg)
        background.log_parent(out.summary, list(out.artifacts), base_dir=out.run_dir)
        try:
            plot_files = draw_plots() if draw_plots is not None else []
        except BaseException as exc:
            background.finish(tracking.status_for(exc))
            raise
        return background.finish("FINISHED", artifacts=plot_files, base_dir=out.run_dir)
    tracker = tracker_for(cfg)
    data_files = list(out.artifacts)
    if parent:
        run_id = tracker.start_child(
            parent, name, params=cfg, tags=case_tags(cfg, models=out.models)
        )
    else:
        run_id = tracker.start_parent(
            tracking.experiment_name(cfg), name, tags=case_tags(cfg, models=out.models), params=cfg
        )
    try:
        tracker.log_metrics(run_id, out.summary)
        tracker.log_artifacts(run_id, data_files, base_dir=out.run_dir)
        plot_files = draw_plots() if draw_plots is not None else []
    except BaseException as exc:
        tracker.finish(run_id, tracking.status_for(exc))
        raise
    tracker.finish(run_id, "FINISHED", artifacts=plot_files, base_dir=out.run_dir)
    return run_id
