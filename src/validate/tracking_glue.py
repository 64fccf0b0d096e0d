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


#: MLflow's run description (shown on the run page, markdown).
NOTE_TAG = "mlflow.note.content"
#: Tag holding the exception (type: message) that ended a run FAILED.
ERROR_TAG = "error"


def case_tags(cfg: Mapping, gate=None, models=None, scores: Mapping | None = None) -> dict:
    """case / suite / gate tags, and the bridge's mode types when there is a bridge.

    With ``gate`` (the case's end) the tags include the parent run's description
    (:func:`case_note`; ``scores``, the case's ``score.*`` metrics, when given).
    """
    case = cfg.get("case") or {}
    tags = tracking.standard_tags(case.get("name"), case.get("suite"), gate)
    if gate is not None and case:
        tags[NOTE_TAG] = case_note(cfg, gate, scores)
    if models is not None:
        from validate.outputs import model_tags

        tags.update(model_tags(models))
    return tags


def _kmh(values) -> str:
    return ", ".join(f"{float(v):g}" for v in values)


def case_note(cfg: Mapping, gate=None, scores: Mapping | None = None) -> str:
    """A case parent run's description: the case, its vehicle, road, bridge, speeds and seeds,
    the gates' outcome and, when given, the total and the lowest item scores."""
    from validate.console import describe

    case = cfg.get("case") or {}
    road = (cfg.get("road") or {}).get("name") or (cfg.get("road") or {}).get("type")
    bridge = (cfg.get("bridge") or {}).get("name") or (cfg.get("bridge") or {}).get("model")
    vehicle = (cfg.get("vehicle") or {}).get("name")
    lines = [f"**Validation case `{case.get('name')}`** (suite {case.get('suite')})."]
    if case.get("description"):
        lines.append(str(case["description"]) + ".")
    setup = f"Vehicle {vehicle}, road {road}, bridge {bridge}"
    if case.get("speeds_kmh"):
        setup += f"; speeds {_kmh(case['speeds_kmh'])} km/h"
    if case.get("seeds"):
        setup += f"; seeds {', '.join(str(s) for s in case['seeds'])}"
    lines.append(setup + ".")
    if not case.get("speeds_kmh"):
        lines.append(f"Base run: {describe(cfg)}.")
    if gate is not None:
        lines.append(f"Gates: **{tracking.standard_tags(gate=gate)['gate'].upper()}**.")
    if scores:
        total = scores.get("score.total")
        items = sorted(
            (v, k.removeprefix("score."))
            for k, v in scores.items()
            if k.startswith("score.") and k != "score.total" and not k.startswith("score.claim.")
        )
        if total is not None:
            lines.append(f"Total score {float(total):.3f} over {len(items)} scored items.")
        if items:
            lowest = ", ".join(f"{name} {value:.2f}" for value, name in items[:5])
            lines.append(f"Lowest: {lowest}.")
    lines.append("Per-item scores: metrics `score.*`; the scorecard is in the artifacts.")
    return "\n\n".join(lines)


def simulation_note(
    cfg: Mapping, summary: Mapping | None = None, title: str = "Single simulation"
) -> str:
    """A run's description: what was simulated and, with ``summary``, its results (RMS
    dynamic wheel load per wheel, DIF per girder, lift-off); ``title`` leads it (a case's
    child: the simulation's key and the case)."""
    from validate.console import describe

    lines = [f"**{title}**: {describe(cfg)}."]
    summary = summary or {}
    rms = {k.removeprefix("rms_kN."): v for k, v in summary.items() if k.startswith("rms_kN.")}
    if rms:
        lines.append(
            "RMS dynamic wheel load [kN]: "
            + ", ".join(f"{w} {float(v):.3f}" for w, v in rms.items())
            + "."
        )
    dif = {k.removeprefix("dif."): v for k, v in summary.items() if k.startswith("dif.")}
    if dif:
        lines.append("DIF: " + ", ".join(f"{g} {float(v):.3f}" for g, v in dif.items()) + ".")
    elif summary:
        lines.append("No bridge (rigid surface): no DIF.")
    if summary.get("liftoff") is not None:
        lines.append("Lift-off: " + ("yes." if float(summary["liftoff"]) > 0 else "none."))
    return "\n\n".join(lines)


def failure_tags(exc: BaseException, what: str = "run") -> dict:
    """Tags of a run ended FAILED by ``exc``: :data:`ERROR_TAG` (type: message) and a
    description saying so; None for an interrupt (KILLED needs no explanation)."""
    if tracking.status_for(exc) != "FAILED":
        return {}
    error = f"{type(exc).__name__}: {exc}"
    return {ERROR_TAG: error, NOTE_TAG: f"**FAILED** ({what}): `{error}`"}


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
    return BackgroundTracker(uri, experiment=tracking.experiment_name(cfg))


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
    tags = {**case_tags(cfg, models=out.models), NOTE_TAG: simulation_note(cfg, out.summary)}
    if background is not None and not parent:
        background.start_parent(tracking.experiment_name(cfg), name, tags, cfg)
        background.log_parent(out.summary, list(out.artifacts), base_dir=out.run_dir)
        try:
            plot_files = draw_plots() if draw_plots is not None else []
        except BaseException as exc:
            background.finish(tracking.status_for(exc), tags=failure_tags(exc, "plots"))
            raise
        return background.finish("FINISHED", artifacts=plot_files, base_dir=out.run_dir)
    tracker = tracker_for(cfg)
    data_files = list(out.artifacts)
    if parent:
        run_id = tracker.start_child(parent, name, params=cfg, tags=tags)
    else:
        run_id = tracker.start_parent(tracking.experiment_name(cfg), name, tags=tags, params=cfg)
    try:
        tracker.log_metrics(run_id, out.summary)
        tracker.log_artifacts(run_id, data_files, base_dir=out.run_dir)
        plot_files = draw_plots() if draw_plots is not None else []
    except BaseException as exc:
        tracker.finish(run_id, tracking.status_for(exc), tags=failure_tags(exc, "logging"))
        raise
    tracker.finish(run_id, "FINISHED", artifacts=plot_files, base_dir=out.run_dir)
    return run_id
