"""``python -m validate.reference [--write-readme] [--dir DIR]``: catalogue counts, README."""

from __future__ import annotations

import validate.reference as reference
from validate.reference.loading import load_catalogue
from validate.reference.readme import write_readme


def _main(argv: list[str] | None = None) -> int:
    import argparse

    parser = argparse.ArgumentParser(
        prog="python -m validate.reference", description=reference.__doc__.split("\n")[0]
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
