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
- :func:`convert` (:func:`vbisim.units.convert`, re-exported) converts between the few
  units the catalogue uses.

Modules, one concept each: :mod:`~validate.reference.items` (items, catalogue queries),
:mod:`~validate.reference.loading` (reading and validating the YAML),
:mod:`~validate.reference.digitised` (WebPlotDigitizer curves),
:mod:`~validate.reference.labels` (case labels), :mod:`~validate.reference.readme` (the
README's generated block) and ``__main__`` (the command line). Import from the package.

Units: an item's ``value``/``range`` is in the item's ``unit`` exactly as the paper prints it
(kN, km/h, Hz, kN/m ...), so that the provenance stays readable; :func:`convert` takes a
simulated SI value to it. This module is plain Python: no Hydra, no MLflow.
"""

from validate.reference.digitised import Curve, DigitisedFile, load_digitised, read_wpd_csv
from validate.reference.items import (
    CURVE_RULES,
    KINDS,
    REDUCERS,
    ROLES,
    RULES,
    TOLERANCE_KEYS,
    Catalogue,
    CatalogueError,
    FigureData,
    ReferenceItem,
    Scoring,
    Tolerance,
)
from validate.reference.labels import parse_case_label
from validate.reference.loading import (
    catalogue_dir,
    digitised_dir,
    load_catalogue,
    load_catalogue_file,
    table4,
)
from validate.reference.readme import (
    README_BEGIN,
    README_END,
    readme_generated_block,
    render_readme_catalogue,
    write_readme,
)
from vbisim.units import convert

__all__ = [
    "table4",
    "CURVE_RULES",
    "KINDS",
    "README_BEGIN",
    "README_END",
    "REDUCERS",
    "ROLES",
    "RULES",
    "TOLERANCE_KEYS",
    "Catalogue",
    "CatalogueError",
    "Curve",
    "DigitisedFile",
    "FigureData",
    "ReferenceItem",
    "Scoring",
    "Tolerance",
    "catalogue_dir",
    "convert",
    "digitised_dir",
    "load_catalogue",
    "load_catalogue_file",
    "load_digitised",
    "parse_case_label",
    "read_wpd_csv",
    "readme_generated_block",
    "render_readme_catalogue",
    "write_readme",
]
