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
    return tags


def log_single(cfg: Mapping, out) -> str | None:
    """Log one simulation: a child of the sweep's parent in a multirun, else a run of its own."""
    if not enabled(cfg):
        return None
    tracker = tracker_for(cfg)
    name = simulation_name(cfg)
    parent = tracking.multirun_parent_id()
    if parent:
        return tracker.log_child(
            parent,
            name,
            params=cfg,
            metrics=out.summary,
            artifacts=out.artifacts,
            tags=case_tags(cfg),
            base_dir=out.run_dir,
        )
    run_id = tracker.start_parent(
        tracking.experiment_name(cfg), name, tags=case_tags(cfg), params=cfg
    )
    try:
        tracker.finish(
            run_id, "FINISHED", metrics=out.summary, artifacts=out.artifacts, base_dir=out.run_dir
        )
    except BaseException as exc:  # an interrupt between the two calls must not leave it RUNNING
        tracker._terminate_quietly(run_id, tracking._status_for(exc), only_if_running=True)
        raise
    return run_id
