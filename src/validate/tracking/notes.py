"""What the app writes on its runs: run names, the ``case``/``suite``/``gate`` tags and the
run descriptions (MLflow's ``mlflow.note.content``, markdown) of cases and simulations."""

from __future__ import annotations

from collections.abc import Mapping

from validate.text import md_literal
from validate.tracking.runs import NOTE_TAG, status_for

#: Tag holding the exception (type: message) that ended a run FAILED.
ERROR_TAG = "error"


def simulation_name(cfg: Mapping) -> str:
    """A readable run name: vehicle, road (and seed), bridge, speed."""
    road, bridge = cfg["road"], cfg["bridge"]
    seed = f" seed {road['seed']}" if road.get("seed") is not None else ""
    return (
        f"{cfg['vehicle'].get('name', 'vehicle')} {road.get('name') or road['type']}{seed} "
        f"{bridge.get('name', bridge.get('model'))} {cfg['speed_kmh']:g} km/h"
    )


def case_tags(cfg: Mapping, gate: bool | None = None, scores: Mapping | None = None) -> dict:
    """``case``, ``suite`` and, at the case's end, ``gate`` (pass/fail) and the parent run's
    description (:func:`case_note`)."""
    case = cfg.get("case") or {}
    tags = {k: str(case[k]) for k in ("name", "suite") if case.get(k)}
    if "name" in tags:
        tags["case"] = tags.pop("name")
    if gate is not None:
        tags["gate"] = "pass" if gate else "fail"
        if case:
            tags[NOTE_TAG] = case_note(cfg, gate, scores)
    return tags


def case_note(cfg: Mapping, gate: bool | None = None, scores: Mapping | None = None) -> str:
    """A case parent run's description: the case, its vehicle, road, bridge, speeds and
    seeds, the gates' outcome and, with ``scores``, the total and the lowest item scores."""
    from validate.console import describe

    case = cfg.get("case") or {}
    road = (cfg.get("road") or {}).get("name") or (cfg.get("road") or {}).get("type")
    bridge = (cfg.get("bridge") or {}).get("name") or (cfg.get("bridge") or {}).get("model")
    lines = [f"**Validation case `{case.get('name')}`** (suite {case.get('suite')})."]
    if case.get("description"):
        lines.append(f"{md_literal(case['description'])}.")
    setup = f"Vehicle {(cfg.get('vehicle') or {}).get('name')}, road {road}, bridge {bridge}"
    if case.get("speeds_kmh"):
        setup += f"; speeds {', '.join(f'{float(v):g}' for v in case['speeds_kmh'])} km/h"
    if case.get("seeds"):
        setup += f"; seeds {', '.join(str(s) for s in case['seeds'])}"
    lines.append(setup + ".")
    if not case.get("speeds_kmh"):
        lines.append(f"Base run: {describe(cfg)}.")
    if gate is not None:
        lines.append(f"Gates: **{'PASS' if gate else 'FAIL'}**.")
    if scores:
        items = sorted(
            (v, k.removeprefix("score."))
            for k, v in scores.items()
            if k.startswith("score.") and k != "score.total" and not k.startswith("score.claim.")
        )
        if scores.get("score.total") is not None:
            total = float(scores["score.total"])
            lines.append(f"Total score {total:.3f} over {len(items)} scored items.")
        if items:
            lines.append("Lowest: " + ", ".join(f"{n} {v:.2f}" for v, n in items[:5]) + ".")
    lines.append("Per-item scores: metrics `score.*`; the scorecard is in the artifacts.")
    return "\n\n".join(lines)


def simulation_note(
    cfg: Mapping, summary: Mapping | None = None, title: str = "Single simulation"
) -> str:
    """A run's description: what was simulated and, with ``summary``, its RMS dynamic wheel
    loads, DIF per girder and lift-off."""
    from validate.console import describe

    lines = [f"**{title}**: {describe(cfg)}."]
    summary = summary or {}
    rms = {k.removeprefix("rms_kN."): v for k, v in summary.items() if k.startswith("rms_kN.")}
    if rms:
        text = ", ".join(f"{w} {float(v):.3f}" for w, v in rms.items())
        lines.append(f"RMS dynamic wheel load [kN]: {text}.")
    dif = {k.removeprefix("dif."): v for k, v in summary.items() if k.startswith("dif.")}
    if dif:
        lines.append("DIF: " + ", ".join(f"{g} {float(v):.3f}" for g, v in dif.items()) + ".")
    elif summary:
        lines.append("No bridge (rigid surface): no DIF.")
    if summary.get("liftoff") is not None:
        lines.append("Lift-off: " + ("yes." if float(summary["liftoff"]) > 0 else "none."))
    return "\n\n".join(lines)


def failure_tags(exc: BaseException, what: str = "run") -> dict:
    """Tags of a run ended FAILED by ``exc`` (:data:`ERROR_TAG` and a description); none for
    an interrupt (KILLED needs no explanation)."""
    if status_for(exc) != "FAILED":
        return {}
    error = f"{type(exc).__name__}: {exc}"
    return {ERROR_TAG: error, NOTE_TAG: f"**FAILED** ({what}): `{error}`"}
