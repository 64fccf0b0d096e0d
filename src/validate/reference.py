"""Reference data of the validation suite: the item catalogue and digitised figure curves.

The catalogue (``validation/items/*.yaml``) holds one :class:`ReferenceItem` per numeric
statement of Kawatani & Kim (2001): Tables 2-4, the numbers and stated trends of the text, and
one item per figure panel whose curves were lost with the figures (docs/architecture.md,
Validation). Figure
items carry no value; they point at a WebPlotDigitizer CSV export expected under
``validation/reference/digitised/`` (see the README there).

Public API
----------
- :func:`load_catalogue` -> :class:`Catalogue` (``select`` by kind, role, tags, quantity or
  conditions; ``counts``).
- :func:`read_wpd_csv`, :func:`load_digitised` -> :class:`DigitisedFile` (named datasets of
  :class:`Curve`), with an optional ``<file stem>.meta.yaml`` sidecar giving axis units.
- :func:`parse_case_label` reads the paper's case codes (``7SSFR-R``, ``8 UMRRL-B``,
  ``7 US-I``), which name the datasets of the parametric-study figures.
- :func:`render_readme_catalogue`, :func:`write_readme` keep ``validation/README.md`` in step
  with the data (``python -m validate.reference --write-readme``).
- :func:`convert` converts between the few units the catalogue uses.

Units: an item's ``value``/``range`` is in the item's ``unit`` exactly as the paper prints it
(kN, km/h, Hz, kN/m ...), so that the provenance stays readable; :func:`convert` takes a
simulated SI value to it. This module is plain Python: no Hydra, no MLflow.
"""

from __future__ import annotations

import csv
import fnmatch
import io
import math
import re
from collections import Counter
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field, replace
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from validate.keys import mlflow_key

#: libyaml's C loader (several times faster on the catalogue), the pure-Python one without it.
_YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

KINDS = ("EXP", "ANAL", "MODEL", "CLAIM")
ROLES = ("calibration", "validation")
RULES = (
    "scalar",
    "range",
    "range_set",
    "trend",
    "comparison",
    "curve_iso18571",
    "curve_sprague_geers",
    "curve_log_error",
    "pointwise",
)
CURVE_RULES = ("curve_iso18571", "curve_sprague_geers", "curve_log_error", "pointwise")
REDUCERS = (
    "mean_x",
    "mean_y",
    "rms_y",
    "pearson_xy",
    "mean_abs_rel_diff_xy",
    "weighted_mean_x",
    "argmax_x",
)
TOLERANCE_KEYS = ("abs", "rel", "resolution_multiple")

#: MLflow metric keys may contain letters, digits, ``_ - . /`` and space only.
_SAFE_ID = re.compile(r"^[A-Za-z0-9_\-./ ]+$")

README_BEGIN = (
    "<!-- BEGIN CATALOGUE: generated from items/*.yaml by "
    "`python -m validate.reference --write-readme`; do not edit by hand -->"
)
README_END = "<!-- END CATALOGUE -->"


class CatalogueError(ValueError):
    """A catalogue file or item is malformed (the message names the file and the item)."""


# ----------------------------------------------------------------------------- units

#: Factor from each unit to its SI counterpart (value_SI = value * factor).
_UNIT_TO_SI = {
    "1": 1.0,
    "": 1.0,
    "N": 1.0,
    "kN": 1e3,
    "kg": 1.0,
    "t": 1e3,
    "m": 1.0,
    "mm": 1e-3,
    "s": 1.0,
    "ms": 1e-3,
    "Hz": 1.0,
    "km/h": 1.0 / 3.6,
    "m/s": 1.0,
    "N/m": 1.0,
    "kN/m": 1e3,
    "N s/m": 1.0,
    "kN s/m": 1e3,
    "m/s^2": 1.0,
    "gal": 1e-2,
    "m^3": 1.0,
    "cycle/m": 1.0,
    "N^2/Hz": 1.0,
    "kN^2/Hz": 1e6,
    "kN^2": 1e6,
    "N^2": 1.0,
    "m^2/Hz": 1.0,
    "mm^2/Hz": 1e-6,
    "m^2": 1.0,
    "mm^2": 1e-6,
    "strain": 1.0,
    "microstrain": 1e-6,
}
#: Units of the same physical dimension (only conversions within a group are allowed).
_UNIT_GROUPS = (
    {"N", "kN"},
    {"kg", "t"},
    {"m", "mm"},
    {"s", "ms"},
    {"km/h", "m/s"},
    {"N/m", "kN/m"},
    {"N s/m", "kN s/m"},
    {"m/s^2", "gal"},
    {"N^2/Hz", "kN^2/Hz"},
    {"N^2", "kN^2"},
    {"m^2/Hz", "mm^2/Hz"},
    {"m^2", "mm^2"},
    {"strain", "microstrain"},
    {"1", ""},
)


def convert(value, from_unit: str, to_unit: str):
    """Convert ``value`` [from_unit] to [to_unit] (scalars or arrays).

    Only the units the catalogue and the digitised files use are known (kN, km/h, kN/m,
    kN s/m, mm, microstrain, kN^2/Hz ...); converting between different dimensions raises
    ``ValueError``.
    """
    if from_unit == to_unit:
        return value
    for unit in (from_unit, to_unit):
        if unit not in _UNIT_TO_SI:
            raise ValueError(f"unknown unit {unit!r}; known: {sorted(_UNIT_TO_SI)}")
    if not any(from_unit in group and to_unit in group for group in _UNIT_GROUPS):
        raise ValueError(f"cannot convert {from_unit!r} to {to_unit!r}: different dimensions")
    factor = _UNIT_TO_SI[from_unit] / _UNIT_TO_SI[to_unit]
    return np.asarray(value, dtype=float) * factor if np.ndim(value) else float(value) * factor


# ----------------------------------------------------------------------------- items


@dataclass(frozen=True)
class Tolerance:
    """Tolerance of a scalar comparison, in the item's unit.

    The absolute tolerance used is the largest of the given parts: ``abs`` [unit],
    ``rel`` x |reference| and ``resolution_multiple`` x the item's printed resolution.
    ``reason`` says why the tolerance is what it is.
    """

    abs: float | None = None
    rel: float | None = None
    resolution_multiple: float | None = None
    reason: str = ""

    def absolute(self, reference: float, resolution: float | None = None) -> float:
        """The absolute tolerance [item unit] around ``reference``."""
        parts = []
        if self.abs is not None:
            parts.append(self.abs)
        if self.rel is not None:
            parts.append(self.rel * abs(reference))
        if self.resolution_multiple is not None:
            if resolution is None:
                raise ValueError("resolution_multiple tolerance needs the item's resolution")
            parts.append(self.resolution_multiple * resolution)
        if not parts:
            raise ValueError("empty tolerance")
        return float(max(parts))


@dataclass(frozen=True)
class Scoring:
    """How an item is scored: the rule name, its tolerance and its parameters.

    ``params`` holds the rule's own settings (``expected``, ``statistic``, ``op``, ``margin``,
    ``decay_width`` ...); see docs/validation.md for each rule.
    """

    rule: str
    tolerance: Tolerance | None = None
    zero_at: float = 3.0
    params: Mapping[str, Any] = field(default_factory=dict)
    reason: str = ""


@dataclass(frozen=True)
class FigureData:
    """Where a figure item's digitised curves are expected.

    ``file``: the CSV name under ``validation/reference/digitised/``; ``datasets``: the
    dataset names the file should hold (channel ids or the paper's case labels) when the figure
    has several curves; ``reducer``: for items scored as a scalar, how the reference value is
    read from the curves (``mean_x``, ``pearson_xy`` ...).
    """

    file: str
    datasets: tuple[str, ...] = ()
    reducer: str | None = None


@dataclass(frozen=True)
class ReferenceItem:
    """One reference statement of the paper (see validation/README.md for the field list)."""

    id: str
    source_ref: str
    source_quote: str
    kind: str
    conditions: Mapping[str, Any]
    quantity: str
    unit: str
    scoring: Scoring
    role: str
    notes: str = ""
    value: float | None = None
    range: tuple[float | None, float | None] | None = None
    resolution: float | None = None
    x_quantity: str | None = None
    x_unit: str | None = None
    expected: str | None = None
    operands: Mapping[str, Any] | None = None
    figure_data: FigureData | None = None
    calibrates: str | None = None
    maps_to: tuple[str, ...] = ()
    tags: tuple[str, ...] = ()
    weight: float = 1.0
    file: str = ""

    @property
    def is_figure_item(self) -> bool:
        """True when the reference lives in a lost figure (digitised curves needed)."""
        return self.figure_data is not None

    @property
    def metric_key(self) -> str:
        """MLflow metric key of this item's score: ``score.<id>``."""
        return f"score.{mlflow_key(self.id)}"

    @property
    def source_group(self) -> str:
        """The first reference of ``source`` reduced to its table/figure/section number."""
        first = re.split(r"[;,]", self.source_ref)[0].strip()
        match = re.match(r"(Table|Fig\.|Section|Conclusion)\s*([0-9]+(?:\.[0-9]+)?)", first)
        if match is None:
            return first
        label, number = match.groups()
        if label == "Fig.":
            return f"Fig. {int(number):02d}"
        return f"{label} {number}"

    def reference_text(self) -> str:
        """The reference value as a short string (value, range or 'figure'/'claim')."""
        unit = "" if self.unit in ("1", "") else f" {self.unit}"
        if self.value is not None:
            return f"{self.value:g}{unit}"
        if self.range is not None:
            lo, hi = self.range
            lo_text = "-inf" if lo is None else f"{lo:g}"
            hi_text = "inf" if hi is None else f"{hi:g}"
            return f"[{lo_text}, {hi_text}]{unit}"
        if self.expected is not None:
            return self.expected
        if self.figure_data is not None:
            return f"figure ({self.figure_data.file})"
        return ""

    def matches(self, **conditions: Any) -> bool:
        """True when each given condition is met by the item's conditions.

        An item condition that is a list matches any of its members; a requested value that
        is a list matches when any of its members does. A key the item lacks never matches.
        """
        for key, wanted in conditions.items():
            if key not in self.conditions:
                return False
            have = self.conditions[key]
            have_set = set(map(str, have)) if isinstance(have, list | tuple) else {str(have)}
            wanted_set = (
                set(map(str, wanted)) if isinstance(wanted, list | tuple) else {str(wanted)}
            )
            if not have_set & wanted_set:
                return False
        return True


class Catalogue:
    """An ordered, id-indexed collection of :class:`ReferenceItem`."""

    def __init__(self, items: Iterable[ReferenceItem]):
        self._items = tuple(items)
        self._by_id = {}
        for item in self._items:
            if item.id in self._by_id:
                raise CatalogueError(f"duplicate item id {item.id!r} ({item.file})")
            self._by_id[item.id] = item

    def __iter__(self) -> Iterator[ReferenceItem]:
        return iter(self._items)

    def __len__(self) -> int:
        return len(self._items)

    def __getitem__(self, item_id: str) -> ReferenceItem:
        return self._by_id[item_id]

    def __contains__(self, item_id: object) -> bool:
        return item_id in self._by_id

    @property
    def ids(self) -> tuple[str, ...]:
        return tuple(item.id for item in self._items)

    def select(
        self,
        *,
        ids: Iterable[str] | None = None,
        kind: str | Iterable[str] | None = None,
        role: str | None = None,
        quantity: str | None = None,
        tags_any: Iterable[str] | None = None,
        tags_none: Iterable[str] | None = None,
        figure: bool | None = None,
        **conditions: Any,
    ) -> Catalogue:
        """Items meeting every given filter.

        ``ids``: glob patterns on the id; ``kind``: one kind or several; ``quantity``: a glob on
        the quantity (``"rms_kN.*"``); ``tags_any``/``tags_none``: items carrying at least one /
        none of the tags; ``figure``: figure items only (True) or none (False); other keywords
        are conditions (see :meth:`ReferenceItem.matches`), e.g. ``study="tno_test"``,
        ``vehicle="tno_7dof"``, ``bridge="rigid"``.
        """
        kinds = {kind} if isinstance(kind, str) else (set(kind) if kind is not None else None)
        patterns = list(ids) if ids is not None else None
        any_tags = set(tags_any) if tags_any is not None else None
        no_tags = set(tags_none) if tags_none is not None else set()
        chosen = []
        for item in self._items:
            if patterns is not None and not any(fnmatch.fnmatchcase(item.id, p) for p in patterns):
                continue
            if kinds is not None and item.kind not in kinds:
                continue
            if role is not None and item.role != role:
                continue
            if quantity is not None and not fnmatch.fnmatchcase(item.quantity, quantity):
                continue
            if any_tags is not None and not any_tags & set(item.tags):
                continue
            if no_tags & set(item.tags):
                continue
            if figure is not None and item.is_figure_item != figure:
                continue
            if conditions and not item.matches(**conditions):
                continue
            chosen.append(item)
        return Catalogue(chosen)

    def counts(self, by: str) -> dict[str, int]:
        """Number of items per value of ``by`` (``kind``, ``role``, ``source_group``, ``rule``)."""
        if by == "rule":
            counter = Counter(item.scoring.rule for item in self._items)
        else:
            counter = Counter(str(getattr(item, by)) for item in self._items)
        return dict(sorted(counter.items()))


# ----------------------------------------------------------------------------- loading


def catalogue_dir() -> Path:
    """The packaged ``validation/`` directory (``src/validate/validation``)."""
    return Path(str(resources.files("validate") / "validation"))


def digitised_dir() -> Path:
    """The packaged digitised-curve directory ``validation/reference/digitised``."""
    return catalogue_dir() / "reference" / "digitised"


def _number(value: Any, where: str) -> float | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise CatalogueError(f"{where}: expected a number, got {value!r}")
    if not math.isfinite(value):
        raise CatalogueError(f"{where}: not finite: {value!r}")
    return float(value)


def _tolerance(spec: Mapping[str, Any] | None, where: str) -> Tolerance | None:
    if spec is None:
        return None
    unknown = set(spec) - set(TOLERANCE_KEYS) - {"reason"}
    if unknown:
        raise CatalogueError(f"{where}: unknown tolerance keys {sorted(unknown)}")
    parts = {key: _number(spec.get(key), f"{where}.{key}") for key in TOLERANCE_KEYS}
    if all(v is None for v in parts.values()):
        raise CatalogueError(f"{where}: tolerance needs one of {TOLERANCE_KEYS}")
    if any(v is not None and v < 0 for v in parts.values()):
        raise CatalogueError(f"{where}: negative tolerance")
    return Tolerance(**parts, reason=str(spec.get("reason", "")))


def _merge(defaults: Mapping[str, Any], raw: Mapping[str, Any]) -> dict[str, Any]:
    """``raw`` over ``defaults``; mappings (conditions, scoring, source) merge one level deep."""
    merged = dict(defaults)
    for key, value in raw.items():
        if isinstance(value, Mapping) and isinstance(merged.get(key), Mapping):
            merged[key] = {**merged[key], **value}
        else:
            merged[key] = value
    return merged


_ITEM_KEYS = {
    "id",
    "source",
    "kind",
    "conditions",
    "quantity",
    "unit",
    "scoring",
    "role",
    "notes",
    "value",
    "range",
    "resolution",
    "x_quantity",
    "x_unit",
    "expected",
    "operands",
    "figure_data",
    "calibrates",
    "maps_to",
    "tags",
    "weight",
}


def _build_item(raw: Mapping[str, Any], file: str) -> ReferenceItem:
    item_id = raw.get("id")
    where = f"{file}: item {item_id!r}"
    if not isinstance(item_id, str) or not item_id:
        raise CatalogueError(f"{file}: item without an id: {dict(raw)}")
    if not _SAFE_ID.match(item_id):
        raise CatalogueError(f"{where}: id has characters MLflow refuses in a metric key")
    unknown = set(raw) - _ITEM_KEYS
    if unknown:
        raise CatalogueError(f"{where}: unknown fields {sorted(unknown)}")
    source = raw.get("source") or {}
    if not source.get("ref") or not source.get("quote"):
        raise CatalogueError(f"{where}: source needs 'ref' and 'quote'")
    kind = raw.get("kind")
    if kind not in KINDS:
        raise CatalogueError(f"{where}: kind {kind!r} not in {KINDS}")
    role = raw.get("role")
    if role not in ROLES:
        raise CatalogueError(f"{where}: role {role!r} not in {ROLES}")
    if role == "calibration" and not raw.get("calibrates"):
        raise CatalogueError(f"{where}: a calibration item must say what it calibrates")
    scoring_raw = raw.get("scoring") or {}
    rule = scoring_raw.get("rule")
    if rule not in RULES:
        raise CatalogueError(f"{where}: scoring rule {rule!r} not in {RULES}")
    params = {
        k: v for k, v in scoring_raw.items() if k not in {"rule", "tolerance", "zero_at", "reason"}
    }
    scoring = Scoring(
        rule=rule,
        tolerance=_tolerance(scoring_raw.get("tolerance"), f"{where}.scoring.tolerance"),
        zero_at=float(scoring_raw.get("zero_at", 3.0)),
        params=params,
        reason=str(scoring_raw.get("reason", "")),
    )
    if scoring.zero_at <= 1.0:
        raise CatalogueError(f"{where}: scoring.zero_at must exceed 1")
    range_raw = raw.get("range")
    value_range = None
    if range_raw is not None:
        if not isinstance(range_raw, list | tuple) or len(range_raw) != 2:
            raise CatalogueError(f"{where}: range must be [lo, hi] (null for an open end)")
        lo, hi = (_number(v, f"{where}.range") for v in range_raw)
        if lo is None and hi is None:
            raise CatalogueError(f"{where}: range open at both ends")
        if lo is not None and hi is not None and not lo < hi:
            raise CatalogueError(f"{where}: range needs lo < hi")
        value_range = (lo, hi)
    figure_raw = raw.get("figure_data")
    figure = None
    if figure_raw is not None:
        if not figure_raw.get("file", "").endswith(".csv"):
            raise CatalogueError(f"{where}: figure_data.file must name a .csv file")
        reducer = figure_raw.get("reducer")
        if reducer is not None and reducer not in REDUCERS:
            raise CatalogueError(f"{where}: reducer {reducer!r} not in {REDUCERS}")
        figure = FigureData(
            file=figure_raw["file"],
            datasets=tuple(figure_raw.get("datasets") or ()),
            reducer=reducer,
        )
    maps_to = raw.get("maps_to") or ()
    item = ReferenceItem(
        id=item_id,
        source_ref=str(source["ref"]),
        source_quote=str(source["quote"]).strip(),
        kind=kind,
        conditions=dict(raw.get("conditions") or {}),
        quantity=str(raw.get("quantity", "")),
        unit=str(raw.get("unit", "")),
        scoring=scoring,
        role=role,
        notes=str(raw.get("notes", "")).strip(),
        value=_number(raw.get("value"), f"{where}.value"),
        range=value_range,
        resolution=_number(raw.get("resolution"), f"{where}.resolution"),
        x_quantity=raw.get("x_quantity"),
        x_unit=raw.get("x_unit"),
        expected=raw.get("expected"),
        operands=raw.get("operands"),
        figure_data=figure,
        calibrates=raw.get("calibrates"),
        maps_to=tuple([maps_to] if isinstance(maps_to, str) else maps_to),
        tags=tuple(raw.get("tags") or ()),
        weight=float(raw.get("weight", 1.0)),
        file=file,
    )
    _check_rule_fields(item, where)
    return item


def _check_rule_fields(item: ReferenceItem, where: str) -> None:
    """Each rule's required fields (the rules themselves are in validate.scoring)."""
    rule = item.scoring.rule
    if not item.quantity:
        raise CatalogueError(f"{where}: quantity missing")
    if item.weight < 0:
        raise CatalogueError(f"{where}: negative weight")
    if rule in ("scalar",):
        has_ref = item.value is not None or (item.figure_data and item.figure_data.reducer)
        if not has_ref:
            raise CatalogueError(f"{where}: scalar rule needs a value or a figure reducer")
        if item.scoring.tolerance is None:
            raise CatalogueError(f"{where}: scalar rule needs a tolerance")
        tol = item.scoring.tolerance
        if tol.resolution_multiple is not None and item.resolution is None:
            raise CatalogueError(f"{where}: resolution_multiple tolerance without resolution")
    if rule in ("range", "range_set") and item.range is None:
        raise CatalogueError(f"{where}: {rule} rule needs a range")
    if rule == "trend" and item.expected not in ("increasing", "decreasing"):
        raise CatalogueError(f"{where}: trend rule needs expected: increasing|decreasing")
    if rule == "comparison":
        if item.scoring.params.get("op") not in (">", "<"):
            raise CatalogueError(f"{where}: comparison rule needs op '>' or '<'")
        if not item.expected or not item.operands or set(item.operands) != {"a", "b"}:
            raise CatalogueError(f"{where}: comparison needs 'expected' and operands a, b")
    if rule in CURVE_RULES and item.figure_data is None:
        raise CatalogueError(f"{where}: {rule} needs figure_data")
    if rule in CURVE_RULES and not item.x_quantity:
        raise CatalogueError(f"{where}: {rule} needs x_quantity")
    needs_tolerance = ("curve_sprague_geers", "curve_log_error", "pointwise")
    if rule in needs_tolerance and item.scoring.tolerance is None:
        raise CatalogueError(f"{where}: {rule} needs a tolerance")
    if rule in ("trend", "comparison") and item.figure_data is not None:
        raise CatalogueError(f"{where}: {rule} items are scored on simulated data only")
    if item.figure_data is not None and item.value is not None:
        raise CatalogueError(f"{where}: a figure item carries no value (the figure is lost)")
    if item.kind != "CLAIM" and item.value is None and item.range is None and not item.figure_data:
        raise CatalogueError(f"{where}: needs a value, a range or figure_data")
    if item.kind == "CLAIM" and not (item.value is not None or item.range or item.expected):
        raise CatalogueError(f"{where}: a claim needs a value, a range or 'expected'")
    if not (item.scoring.reason or (item.scoring.tolerance and item.scoring.tolerance.reason)):
        raise CatalogueError(f"{where}: scoring needs a reason (why this tolerance/rule)")


def load_catalogue_file(path: str | Path) -> list[ReferenceItem]:
    """Items of one catalogue YAML file (``part``, optional ``defaults``, ``items``)."""
    path = Path(path)
    with path.open(encoding="utf-8") as handle:
        data = yaml.load(handle, Loader=_YAML_LOADER)
    if not isinstance(data, Mapping) or "items" not in data:
        raise CatalogueError(f"{path.name}: expected a mapping with 'items'")
    defaults = data.get("defaults") or {}
    return [_build_item(_merge(defaults, raw), path.name) for raw in data["items"]]


def load_catalogue(directory: str | Path | None = None) -> Catalogue:
    """All items of ``directory/items/*.yaml`` (default: the packaged ``validation/``)."""
    root = Path(directory) if directory is not None else catalogue_dir()
    files = sorted((root / "items").glob("*.yaml"))
    if not files:
        raise CatalogueError(f"no catalogue files under {root / 'items'}")
    items: list[ReferenceItem] = []
    for path in files:
        items.extend(load_catalogue_file(path))
    return Catalogue(items)


# ----------------------------------------------------------------------------- digitised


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

    def sorted(self) -> Curve:
        order = np.argsort(self.x, kind="stable")
        return Curve(self.x[order], self.y[order])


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
            self,
            datasets=datasets,
            x_unit=x_unit or self.x_unit,
            y_unit=y_unit or self.y_unit,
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
    second_is_xy = (
        bool(second)
        and all(c.upper() in ("X", "Y") for c in second if c)
        and any(c for c in second)
    )
    if not first_numeric and second_is_xy:
        names = [first[i] or f"dataset{i // 2 + 1}" for i in range(0, len(second), 2)]
        body = rows[2:]
    elif not first_numeric:
        names = [name]
        body = rows[1:]
    else:
        names = [name]
        body = rows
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
        curve = Curve(np.array(xs), np.array(ys))
        if not (np.all(np.isfinite(curve.x)) and np.all(np.isfinite(curve.y))):
            raise ValueError(f"{path.name}: dataset {dataset!r} has non-finite values")
        datasets[dataset] = curve.sorted()
    if not datasets:
        raise ValueError(f"{path.name}: no data points")
    meta: dict[str, Any] = {}
    sidecar = path.with_name(path.stem + ".meta.yaml")
    if sidecar.exists():
        meta = yaml.load(sidecar.read_text(encoding="utf-8"), Loader=_YAML_LOADER) or {}
    return DigitisedFile(
        path=path,
        datasets=datasets,
        x_unit=meta.get("x_unit"),
        y_unit=meta.get("y_unit"),
        meta=meta,
    )


def load_digitised(directory: str | Path | None = None) -> dict[str, DigitisedFile]:
    """Every ``*.csv`` under ``directory`` (default: the packaged digitised dir), by file name."""
    root = Path(directory) if directory is not None else digitised_dir()
    if not root.is_dir():
        return {}
    return {path.name: read_wpd_csv(path) for path in sorted(root.glob("*.csv"))}


# ----------------------------------------------------------------------------- case labels

_LABEL = re.compile(
    r"^(?P<vehicle>[78])\s*(?P<road>[SU])(?P<span>[SM])"
    r"(?P<wheel>RFL|RFR|RRL|RRR|FL|FR|RL|RR)?\s*-\s*(?P<surface>[RBEI])$"
)
_SPAN_BRIDGE = {"S": "pc_18m", "M": "umeda_steel_40m"}
_SPAN_RUN_M = {"S": 18.8, "M": 40.4}


def parse_case_label(label: str) -> dict[str, Any]:
    """Conditions named by one of the paper's case codes (Section 4 nomenclature).

    ``7SSFR-R``: 7 DOF, SCR, short-span length as running distance, front-right wheel, rigid
    surface; ``8 UMRRL-B``: 8 DOF, UER, medium span, rear tandem's rear-left wheel, on the
    bridge; ``8 SM-E`` / ``7 US-I``: girder results (external / internal girder).

    Returns ``vehicle``, ``road``, ``bridge`` (``rigid`` for ``-R``), ``run_m`` [m] (the span
    length used as running distance), and ``wheel`` or ``girder_class``.
    The paper expands ``RRL`` as "Rear axle's Rear Right wheel"; the letters (and the FL/FR/RL/
    RR pattern) say rear-rear-left, which is what this returns (docs/architecture.md,
    Conventions: wheel ids).
    """
    match = _LABEL.match(label.strip().upper())
    if match is None:
        raise ValueError(f"not a case label of the paper: {label!r}")
    parts = match.groupdict()
    vehicle = "tno_7dof" if parts["vehicle"] == "7" else "dump_8dof"
    wheel = parts["wheel"]
    if wheel is not None:
        valid = (
            ("FL", "FR", "RL", "RR")
            if vehicle == "tno_7dof"
            else ("FL", "FR", "RFL", "RFR", "RRL", "RRR")
        )
        if wheel not in valid:
            raise ValueError(f"{label!r}: wheel {wheel} does not exist on {vehicle}")
    surface = parts["surface"]
    result: dict[str, Any] = {
        "vehicle": vehicle,
        "road": "scr" if parts["road"] == "S" else "uer",
        "bridge": "rigid" if surface == "R" else _SPAN_BRIDGE[parts["span"]],
        "run_m": _SPAN_RUN_M[parts["span"]],
    }
    if surface in ("R", "B"):
        if wheel is None:
            raise ValueError(f"{label!r}: a -R/-B label names a wheel")
        result["wheel"] = wheel
    else:
        if wheel is not None:
            raise ValueError(f"{label!r}: a girder label (-E/-I) names no wheel")
        result["girder_class"] = "external" if surface == "E" else "internal"
    return result


# ----------------------------------------------------------------------------- README


def _md_escape(text: str) -> str:
    from validate.text import md_escape

    return md_escape(text)


def render_readme_catalogue(
    catalogue: Catalogue, digitised: Mapping[str, DigitisedFile] | Iterable[str]
) -> str:
    """The generated block of validation/README.md: counts, every item, figure-data status.

    ``digitised``: the digitised files present (a :func:`load_digitised` mapping or names).
    """
    present = set(digitised.keys() if isinstance(digitised, Mapping) else digitised)
    lines = [README_BEGIN, "", f"**{len(catalogue)} items.**", ""]
    for title, by in (("kind", "kind"), ("role", "role"), ("scoring rule", "rule")):
        counts = catalogue.counts(by)
        lines.append(f"By {title}: " + ", ".join(f"{k} {v}" for k, v in counts.items()) + ".")
        lines.append("")
    lines += [
        "By source:",
        "",
        "| source | items | " + " | ".join(KINDS) + " |",
        "|---|---|---|---|---|---|",
    ]
    groups: dict[str, Counter] = {}
    for item in catalogue:
        groups.setdefault(item.source_group, Counter())[item.kind] += 1
    for group in sorted(groups, key=_group_sort_key):
        counts = groups[group]
        cells = [group, str(sum(counts.values()))] + [str(counts[kind]) for kind in KINDS]
        lines.append("| " + " | ".join(cells) + " |")
    lines += [
        "",
        "### Items",
        "",
        "| id | kind | role | quantity | reference | rule | source |",
        "|---|---|---|---|---|---|---|",
    ]
    for item in catalogue:
        cells = [
            f"`{item.id}`",
            item.kind,
            item.role,
            f"`{_md_escape(item.quantity)}`",
            _md_escape(item.reference_text()),
            item.scoring.rule,
            _md_escape(item.source_ref),
        ]
        lines.append("| " + " | ".join(cells) + " |")
    figure_items = [item for item in catalogue if item.is_figure_item]
    missing = [item for item in figure_items if item.figure_data.file not in present]
    lines += [
        "",
        "### Figure items and their digitised data",
        "",
        f"{len(figure_items)} figure items; {len(missing)} have no digitised data yet "
        f"(expected under `reference/digitised/`).",
        "",
        "| id | expected file | datasets | data |",
        "|---|---|---|---|",
    ]
    for item in figure_items:
        status = "present" if item.figure_data.file in present else "**no data yet**"
        datasets = ", ".join(item.figure_data.datasets) or "one curve"
        lines.append(f"| `{item.id}` | `{item.figure_data.file}` | {datasets} | {status} |")
    lines += ["", README_END]
    return "\n".join(lines) + "\n"


def _group_sort_key(group: str) -> tuple[int, float, str]:
    order = {"Section": 0, "Table": 1, "Fig.": 2, "Conclusion": 3}
    head, _, number = group.partition(" ")
    try:
        value = float(number)
    except ValueError:
        value = math.inf
    return order.get(head, 9), value, group


def readme_generated_block(readme_text: str) -> str:
    """The generated block of a README text (markers included); '' when absent."""
    start = readme_text.find(README_BEGIN)
    end = readme_text.find(README_END)
    if start < 0 or end < 0:
        return ""
    return readme_text[start : end + len(README_END)] + "\n"


def write_readme(directory: str | Path | None = None) -> Path:
    """Regenerate the catalogue block of ``directory/README.md`` from the data, in place."""
    root = Path(directory) if directory is not None else catalogue_dir()
    readme = root / "README.md"
    text = readme.read_text(encoding="utf-8") if readme.exists() else ""
    block = render_readme_catalogue(
        load_catalogue(root), load_digitised(root / "reference" / "digitised")
    )
    old = readme_generated_block(text)
    if old:
        text = text.replace(old.rstrip("\n"), block.rstrip("\n"))
    else:
        text = text.rstrip("\n") + "\n\n" + block
    readme.write_text(text, encoding="utf-8")
    return readme


def _main(argv: list[str] | None = None) -> int:
    import argparse

    parser = argparse.ArgumentParser(
        prog="python -m validate.reference", description=__doc__.split("\n")[0]
    )
    parser.add_argument(
        "--write-readme", action="store_true", help="regenerate validation/README.md"
    )
    parser.add_argument("--dir", default=None, help="validation directory (default: packaged)")
    args = parser.parse_args(argv)
    catalogue = load_catalogue(args.dir)
    if args.write_readme:
        print(f"wrote {write_readme(args.dir)}")
    for by in ("kind", "role", "source_group"):
        print(f"{by}: {catalogue.counts(by)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(_main())
