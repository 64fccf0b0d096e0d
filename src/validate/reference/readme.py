"""The generated catalogue block of ``validation/README.md`` (counts, items, figure data)."""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterable, Mapping
from pathlib import Path

from validate.reference.digitised import DigitisedFile, load_digitised
from validate.reference.items import KINDS, Catalogue
from validate.reference.loading import catalogue_dir, load_catalogue
from validate.text import markdown_table

README_BEGIN = (
    "<!-- BEGIN CATALOGUE: generated from items/*.yaml by "
    "`python -m validate.reference --write-readme`; do not edit by hand -->"
)
README_END = "<!-- END CATALOGUE -->"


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
    groups: dict[str, Counter] = {}
    for item in catalogue:
        groups.setdefault(item.source_group, Counter())[item.kind] += 1
    by_source = [
        [group, sum(groups[group].values()), *(groups[group][kind] for kind in KINDS)]
        for group in sorted(groups, key=_group_sort_key)
    ]
    items = [
        [f"`{i.id}`", i.kind, i.role, f"`{i.quantity}`", i.reference_text(), i.scoring.rule]
        + [i.source_ref]
        for i in catalogue
    ]
    figure_items = [item for item in catalogue if item.is_figure_item]
    missing = [item for item in figure_items if item.figure_data.file not in present]
    figures = [
        [f"`{i.id}`", f"`{i.figure_data.file}`", ", ".join(i.figure_data.datasets) or "one curve"]
        + ["present" if i.figure_data.file in present else "**no data yet**"]
        for i in figure_items
    ]
    lines += [
        "By source:",
        "",
        markdown_table(["source", "items", *KINDS], by_source),
        "",
        "### Items",
        "",
        markdown_table(["id", "kind", "role", "quantity", "reference", "rule", "source"], items),
        "",
        "### Figure items and their digitised data",
        "",
        f"{len(figure_items)} figure items; {len(missing)} have no digitised data yet "
        f"(expected under `reference/digitised/`).",
        "",
        markdown_table(["id", "expected file", "datasets", "data"], figures),
    ]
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
