"""Validation cases: ``python -m validate +case=NAME``.

A case runs its simulations (:mod:`validate.cases.sweep`), forms the simulated value of each
reference item it scores (:mod:`validate.cases.extract`), builds the scorecard
(:mod:`validate.scoring`), checks the acceptance gates and writes/logs everything:

``<run dir>/sims/<key>/``  one run directory per simulation (docs/architecture.md, File contract)
``<run dir>/scorecard.{txt,md,csv}``, ``junit.xml``, ``sweep_summary.csv``, ``plots/*.png``

Tracking: one parent run per case invocation in the experiment named after the case, a child
run per simulation, ``score.*`` metrics and the reports on the parent, tags ``case``,
``suite``, ``gate``. Every input is checked (all models built) before the parent run is
opened, so bad input leaves no run behind. The logging runs in a second process
(:mod:`validate.tracking_worker`), started first so that MLflow's import overlaps the
simulations' imports; each child is queued once its run directory is written.

Exit code: 0 when every gate passes, 1 when one fails (the scorecard names it).
"""

from __future__ import annotations

import sys
from collections.abc import Mapping
from pathlib import Path

from validate.errors import EXIT_GATE_FAILED, EXIT_OK, ConfigError
from validate.reference import catalogue_dir, digitised_dir, load_catalogue, load_digitised

# validate.tracking_glue (and through it validate.tracking) is imported where a case runs:
# a figure process of the parametric case imports this package for its plots only.


def _items(case: Mapping):
    directory = case.get("catalogue_dir")
    if directory is not None and not Path(directory).is_absolute():
        directory = catalogue_dir() / directory
    catalogue = load_catalogue(directory)
    wanted = list((case.get("items") or {}).keys())
    missing = [i for i in wanted if i not in catalogue]
    if missing:
        raise ConfigError("case.items", missing, "ids of the reference catalogue (validation/)")
    return [catalogue[i] for i in wanted]


def run_case(cfg: Mapping, out_dir: Path) -> int:
    """Run the case in ``cfg["case"]`` into ``out_dir``; return the exit code."""
    from validate import tracking_glue

    # The tracking worker starts before the simulation stack is imported (numba, scipy ...),
    # so that the two imports run side by side; it opens no run until the input is checked.
    tracker = None
    if tracking_glue.enabled(cfg):
        from validate import tracking
        from validate.tracking_worker import BackgroundTracker

        uri = (cfg.get("tracking") or {}).get("uri")
        tracking.resolve_store(uri)  # a malformed tracking.uri is refused here, before any work
        # into an existing store and experiment the runs are written with sqlite3 alone, in
        # this process (validate.tracking_lite); else MLflow's worker starts here
        tracker = BackgroundTracker(uri, experiment=tracking.experiment_name(cfg))
    try:
        return _run_case(cfg, out_dir, tracker)
    except BaseException as exc:
        if tracker is not None:
            status = "KILLED" if isinstance(exc, KeyboardInterrupt) else "FAILED"
            try:
                tracker.finish(status, tags=tracking_glue.failure_tags(exc, "case"))
            except Exception as tracking_exc:  # noqa: BLE001 - the original error matters more
                print(f"warning: {tracking_exc}", file=sys.stderr)
        raise


def _run_case(cfg: Mapping, out_dir: Path, tracker) -> int:
    from validate.cases.runner import start_fork_server

    case = cfg["case"]
    if tracker is not None and tracker.preparing:
        # MLflow prepares a new store or experiment in a short-lived process (the first case
        # into it): this process imports and plans meanwhile, and forks its workers once that
        # process is gone (_run_case_with), so its memory is not held beside theirs
        from validate.cases import executors

        executors.warm_up()
    else:
        start_fork_server(case)  # the workers' imports beside this process's and its planning
    figures: list = []  # the parametric study's figure processes, once started
    try:
        return _run_case_with(cfg, out_dir, tracker, figures)
    except BaseException:
        for pool in figures:
            if pool is not None:
                pool.stop()
        raise


def _run_case_with(cfg: Mapping, out_dir: Path, tracker, figures: list) -> int:
    from validate import tracking_glue
    from validate.cases.runner import case_key, plan_case

    case = cfg["case"]

    from validate.cases import report
    from validate.cases.extract import simulated_values
    from validate.cases.sweep import build_all, plan_sweep, run_sweep

    items = _items(case)
    sims = plan_sweep(cfg)
    plan = plan_case(sims, case)  # which simulations the cache holds already
    build_all(sims, done=[r is not None for r in plan.records])  # bad input stops here
    digitised = load_digitised(case.get("digitised_dir") or digitised_dir())
    print(
        f"case {case['name']}: {len(sims)} simulations, {len(items)} reference items",
        file=sys.stderr,
        flush=True,
    )

    if tracker is not None:
        from validate import tracking
        from validate.cases.runner import start_fork_server

        if tracker.preparing:
            tracker.wait_prepared()
            start_fork_server(case)
        tracker.start_parent(
            tracking.experiment_name(cfg),
            f"{case['name']} ({len(sims)} simulations)",
            tags=tracking_glue.case_tags(cfg, models=sims[0].models),
            params=cfg,
            # an interrupted invocation of the same case is continued, not started anew
            resume_key=case_key(cfg) if case.get("resume", True) else None,
        )

    def log_child(sim, out):
        if tracker is not None:
            tracker.log_child(
                sim.key,
                params={k: v for k, v in sim.cfg.items() if k != "case"},
                metrics=out.summary,
                artifacts=out.artifacts,
                tags={
                    **tracking_glue.case_tags(cfg),
                    **out.tags,  # from the models
                    tracking_glue.NOTE_TAG: tracking_glue.simulation_note(
                        sim.cfg, out.summary, f"Simulation {sim.key} of case {case['name']}"
                    ),
                },
                base_dir=out.run_dir,
            )

    study = case.get("study")
    if study == "parametric":
        from validate.cases import parametric

        # started with the simulations, so that the figures start drawing as soon as the
        # last one ends (their start and imports, about 1 s of CPU each, are done by then)
        figures.append(parametric.start_figure_pool(case))
    sweep = run_sweep(sims, out_dir / "sims", on_done=log_child, case=case, plan=plan)
    extra = plots = None
    if study == "parametric":
        plots = parametric.start_plots(cfg, sweep, out_dir, figures[0])  # while items are scored
        extra = parametric.sources(items)
    values = simulated_values(sweep, case.get("items") or {}, extra=extra, digitised=digitised)
    card, gates, files = report.write(cfg, sweep, items, values, digitised, out_dir)
    study_metrics = {}
    if study == "parametric":
        study_files, study_metrics = parametric.report(cfg, sweep, items, card, out_dir, plots)
        files += study_files
        report.write_html(cfg, card, gates, items, out_dir, files)  # with the study's figures
    print(card.to_text(gates), flush=True)
    if tracker is not None:
        metrics = {**card.metrics(), **report.aggregate_metrics(sweep), **study_metrics}
        tracker.finish(
            "FINISHED",
            metrics=metrics,
            artifacts=files,
            tags=tracking_glue.case_tags(cfg, gate=gates.passed, scores=card.metrics()),
            base_dir=out_dir,
        )
    print(f"results in {out_dir}", file=sys.stderr)
    return EXIT_OK if gates.passed else EXIT_GATE_FAILED
