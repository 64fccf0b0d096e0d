"""The paper's Section 5 parametric study: ``python -m validate +case=parametric``.

Both trucks x both road stand-ins x both bridges, each bridge run paired with a rigid-surface
run over the span's length on the same road realisation (``case.rigid_twins``), over a speed
sweep and several roughness seeds (``conf/case/parametric.yaml``). The runs are summaries only
(``output.timeseries: false``) plus each run's wheel-load and girder PSDs (``psd.parquet``).

From the sweep table this package forms the value of every Section 5 item of the catalogue
(:mod:`.quantities`, item source ``from: catalogue``), recomputes Table 3, Table 4 and the
Section 5.1 means beside the paper's (:mod:`.tables`), logs every correlation coefficient as a
``corr.*`` metric and draws one figure family per figure of Section 5 (:mod:`.plots`).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

# Only light modules at import: the figure processes import this package for its plots and
# need neither the scoring (scipy.stats) nor the simulation stack (numba).
from validate.cases.parametric.rows import MEMO, QuantityError

#: Label of the runs made under another reading of the paper (``case.runs[].labels``): the
#: study's own items, tables and figures never pool them; an item whose conditions name a
#: reading (``reading: tonne-force``) is formed from that reading's runs only.
READING = "reading"


def reading_rows(table, reading: str | None = None):
    """The rows of the study (``reading`` None: the runs under the readings the catalogue
    adopts) or of the runs under ``reading``."""
    if READING not in table:
        if reading is None:
            return table
        raise QuantityError(f"the sweep has no runs under the reading {reading!r}")
    picked = table[table[READING].isna()] if reading is None else table[table[READING] == reading]
    if picked.empty:
        raise QuantityError(f"the sweep has no runs under the reading {reading!r}")
    return picked


def road_level(sweep, conditions: Mapping) -> float:
    """``road_gd_n0_m3``: the Gd(n0) [m^3] of the road the conditions name (``road``, and
    ``reading``), read from its runs' config; one value, since the road's runs share it."""
    wanted = conditions.get("road")
    levels = {
        float(sim.cfg["road"]["gd_n0_m3"])
        for sim in sweep.sims
        if sim.labels.get("road") == wanted
        and sim.labels.get(READING) == conditions.get(READING)
        and sim.cfg["road"].get("gd_n0_m3") is not None
    }
    if len(levels) != 1:
        raise QuantityError(f"no single road level for {dict(conditions)}: {sorted(levels)}")
    return levels.pop()


def sources(items) -> dict:
    """Item sources of this study for :func:`validate.cases.extract.simulated_values`.

    ``from: catalogue`` forms the value from the item's own quantity and conditions;
    ``quantity:`` and ``where:`` in the case's spec override or add to them (a reading).
    """
    from validate.cases.extract import NotInSweep
    from validate.cases.parametric.quantities import item_value

    by_id = {item.id: item for item in items}

    def from_catalogue(sweep, spec: Mapping):
        item = by_id[spec["item_id"]]
        where = dict(spec.get("where") or {})
        conditions = {**(item.conditions or {}), **where}
        try:
            if (spec.get("quantity") or item.quantity) == "road_gd_n0_m3":
                return road_level(sweep, conditions)
            reading = conditions.get(READING)  # the reading's rows, selected once (MEMO)
            rows = MEMO.get(sweep, ("reading", reading), lambda: reading_rows(sweep.table, reading))
            return item_value(item, rows, spec.get("quantity"), where)
        except QuantityError as exc:
            # The sweep cannot form it (e.g. a reduced case.speeds_kmh): reported by
            # simulated_values as "no simulated value", with the reason on the console.
            raise NotInSweep(str(exc)) from None

    return {"catalogue": from_catalogue}


def write_readings(card, table, out_dir: Path) -> tuple[list[Path], dict]:
    """``readings.csv`` (the pairs of items under each reading), ``reading_runs.csv`` and
    ``readings.md``; the ``reading.*`` metrics (:mod:`.readings`)."""
    from validate.cases.parametric import readings

    pairs = readings.reading_pairs(card.to_dataframe())
    if pairs.empty:
        return [], {}
    summary = readings.verdicts(pairs)
    runs = readings.reading_runs(table)
    pairs.to_csv(out_dir / "readings.csv", index=False)
    runs.to_csv(out_dir / "reading_runs.csv", index=False)
    (out_dir / "readings.md").write_text(readings.readings_markdown(pairs, summary, runs) + "\n")
    files = [out_dir / n for n in ("readings.csv", "reading_runs.csv", "readings.md")]
    return files, readings.metrics(summary)


def _warm_figure_process(app_pid: int, app_started: float) -> None:
    """Initializer of a figure process: a case's worker (:func:`worker_init`), with the figure
    code and matplotlib imported before any figure is asked for."""
    from validate.cases.executors import worker_init

    worker_init(app_pid, app_started)
    from matplotlib import figure  # noqa: F401
    from matplotlib.backends import backend_agg  # noqa: F401

    from validate.cases.parametric import plots  # noqa: F401


def _ready() -> bool:
    return True


class FigurePool:
    """The two processes that draw the study's figures (:data:`plots.PARTS`), started when
    the case starts, so that their start and imports (about 1 s of CPU each) overlap the
    case's planning instead of delaying its end. :meth:`stop` ends them (an interrupted
    case); a :class:`PlotJob` that used them shuts them down when its figures are in."""

    def __init__(self):
        import multiprocessing as mp
        from concurrent.futures import ProcessPoolExecutor

        from validate.cases.executors import app_identity
        from validate.cases.parametric import plots

        self.executor = ProcessPoolExecutor(
            max_workers=len(plots.PARTS),
            mp_context=mp.get_context("forkserver"),
            initializer=_warm_figure_process,
            initargs=app_identity(),
        )
        # one call per process: each is started (and warmed) now, not at the first figure
        self._started = [self.executor.submit(_ready) for _ in plots.PARTS]

    def stop(self) -> None:
        """Drop the figures not yet started (an interrupted or failed case; the case then
        ends every process it started, :func:`validate.cases.executors.end_children`)."""
        self.executor.shutdown(wait=False, cancel_futures=True)


def start_figure_pool(case: Mapping) -> FigurePool | None:
    """The figure processes of a parametric case that draws its figures in the background
    (``case.study_plots``, ``case.n_jobs`` not 1), else None."""
    if not case.get("study_plots", True) or case.get("n_jobs") == 1:
        return None
    try:
        return FigurePool()
    except (OSError, AssertionError, ValueError, RuntimeError):
        return None


class PlotJob:
    """The study's figures, drawn in two worker processes while the case scores its items
    (:func:`start_plots`; the processes of ``pool``, else new ones); :meth:`files` waits for
    them. Where no process can be started (``case.n_jobs: 1``, a daemonic process) they are
    drawn by :meth:`files` itself."""

    def __init__(
        self,
        table,
        psd_files: dict,
        plot_dir: Path,
        background: bool = True,
        pool: FigurePool | None = None,
    ):
        from validate.cases.parametric import plots

        self._args = (table, psd_files, plot_dir)
        self._executor, self._futures = None, []
        if not background:
            return
        try:
            if pool is None:
                pool = FigurePool()
            self._executor = pool.executor
            self._futures = [
                self._executor.submit(plots.study_plots, *self._args, (part,))
                for part in plots.PARTS
            ]
        except (OSError, AssertionError, ValueError, RuntimeError):
            self._executor, self._futures = None, []

    def files(self) -> list[Path]:
        """The PNG files, in the order of :data:`plots.PARTS` (a drawing error is raised)."""
        from validate.cases.parametric import plots

        if self._executor is None:
            return plots.study_plots(*self._args)
        try:
            return [path for future in self._futures for path in future.result()]
        finally:
            self._executor.shutdown(wait=True, cancel_futures=True)


def start_plots(
    cfg: Mapping, sweep, out_dir: Path, pool: FigurePool | None = None
) -> PlotJob | None:
    """Start drawing the study's figures (``case.study_plots``) into ``out_dir/plots``, in
    the processes of ``pool`` (:func:`start_figure_pool`) where given."""
    case = cfg["case"]
    if not case.get("study_plots", True):
        return None
    table = reading_rows(sweep.table)
    keys = set(table["key"])
    psd_files = {
        s.key: Path(o.run_dir) / "psd.parquet"
        for s, o in zip(sweep.sims, sweep.outputs, strict=True)
        if s.key in keys
    }
    return PlotJob(table, psd_files, out_dir / "plots", case.get("n_jobs") != 1, pool)


def report(
    cfg: Mapping, sweep, items, card, out_dir: Path, plots: PlotJob | None = None
) -> tuple[list[Path], dict]:
    """Tables, correlation metrics and figures of the study; return (files, metrics).

    ``plots``: the figures already started by :func:`start_plots` (else drawn here)."""
    from validate.cases.parametric.tables import write_tables

    catalogue = {item.id: item for item in items}
    from validate.reference import load_catalogue

    for item in load_catalogue():
        catalogue.setdefault(item.id, item)
    files, metrics = write_tables(catalogue, reading_rows(sweep.table), card, out_dir)
    files_r, metrics_r = write_readings(card, sweep.table, out_dir)
    files += files_r
    metrics.update(metrics_r)
    if plots is None:
        plots = start_plots(cfg, sweep, out_dir)
    if plots is not None:
        files += plots.files()
    return files, metrics
