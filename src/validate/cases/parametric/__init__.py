"""The paper's Section 5 parametric study: ``python -m validate +case=parametric``.

Both trucks x both road stand-ins x both bridges, each bridge run paired with a rigid-surface
run over the span's length on the same road realisation (``case.rigid_twins``), over a speed
sweep and several roughness seeds (``conf/case/parametric.yaml``). The runs are summaries only
(``output.timeseries: false``) plus each run's wheel-load and girder PSDs (``psd.npz``).

From the sweep table this package forms the value of every Section 5 item of the catalogue
(:mod:`.quantities`, item source ``from: catalogue``), recomputes Table 3, Table 4 and the
Section 5.1 means beside the paper's (:mod:`.tables`), logs every correlation coefficient as a
``corr.*`` metric and draws one figure family per figure of Section 5 (:mod:`.plots`).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

from validate.cases.extract import NotInSweep
from validate.cases.parametric.quantities import QuantityError, item_value


def sources(items) -> dict:
    """Item sources of this study for :func:`validate.cases.extract.simulated_values`.

    ``from: catalogue`` forms the value from the item's own quantity and conditions;
    ``quantity:`` and ``where:`` in the case's spec override or add to them (a reading).
    """
    by_id = {item.id: item for item in items}

    def from_catalogue(sweep, spec: Mapping):
        item = by_id[spec["item_id"]]
        try:
            return item_value(item, sweep.table, spec.get("quantity"), spec.get("where"))
        except QuantityError as exc:
            # The sweep cannot form it (e.g. a reduced case.speeds_kmh): reported by
            # simulated_values as "no simulated value", with the reason on the console.
            raise NotInSweep(str(exc)) from None

    return {"catalogue": from_catalogue}


def report(cfg: Mapping, sweep, items, card, out_dir: Path) -> tuple[list[Path], dict]:
    """Tables, correlation metrics and figures of the study; return (files, metrics)."""
    from validate.cases.parametric import plots
    from validate.cases.parametric.tables import write_tables

    catalogue = {item.id: item for item in items}
    from validate.reference import load_catalogue

    for item in load_catalogue():
        catalogue.setdefault(item.id, item)
    table = sweep.table
    files, metrics = write_tables(catalogue, table, card, out_dir)
    if cfg["case"].get("study_plots", True):
        psd_files = {
            s.key: Path(o.run_dir) / "psd.npz"
            for s, o in zip(sweep.sims, sweep.outputs, strict=True)
        }
        files += plots.study_plots(table, psd_files, out_dir / "plots")
    return files, metrics
