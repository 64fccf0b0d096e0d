"""Input files named by the config: present, UTF-8 text, not too large."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

from validate.errors import ConfigError


def check_files(cfg: Mapping) -> None:
    """Refuse input files that are missing, not UTF-8 text, or binary, naming the key and file
    (the road profile of ``road=file``, the reference directories of a case)."""
    road = cfg.get("road") or {}
    if road.get("type") == "file":
        path = road.get("path")
        if not path:
            raise ConfigError("road.path", path, "an existing CSV or ERD profile file")
        p = Path(str(path)).expanduser()
        if not p.is_file():
            why = "is a directory" if p.is_dir() else "file not found"
            raise ConfigError("road.path", str(path), "an existing CSV or ERD profile file", why)
        check_text_file("road.path", p)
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
    """Refuse ``path`` unless it is UTF-8 text (see ``vbisim.road.profile_io.decode_text``);
    the message names the key and the file and never echoes its bytes."""
    from vbisim.road.profile_io import ProfileFileError, decode_text

    try:
        size = path.stat().st_size
        if size > MAX_TEXT_FILE_BYTES:
            raise ConfigError(
                key,
                str(path),
                f"a text file <= {MAX_TEXT_FILE_BYTES / 2**20:g} MiB",
                f"{size / 2**20:.1f} MiB",
            )
        decode_text(path, path.read_bytes())
    except ProfileFileError as exc:
        raise ConfigError(key, str(path), "a UTF-8 text file", exc.problem) from None
    except OSError as exc:
        raise ConfigError(key, str(path), "a readable file", exc.strerror or str(exc)) from None
