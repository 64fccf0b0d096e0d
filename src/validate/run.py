"""One simulation: build the models, simulate, write the run directory.

The run directory is complete (``timeseries.parquet``, ``summary.json``, the resolved config,
plots) before anything is sent to a tracking store, so a tracking failure loses no result.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import yaml

from validate import interrupts, plots
from validate.build import Models, build_models
from vbisim.result import SimulationResult, summary_metrics, write_run_dir
from vbisim.solve import simulate


@dataclass
class RunOutput:
    """What one simulation produced."""

    run_dir: Path
    result: SimulationResult
    summary: dict
    models: Models
    artifacts: list[Path]
    seconds: float


def run_summary(models: Models, result: SimulationResult) -> dict:
    """summary.json: DESIGN section 5 metrics plus the vehicle's and bridge's frequencies."""
    summary = summary_metrics(result)
    summary.update(models.modes.metrics())
    if models.bridge is not None:
        summary.update(models.bridge.metrics())
    summary["speed_kmh"] = result.speed_m_s * 3.6
    return summary


def simulate_config(
    cfg: Mapping, run_dir: Path, make_plots: bool = True, models: Models | None = None
) -> RunOutput:
    """Run the simulation described by the resolved config ``cfg`` into ``run_dir``."""
    t0 = time.perf_counter()
    models = models or build_models(cfg)
    with interrupts.deferred():  # no KeyboardInterrupt inside a compiled kernel
        result = simulate(models.vehicle, models.road, models.scenario, bridge=models.bridge)
        summary = run_summary(models, result)
    run_dir = Path(run_dir)
    output = cfg.get("output") or {}
    make_plots = make_plots and output.get("plots", True)
    kept = result.cropped(-float(output.get("record_before_m", 20.0)))
    files = write_run_dir(kept, run_dir, summary)
    config_path = run_dir / "config_resolved.yaml"
    config_path.write_text(yaml.safe_dump(_plain(cfg), sort_keys=False))
    artifacts = [files["timeseries"], files["summary"], config_path]
    if make_plots:
        label = f"{result.speed_m_s * 3.6:.2f} km/h"
        title = f"{models.vehicle.name} on {models.road.name or 'road'}, {label}"
        artifacts.append(
            plots.save(
                plots.wheel_loads([result], [label], title), run_dir / "plots" / "wheel_loads.png"
            )
        )
        if any(result.dynamic_load_N(w).std() > 0 for w in result.wheel_ids):
            artifacts.append(
                plots.save(
                    plots.wheel_load_psds([result], [label], title),
                    run_dir / "plots" / "wheel_load_psd.png",
                )
            )
    return RunOutput(run_dir, result, summary, models, artifacts, time.perf_counter() - t0)


def _plain(cfg):
    if isinstance(cfg, Mapping):
        return {str(k): _plain(v) for k, v in cfg.items() if k != "hydra"}
    if isinstance(cfg, list | tuple):
        return [_plain(v) for v in cfg]
    return cfg
