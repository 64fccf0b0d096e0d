"""One simulation: build the models, simulate, write the run directory.

The run directory is complete (``timeseries.parquet``, ``summary.json``, the resolved config)
before anything is sent to a tracking store, so a tracking failure loses no result. Per-run
plots (``output.plots``, default true) are drawn by :func:`draw_run_plots`; the app draws them
after the run's metrics are logged, and a case's simulations draw none (the case draws its own
summary figures). matplotlib is imported only when a plot is drawn.
"""

from __future__ import annotations

import contextlib
import pickle
import threading
import time
from collections import OrderedDict
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import yaml

from validate import interrupts
from validate.build import Models, build_models
from validate.config_tools import DROP, to_plain
from vbisim.result import SimulationResult, summary_metrics, write_summary, write_timeseries
from vbisim.solve import simulate
from vbisim.spectral import spectral_metrics, spectral_summary, write_psds
from vbisim.units import ms_to_kmh


@dataclass
class RunOutput:
    """What one simulation produced."""

    run_dir: Path
    result: SimulationResult
    summary: dict
    models: Models
    artifacts: list[Path]
    seconds: float


PSD_MAX_HZ = 30.0
"""The band of the spectra stored in ``psd.npz`` (``output.psd``) [Hz]."""


def run_summary(
    models: Models, result: SimulationResult, spectra=None, data=None, band=None
) -> dict:
    """summary.json: the run's metrics plus the vehicle's and bridge's frequencies (metric keys in
    docs/architecture.md, File contract); ``spectra``: ``vbisim.spectral.channel_psds`` of the
    result, and ``data``: its ``vbisim.spectral.channels``, when the caller has them already;
    ``band``: its ``vbisim.spectral.spectral_metrics`` (then neither is needed)."""
    summary = summary_metrics(result)
    summary.update(band if band is not None else spectral_metrics(result, spectra, data))
    summary.update(models.modes.metrics())
    if models.bridge is not None:
        summary.update(models.bridge.metrics())
    summary["speed_kmh"] = ms_to_kmh(result.speed_m_s)
    summary["dt_s"] = float(models.scenario.dt_s)
    return summary


def simulate_config(
    cfg: Mapping,
    run_dir: Path,
    make_plots: bool = True,
    models: Models | None = None,
    progress=None,
    write_beside: bool = False,
) -> RunOutput:
    """Run the simulation described by the resolved config ``cfg`` into ``run_dir``.

    ``make_plots`` draws the per-run plots right away (when ``output.plots`` is not false);
    the app passes False and calls :func:`draw_run_plots` after logging the metrics.
    ``output.timeseries_dtype`` (``float64`` default, or ``float32``) sets the precision of
    the channels stored in ``timeseries.parquet``. ``progress`` (a
    :class:`validate.console.Progress`, optional) reports the stages: the simulation (its
    steps and modes), the metrics, the run directory. ``write_beside`` writes
    ``timeseries.parquet`` in a thread while the metrics are computed (pyarrow encodes and
    writes without the global lock): 0.1 s less for a 234 000-step run on 2 cores, and some
    8 MB more (the thread's own malloc arena). The app's single run does; a case's
    simulations, whose workers already keep every core busy, do not.
    """
    t0 = time.perf_counter()
    models = models or build_models(cfg)
    stage = progress.stage if progress is not None else _quiet
    run_dir = Path(run_dir)
    output = cfg.get("output") or {}
    timeseries = bool(output.get("timeseries", True))
    dtype = str(output.get("timeseries_dtype", "float64"))
    writing = None
    try:
        # simulate() runs BLAS on one thread itself; an interrupt is deferred to the end of
        # the simulation: no KeyboardInterrupt inside a compiled kernel.
        with interrupts.deferred():
            with stage(simulation_stage(models)):
                result = simulate(
                    models.vehicle, models.road, models.scenario, bridge=models.bridge
                )
            if timeseries:
                # only timeseries.parquet holds the histories: nothing else needs the cropped
                # copy; the file gets its own name only once the metrics exist
                kept = result.cropped(-float(output.get("record_before_m", 20.0)))
                writing = (_InThread if write_beside else _Now)(
                    write_timeseries, kept, run_dir, dtype
                )
                del kept
            with stage("computing the metrics and spectra"):
                # a channel at a time; of the spectra only what psd.npz stores is kept
                band, spectra = spectral_summary(
                    result, PSD_MAX_HZ if output.get("psd", False) else None
                )
                summary = run_summary(models, result, band=band)
            pending = writing.result() if writing is not None else None
    except BaseException:
        if writing is not None:  # a failed or interrupted run leaves no time series behind
            with contextlib.suppress(BaseException):
                writing.result().drop()
        raise
    make_plots = make_plots and output.get("plots") is not False
    with stage("writing the run directory"):
        files = {"timeseries": pending.keep()} if pending is not None else {}
        files["summary"] = write_summary(run_dir, summary)
    config_path = run_dir / "config_resolved.yaml"
    config_path.write_text(config_yaml(cfg))
    artifacts = [*files.values(), config_path]
    if output.get("psd", False):
        artifacts.append(
            write_psds(result, run_dir / "psd.npz", f_max_hz=PSD_MAX_HZ, spectra=spectra)
        )
    out = RunOutput(run_dir, result, summary, models, artifacts, 0.0)
    if make_plots:
        draw_run_plots(out, cfg.get("road"))
    out.seconds = time.perf_counter() - t0
    return out


_YAML_PARTS: OrderedDict[bytes, str] = OrderedDict()
"""``config_resolved.yaml``'s text of one top-level key and its value, by the pickle of both:
a case's simulations share most of their config (the ``case`` node above all, and the vehicle
and bridge presets), which PyYAML's pure-Python emitter would otherwise write again for every
one of them."""
_YAML_PARTS_MAX = 256


def config_yaml(cfg: Mapping) -> str:
    """``yaml.safe_dump(to_plain(cfg), sort_keys=False)``, the text of ``config_resolved.yaml``,
    written a top-level key at a time and each key's text kept per process.

    A block mapping's document is its entries one after the other, each starting at column
    0 on a line of its own, so the text of the whole is the texts of ``{key: value}`` joined
    (``to_plain`` copies every node, so no entry shares a node with another, and no
    anchor or alias can join two of them). A key is looked up by the pickle of the key and
    its value, which tells apart every value YAML writes differently (``1``, ``1.0`` and
    ``True``, a list and a tuple). An OmegaConf config, or one that does not pickle, is
    written whole.
    """
    if not isinstance(cfg, dict):
        return yaml.safe_dump(to_plain(cfg), sort_keys=False)
    parts = []
    for key, value in cfg.items():
        if key in DROP:
            continue
        try:
            fingerprint = pickle.dumps((key, value), protocol=pickle.HIGHEST_PROTOCOL)
        except Exception:  # noqa: BLE001 - not picklable: written as it is, not kept
            fingerprint = None
        if fingerprint is not None and b"omegaconf" in fingerprint:
            fingerprint = None  # an OmegaConf node may interpolate other keys: not kept
        text = _YAML_PARTS.get(fingerprint) if fingerprint is not None else None
        if text is None:
            text = yaml.safe_dump(to_plain({key: value}), sort_keys=False)
            if fingerprint is not None:
                _YAML_PARTS[fingerprint] = text
                if len(_YAML_PARTS) > _YAML_PARTS_MAX:
                    _YAML_PARTS.popitem(last=False)
        else:
            _YAML_PARTS.move_to_end(fingerprint)
        parts.append(text)
    return "".join(parts) if parts else yaml.safe_dump({}, sort_keys=False)


def simulation_stage(models: Models) -> str:
    """The simulation stage's line: steps, time step, crossing time, modes."""
    scenario, vehicle = models.scenario, models.vehicle
    steps = scenario.front_axle_path(vehicle.length_m).size
    dt = float(scenario.dt_s)
    where = "rigid surface"
    if models.bridge is not None:
        n_modes = len(models.bridge.omega_rad_s)
        where = f"bridge {models.bridge.name} with {n_modes} modes"
    return (
        f"simulating {steps} steps of {dt:g} s ({steps * dt:.1f} s of crossing; "
        f"{vehicle.n_dof}-DOF {vehicle.name}, {where})"
    )


@contextlib.contextmanager
def _quiet(text: str):
    yield


class _Now:
    """``fn(*args)`` run here and now; :meth:`result` returns its value (as :class:`_InThread`
    does, without the thread)."""

    def __init__(self, fn, *args):
        self._value = fn(*args)

    def result(self):
        return self._value


class _InThread:
    """``fn(*args)`` run in a thread of its own; :meth:`result` waits for it and returns its
    value or raises its exception (in the calling thread)."""

    def __init__(self, fn, *args):
        self._value = self._error = None
        self._thread = threading.Thread(target=self._run, args=(fn, args), name=fn.__name__)
        self._thread.start()

    def _run(self, fn, args) -> None:
        try:
            self._value = fn(*args)
        except BaseException as exc:  # noqa: BLE001 - handed to the caller by result()
            self._error = exc

    def result(self):
        self._thread.join()
        if self._error is not None:
            raise self._error
        return self._value


def draw_run_plots(out: RunOutput, road: Mapping | None = None) -> list[Path]:
    """The per-run plots (wheel loads; their PSDs when the loads vary) in ``<run dir>/plots``.

    ``road`` (the run's ``road`` config) marks the road's band limit on the PSD plot. The
    files are appended to ``out.artifacts`` and returned.
    """
    from validate import plots

    result, models = out.result, out.models
    label = f"{ms_to_kmh(result.speed_m_s):.2f} km/h"
    title = f"{models.vehicle.name} on {models.road.name or 'road'}, {label}"
    drawn = [
        plots.save(
            plots.wheel_loads([result], [label], title), out.run_dir / "plots" / "wheel_loads.png"
        )
    ]
    if any(result.dynamic_load_N(w).std() > 0 for w in result.wheel_ids):
        drawn.append(
            plots.save(
                plots.wheel_load_psds(
                    [result],
                    [label],
                    title,
                    band_limits_hz=[plots.road_band_limit_hz(road, ms_to_kmh(result.speed_m_s))],
                ),
                out.run_dir / "plots" / "wheel_load_psd.png",
            )
        )
    out.artifacts.extend(drawn)
    return drawn
