"""What a reference item is (:class:`ReferenceItem`: one statement of the paper), and
:class:`Catalogue`, the queries over them; the YAML is read by :mod:`validate.reference.loading`."""

from __future__ import annotations

import fnmatch
import re
from collections import Counter
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from validate.keys import mlflow_key
from vbisim.signals import pearson
from vbisim.units import unit_label

KINDS = ("EXP", "ANAL", "MODEL", "CLAIM")
ROLES = ("calibration", "validation")
CURVE_RULES = ("curve_iso18571", "curve_sprague_geers", "curve_log_error", "pointwise")
RULES = ("scalar", "range", "range_set", "trend", "comparison", *CURVE_RULES)
#: How a figure item scored as a scalar reads its reference from a curve (docs/validation.md).
REDUCERS = {
    "mean_x": lambda c: float(np.mean(c.x)),
    "mean_y": lambda c: float(np.mean(c.y)),
    "rms_y": lambda c: float(np.sqrt(np.mean((c.y - np.mean(c.y)) ** 2))),
    "pearson_xy": lambda c: pearson(c.x, c.y),
    "mean_abs_rel_diff_xy": lambda c: float(np.mean(np.abs(c.y - c.x) / np.abs(c.x))),
    "weighted_mean_x": lambda c: float(np.sum(c.x * c.y) / np.sum(c.y)),
    "argmax_x": lambda c: float(c.x[int(np.argmax(c.y))]),
}
TOLERANCE_KEYS = ("abs", "rel", "resolution_multiple")

#: MLflow metric keys may contain letters, digits, ``_ - . /`` and space only.
_SAFE_ID = re.compile(r"^[A-Za-z0-9_\-./ ]+$")


class CatalogueError(ValueError):
    """A catalogue file or item is malformed (the message names the file and the item)."""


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
        return float(max(parts))  # the catalogue gives at least one part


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
        label = unit_label(self.unit)
        unit = f" {label}" if label else ""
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
        return all(
            key in self.conditions and _as_set(self.conditions[key]) & _as_set(wanted)
            for key, wanted in conditions.items()
        )


def _as_set(value) -> set[str]:
    return set(map(str, value)) if isinstance(value, list | tuple) else {str(value)}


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
        patterns = None if ids is None else list(ids)
        kinds = None if kind is None else ({kind} if isinstance(kind, str) else set(kind))
        any_tags, no_tags = set(tags_any or ()), set(tags_none or ())

        def keep(item: ReferenceItem) -> bool:
            tags = set(item.tags)
            return (
                (patterns is None or any(fnmatch.fnmatchcase(item.id, p) for p in patterns))
                and (kinds is None or item.kind in kinds)
                and (role is None or item.role == role)
                and (quantity is None or fnmatch.fnmatchcase(item.quantity, quantity))
                and (tags_any is None or bool(any_tags & tags))
                and not no_tags & tags
                and (figure is None or item.is_figure_item == figure)
                and item.matches(**conditions)
            )

        return Catalogue(item for item in self._items if keep(item))

    def counts(self, by: str) -> dict[str, int]:
        """Number of items per value of ``by`` (``kind``, ``role``, ``source_group``, ``rule``)."""
        if by == "rule":
            counter = Counter(item.scoring.rule for item in self._items)
        else:
            counter = Counter(str(getattr(item, by)) for item in self._items)
        return dict(sorted(counter.items()))
