"""The Hydra application behind ``python -m validate``.

Start-up cost: this module imports only Hydra, OmegaConf and the schemas, so ``--help``,
``--cfg job`` and a refused input never load numba, scipy, pandas, matplotlib or MLflow; the
simulation and tracking modules are imported inside the functions that need them.

``python -m validate [group=option ...] [key=value ...]`` runs one simulation into Hydra's run
directory; ``python -m validate +case=NAME`` runs a validation case (a set of simulations and
the suite that scores them). See README.md for the command line and docs/architecture.md
(File contract) for the config keys and output files.
"""

from __future__ import annotations

import logging
from pathlib import Path

import hydra
from hydra.core.hydra_config import HydraConfig
from hydra.types import RunMode
from omegaconf import DictConfig

from validate import schema
from validate.config_tools import to_plain
from validate.errors import ConfigError, Refused

log = logging.getLogger("validate")

schema.register()


def _output_dir() -> Path:
    return Path(HydraConfig.get().runtime.output_dir).resolve()


def run_single(cfg: dict, out_dir: Path) -> None:
    """One simulation; logged as one run (a child of the sweep's parent in a multirun).

    The run directory and the metrics come first; the per-run plots (``output.plots``) are
    drawn after the metrics are logged, and added to the same run.
    """
    from validate import tracking_glue

    background = tracking_glue.start_background(cfg)  # MLflow's import beside ours
    try:
        from validate.build import build_models
        from validate.run import draw_run_plots, simulate_config

        models = build_models(cfg)
        advice = models.time_step
        if advice is not None:
            if advice.auto:
                log.info("time step %.3g s (auto: %s)", advice.dt_s, advice.reason)
                if advice.message:  # modes above the cut-off, left coarse on purpose
                    log.info("%s", advice.message)
            elif advice.message:
                log.warning("%s", advice.message)
        out = simulate_config(cfg, out_dir, make_plots=False, models=models)
    except BaseException:
        if background is not None:
            background.finish("FAILED")  # no run was opened: this only stops the worker
        raise
    log.info("run directory %s (%.2f s)", out.run_dir, out.seconds)
    for wid in out.result.wheel_ids:
        log.info(
            "  %-4s static %7.2f kN  rms %7.3f kN  dominant %6.2f Hz",
            wid,
            out.summary[f"static_kN.{wid}"],
            out.summary[f"rms_kN.{wid}"],
            out.summary[f"domfreq_hz.{wid}"],
        )
    plots_wanted = (cfg.get("output") or {}).get("plots")
    if plots_wanted is None:  # default: a single run draws them, a multirun's jobs do not
        plots_wanted = HydraConfig.get().mode != RunMode.MULTIRUN
    tracking_glue.log_single(
        cfg,
        out,
        draw_plots=(lambda: draw_run_plots(out)) if plots_wanted else None,
        background=background,
    )


@hydra.main(config_path="conf", config_name="config", version_base="1.3")
def main(cfg: DictConfig) -> None:
    # Bad input found while the job runs: in a sweep the job is recorded FAILED and the others
    # go on; a single run removes the run directory Hydra made for it and leaves by Refused,
    # which Hydra does not catch, so ``python -m validate`` prints one line and exits 2.
    try:
        _main(cfg)
    except ConfigError as exc:
        if HydraConfig.get().mode == RunMode.MULTIRUN:
            raise
        from validate.callbacks import remove_run_dir

        remove_run_dir()
        raise Refused(exc) from None


def _main(cfg: DictConfig) -> None:
    plain = to_plain(cfg)
    schema.check_ranges(plain)
    out_dir = _output_dir()
    if plain.get("case"):
        from validate.cases import run_case

        code = run_case(plain, out_dir)
        if code:
            raise SystemExit(code)
    else:
        run_single(plain, out_dir)
