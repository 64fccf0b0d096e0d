"""Digitised figure curves: WebPlotDigitizer CSV exports and their ``.meta.yaml`` sidecars."""

from __future__ import annotations

import csv
import io
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from validate.reference.loading import _YAML_LOADER, digitised_dir
from vbisim.units import convert


@dataclass(frozen=True)
class Curve:
    """A sampled curve ``y(x)`` (x ascending after loading a digitised file)."""

    x: np.ndarray
    y: np.ndarray

    def __post_init__(self):
        x = np.asarray(self.x, dtype=float)
        y = np.asarray(self.y, dtype=float)
        if x.ndim != 1 or x.shape != y.shape:
            raise ValueError(f"curve x and y must be 1-D of equal length, got {x.shape} {y.shape}")
        object.__setattr__(self, "x", x)
        object.__setattr__(self, "y", y)

    def __len__(self) -> int:
        return self.x.size


@dataclass(frozen=True)
class DigitisedFile:
    """The datasets of one WebPlotDigitizer CSV export, with its sidecar metadata.

    ``x_unit``/``y_unit`` are the units the curves are in (from the sidecar; ``None`` means
    "the units the item states").
    """

    path: Path
    datasets: Mapping[str, Curve]
    x_unit: str | None = None
    y_unit: str | None = None
    meta: Mapping[str, Any] = field(default_factory=dict)

    def in_units(self, x_unit: str | None, y_unit: str | None) -> DigitisedFile:
        """A copy with x in ``x_unit`` and y in ``y_unit`` (no-op where a unit is unknown)."""
        fx = 1.0 if (self.x_unit is None or x_unit is None) else convert(1.0, self.x_unit, x_unit)
        fy = 1.0 if (self.y_unit is None or y_unit is None) else convert(1.0, self.y_unit, y_unit)
        if fx == 1.0 and fy == 1.0:
            return self
        datasets = {n: Curve(c.x * fx, c.y * fy) for n, c in self.datasets.items()}
        return replace(
            self, datasets=datasets, x_unit=x_unit or self.x_unit, y_unit=y_unit or self.y_unit
        )

    def dataset(self, name: str | None = None) -> Curve:
        """The dataset ``name`` (case-insensitive), or the only one when ``name`` is None."""
        if name is None:
            if len(self.datasets) != 1:
                raise KeyError(f"{self.path.name}: {len(self.datasets)} datasets, name one")
            return next(iter(self.datasets.values()))
        for key, curve in self.datasets.items():
            if key.strip().lower() == name.strip().lower():
                return curve
        raise KeyError(f"{self.path.name}: no dataset {name!r} (has {list(self.datasets)})")


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _sniff_rows(text: str) -> list[list[str]]:
    sample = text[:4096]
    delimiter = ","
    if sample.count(";") > sample.count(",") and ";" in sample:
        delimiter = ";"
    elif "\t" in sample and sample.count("\t") >= sample.count(","):
        delimiter = "\t"
    rows = [
        [cell.strip() for cell in row] for row in csv.reader(io.StringIO(text), delimiter=delimiter)
    ]
    return [row for row in rows if any(row)]


def read_wpd_csv(path: str | Path, default_name: str | None = None) -> DigitisedFile:
    """Parse a WebPlotDigitizer CSV export.

    Formats accepted:

    - single dataset, rows ``x,y`` with no header;
    - single dataset with a header row (``x,y``, ``X,Y`` or any two non-numeric labels);
    - WPD's multi-dataset export ("Export all data"): row 1 names the datasets, each over two
      columns (``FL,,FR,``); row 2 says ``X,Y,X,Y,...``; the data rows follow, with empty
      cells where a dataset has fewer points.

    A single dataset is named ``default_name`` (default: the file stem). Points are sorted by
    x; rows with a non-numeric cell in a dataset's pair are rejected with ``ValueError``.
    A sidecar ``<stem>.meta.yaml`` beside the file may give ``x_unit``, ``y_unit`` and
    provenance (``figure``, ``digitised_by``, ``date``, ``tool``, ``notes``).
    """
    path = Path(path)
    rows = _sniff_rows(path.read_text(encoding="utf-8-sig"))
    if not rows:
        raise ValueError(f"{path.name}: empty file")
    name = default_name or path.stem
    first = rows[0]
    second = rows[1] if len(rows) > 1 else []
    first_numeric = all(_is_number(c) for c in first[:2] if c)
    second_is_xy = any(second) and all(c.upper() in ("X", "Y") for c in second if c)
    names, body = [name], rows[0 if first_numeric else 1 :]
    if not first_numeric and second_is_xy:
        names = [first[i] or f"dataset{i // 2 + 1}" for i in range(0, len(second), 2)]
        body = rows[2:]
    points: dict[str, tuple[list[float], list[float]]] = {n: ([], []) for n in names}
    for line_no, row in enumerate(body, start=len(rows) - len(body) + 1):
        for index, dataset in enumerate(names):
            pair = row[2 * index : 2 * index + 2]
            if len(pair) < 2 or (not pair[0] and not pair[1]):
                continue
            if not (_is_number(pair[0]) and _is_number(pair[1])):
                raise ValueError(f"{path.name} line {line_no}: non-numeric pair {pair}")
            points[dataset][0].append(float(pair[0]))
            points[dataset][1].append(float(pair[1]))
    datasets = {}
    for dataset, (xs, ys) in points.items():
        if not xs:
            continue
        if not np.isfinite([xs, ys]).all():
            raise ValueError(f"{path.name}: dataset {dataset!r} has non-finite values")
        order = np.argsort(xs, kind="stable")
        datasets[dataset] = Curve(np.array(xs)[order], np.array(ys)[order])
    if not datasets:
        raise ValueError(f"{path.name}: no data points")
    meta: dict[str, Any] = {}
    sidecar = path.with_name(path.stem + ".meta.yaml")
    if sidecar.exists():
        meta = yaml.load(sidecar.read_text(encoding="utf-8"), Loader=_YAML_LOADER) or {}
    return DigitisedFile(path, datasets, meta.get("x_unit"), meta.get("y_unit"), meta)


def load_digitised(directory: str | Path | None = None) -> dict[str, DigitisedFile]:
    """Every ``*.csv`` under ``directory`` (default: the packaged digitised dir), by file name."""
    root = Path(directory) if directory is not None else digitised_dir()
    if not root.is_dir():
        return {}
    return {path.name: read_wpd_csv(path) for path in sorted(root.glob("*.csv"))}
