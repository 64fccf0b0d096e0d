"""Reference data of the validation suite: the item catalogue and digitised figure curves.

The catalogue (``validation/items/*.yaml``) holds one :class:`ReferenceItem` per numeric
statement of Kawatani & Kim (2001): Tables 2-4, the numbers and stated trends of the text, and
one item per figure panel whose curves were lost with the figures; those point at a
WebPlotDigitizer CSV export expected under ``validation/reference/digitised/``. An item's
``value``/``range`` is in its ``unit`` exactly as the paper prints it, so that the provenance
stays readable; :func:`convert` takes a simulated SI value to it.
"""

from validate.reference.digitised import Curve, DigitisedFile, load_digitised, read_wpd_csv
from validate.reference.items import (
    CURVE_RULES,
    KINDS,
    ROLES,
    Catalogue,
    CatalogueError,
    ReferenceItem,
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
    readme_generated_block,
    render_readme_catalogue,
    write_readme,
)
from vbisim.units import convert

__all__ = [
    "CURVE_RULES",
    "KINDS",
    "ROLES",
    "Catalogue",
    "CatalogueError",
    "Curve",
    "DigitisedFile",
    "ReferenceItem",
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
    "table4",
    "write_readme",
]
