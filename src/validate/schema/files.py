"""Input files named by the config: present, regular files, UTF-8 text, not too large."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

from validate.errors import ConfigError

#: What ``road.path`` must name.
ROAD_FILE = "an existing regular CSV or ERD profile file"


def check_road_path(path) -> Path:
    """``road.path`` as a path, if it names a regular file; else :class:`ConfigError` with the
    reason (``vbisim.road.reading.file_problem`` never opens the file: a FIFO cannot block)."""
    from vbisim.road.reading import file_problem

    if not path:
        raise ConfigError("road.path", path, ROAD_FILE)
    p = Path(str(path)).expanduser()
    problem = file_problem(p)
    if problem is not None:
        raise ConfigError("road.path", str(path), ROAD_FILE, problem)
    return p


def check_files(cfg: Mapping) -> None:
    """Refuse input files (``road=file``'s profile, a case's reference directories) that are
    missing, not regular files or not UTF-8 text, naming the key and the file."""
    road = cfg.get("road") or {}
    if road.get("type") == "file":
        check_text_file("road.path", check_road_path(road.get("path")))
    case = cfg.get("case") or {}
    if isinstance(case, Mapping):
        for key in ("catalogue_dir", "digitised_dir"):
            folder = case.get(key)
            if folder in (None, ""):
                continue
            p = Path(str(folder)).expanduser()
            if not p.is_absolute() and key == "catalogue_dir":
                from validate.reference import catalogue_dir

                p = catalogue_dir() / p
            if not p.is_dir():
                raise ConfigError(f"case.{key}", str(folder), "an existing directory")
            for f in sorted(p.rglob("*")):
                if f.is_file() and f.suffix.lower() in (".yaml", ".yml", ".csv", ".md", ".txt"):
                    check_text_file(f"case.{key}", f)


MAX_TEXT_FILE_BYTES = 512 * 2**20
"""Largest input text file read [bytes]."""


def check_text_file(key: str, path: Path) -> None:
    """Refuse ``path`` unless it is a regular file of UTF-8 text (read a block at a time); the
    message names the key and the file and never echoes its bytes."""
    from vbisim.road.reading import ProfileFileError, check_text

    try:
        size = path.stat().st_size
        if size > MAX_TEXT_FILE_BYTES:
            raise ConfigError(
                key,
                str(path),
                f"a text file <= {MAX_TEXT_FILE_BYTES / 2**20:g} MiB",
                f"{size / 2**20:.1f} MiB",
            )
        check_text(path)
    except ProfileFileError as exc:
        raise ConfigError(key, str(path), "a regular UTF-8 text file", exc.problem) from None
    except OSError as exc:
        raise ConfigError(key, str(path), "a readable file", exc.strerror or str(exc)) from None
