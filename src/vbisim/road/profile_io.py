"""Reading and writing measured road profiles: CSV and ERD text files.

CSV (``.csv``)
    Comment lines start with ``#`` (anywhere); blank lines are skipped. The first other line
    is the header, exactly ``x_m,left_m,right_m`` (spaces around names allowed). Every data
    row holds three numbers: x [m] strictly increasing, left and right elevation [m],
    positive upward. The spacing may be non-uniform.

ERD (``.erd``, the text variant of the UMTRI ERD format read by RoadRuf and ProVAL)
    Header lines, then a line ``END``, then the numbers::

        ERDFILEV2.00
            2,   4001,     -1,      1,      5,     0.050000,     0.000000,
        TITLE   my road
        SHORTNAMLeft    Right
        UNITSNAMmm      mm
        XUNITS  m
        END
         0.1234 -0.5678
         ...

    Line 1 identifies the file (``ERDFILEV2``...). Line 2 is the comma-separated format
    line; this module uses field 1 (number of channels), field 2 (number of samples per
    channel, <= 0 for "count them"), field 6 (sample interval, in XUNITS) and field 7 (the
    abscissa of the first sample, in XUNITS; 0 if absent). The LTPP files carry -1 in field 7
    and the sources consulted do not say what that means there; such a file starts at
    x = -1 XUNITS here (shift it with ``offset_m`` in ``make_profile``). Fields 3-5 describe
    the storage
    layout; they are kept in ``meta`` but not interpreted: only text data in rows of one
    value per channel are supported (no binary ``.bin`` companion files). The writer puts
    ``-1, 1, 5`` there, the values of the text-format profile files distributed by the LTPP
    programme. The keyword lines have the keyword in columns 1-8 and the value after it;
    supported keywords: ``TITLE`` (profile name), ``SHORTNAM`` (channel names, one word each),
    ``UNITSNAM`` (elevation unit per channel), ``XUNITS`` (unit of the sample interval and
    start). Others (``LONGNAME``, ``GENNAME``, ``DATE``, ...) are kept in ``meta``. Units:
    ``m``, ``cm``, ``mm``, ``um``, ``ft``, ``in`` (and spelled-out forms ``meters``,
    ``feet``, ``inches`` ...).

Malformed files raise :class:`ProfileFileError` (a ``ValueError``) whose message names the
file, the line and the problem. A file that is not UTF-8 text (binary content, another
encoding) is refused before it is parsed, and no message ever echoes bytes of it that are
not printable text. Elevations must be finite and within +-``MAX_ELEVATION_M`` (1 m) after
unit conversion.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np

from vbisim.road.profile import RoadProfile

CSV_HEADER = ("x_m", "left_m", "right_m")
MAX_ELEVATION_M = 1.0
"""Largest elevation magnitude accepted [m] (as ``vbisim.road.dispatch.MAX_ELEVATION_M``)."""

LENGTH_UNITS_M = {
    "m": 1.0,
    "meter": 1.0,
    "meters": 1.0,
    "metre": 1.0,
    "metres": 1.0,
    "cm": 0.01,
    "mm": 1e-3,
    "um": 1e-6,
    "micron": 1e-6,
    "microns": 1e-6,
    "km": 1000.0,
    "ft": 0.3048,
    "feet": 0.3048,
    "foot": 0.3048,
    "in": 0.0254,
    "inch": 0.0254,
    "inches": 0.0254,
    "mi": 1609.344,
    "mile": 1609.344,
    "miles": 1609.344,
}
"""Length units accepted in ERD headers -> metres per unit (international foot and inch)."""


class ProfileFileError(ValueError):
    """A road-profile file that cannot be read; the message names file, line and problem."""

    def __init__(self, path, problem: str, line: int | None = None):
        self.path = str(path)
        self.line = line
        self.problem = problem
        where = f"{Path(path).name} line {line}" if line is not None else f"{Path(path).name}"
        super().__init__(f"{where}: {problem}")


def _read_lines(path: Path) -> list[str]:
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise ProfileFileError(path, "file not found") from None
    except IsADirectoryError:
        raise ProfileFileError(path, "is a directory, not a profile file") from None
    except OSError as err:
        raise ProfileFileError(path, f"cannot be read ({err.strerror or err})") from None
    return decode_text(path, data).splitlines()


def decode_text(path, data: bytes) -> str:
    """``data`` as UTF-8 text (an optional BOM dropped), else :class:`ProfileFileError`
    saying where the first non-text byte is, without echoing it."""
    nul = data.find(b"\x00")
    if nul >= 0:
        raise ProfileFileError(path, f"is not a text file (NUL byte at offset {nul})")
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as err:
        raise ProfileFileError(
            path, f"is not UTF-8 text (undecodable byte at offset {err.start}); save it as UTF-8"
        ) from None
    bad = next((i for i, ch in enumerate(text) if _is_control(ch)), None)
    if bad is not None:
        raise ProfileFileError(
            path, f"is not a text file (control character U+{ord(text[bad]):04X} at char {bad})"
        )
    return text


def _is_control(ch: str) -> bool:
    code = ord(ch)
    return (code < 32 and ch not in "\t\n\r\f\v") or 0x7F <= code < 0xA0


def _printable(raw: str, limit: int = 80) -> str:
    """A data line for an error message: stripped, cut to ``limit`` characters."""
    text = raw.strip()
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _check_elevations(path, values, lines, side: str) -> None:
    bad = np.flatnonzero(~(np.abs(np.asarray(values, float)) <= MAX_ELEVATION_M))
    if bad.size:
        i = int(bad[0])
        raise ProfileFileError(
            path,
            f"{side} elevation {float(values[i]):.6g} m is outside +-{MAX_ELEVATION_M:g} m "
            "(wrong unit, or an absolute level instead of a profile?)",
            lines[i] if lines is not None else None,
        )


def _checked_profile(path, x, left, right, lines, name, meta) -> RoadProfile:
    """Build the profile, turning non-increasing x into an error naming the line."""
    x = np.asarray(x, dtype=float)
    if x.size < 2:
        raise ProfileFileError(path, f"needs at least 2 data rows, found {x.size}")
    bad = np.flatnonzero(np.diff(x) <= 0)
    if bad.size:
        i = int(bad[0]) + 1
        raise ProfileFileError(
            path,
            f"x = {float(x[i])!r} m does not increase (previous x = {float(x[i - 1])!r} m at line "
            f"{lines[i - 1]})",
            lines[i],
        )
    _check_elevations(path, left, lines, "left")
    _check_elevations(path, right, lines, "right")
    return RoadProfile(x, np.asarray(left, float), np.asarray(right, float), name, meta)


def _parse_numbers(path, fields: list[str], line_no: int, what: str, raw: str) -> list[float]:
    try:
        values = [float(f) for f in fields]
    except ValueError:
        raise ProfileFileError(path, f"expected {what}, got {_printable(raw)!r}", line_no) from None
    for f, v in zip(fields, values, strict=True):
        if not math.isfinite(v):
            raise ProfileFileError(path, f"non-finite value {f.strip()!r}", line_no)
    return values


# -- CSV -----------------------------------------------------------------------------------
def read_csv(path, name: str | None = None) -> RoadProfile:
    """Read a ``x_m,left_m,right_m`` CSV file (module docstring) into a profile [m]."""
    path = Path(path)
    lines = _read_lines(path)
    header_seen = False
    rows: list[list[float]] = []
    row_lines: list[int] = []
    comments: list[str] = []
    for line_no, raw in enumerate(lines, start=1):
        stripped = raw.strip()
        if not stripped:
            continue
        if stripped.startswith("#"):
            comments.append(stripped[1:].strip())
            continue
        fields = [f.strip() for f in stripped.split(",")]
        if not header_seen:
            if tuple(f.lower() for f in fields) != CSV_HEADER:
                raise ProfileFileError(
                    path,
                    f"expected the header line {','.join(CSV_HEADER)!r}, got {_printable(raw)!r}",
                    line_no,
                )
            header_seen = True
            continue
        what = f"3 numeric columns {','.join(CSV_HEADER)}"
        if len(fields) != 3:
            raise ProfileFileError(path, f"expected {what}, got {_printable(raw)!r}", line_no)
        rows.append(_parse_numbers(path, fields, line_no, what, raw))
        row_lines.append(line_no)
    if not header_seen:
        raise ProfileFileError(path, f"empty file: no header line {','.join(CSV_HEADER)!r} found")
    if not rows:
        raise ProfileFileError(path, "no data rows after the header")
    data = np.array(rows)
    meta = {"source": str(path), "format": "csv", "comments": comments}
    return _checked_profile(
        path, data[:, 0], data[:, 1], data[:, 2], row_lines, name or path.stem, meta
    )


def write_csv(
    profile: RoadProfile, path, *, significant_digits: int = 12, comments: tuple[str, ...] = ()
) -> Path:
    """Write ``profile`` as ``x_m,left_m,right_m`` CSV [m] with ``significant_digits``
    significant digits; ``comments`` become ``#`` lines after a line naming the profile."""
    path = Path(path)
    fmt = f"%.{int(significant_digits)}g"
    head = [f"# road profile {profile.name}".rstrip(), *(f"# {c}" for c in comments)]
    with path.open("w", encoding="utf-8", newline="\n") as fh:
        fh.write("\n".join(head) + "\n" + ",".join(CSV_HEADER) + "\n")
        np.savetxt(
            fh, np.column_stack([profile.x, profile.left, profile.right]), fmt=fmt, delimiter=","
        )
    return path


# -- ERD -----------------------------------------------------------------------------------
def _unit_factor(path, unit: str, line_no: int, what: str) -> float:
    key = unit.strip().lower().replace("µ", "u")
    if key not in LENGTH_UNITS_M:
        raise ProfileFileError(
            path,
            f"unknown {what} unit {unit!r} (supported: {', '.join(sorted(LENGTH_UNITS_M))})",
            line_no,
        )
    return LENGTH_UNITS_M[key]


def _pick_channel(path, choice, names: list[str], nchan: int, side: str) -> int:
    if isinstance(choice, (int, np.integer)):
        if not 0 <= int(choice) < nchan:
            raise ProfileFileError(
                path, f"{side}_channel = {choice} but the file has {nchan} channel(s)"
            )
        return int(choice)
    if isinstance(choice, str):
        matches = [i for i, nm in enumerate(names) if nm.lower() == choice.lower()]
        if not matches and choice.strip().isdigit():
            return _pick_channel(path, int(choice), names, nchan, side)
        if len(matches) != 1:
            raise ProfileFileError(
                path, f"{side}_channel {choice!r} not found in SHORTNAM channels {names}"
            )
        return matches[0]
    if nchan == 1:
        return 0
    guess = [i for i, nm in enumerate(names) if side in nm.lower()]
    if len(guess) == 1:
        return guess[0]
    if nchan == 2:
        return 0 if side == "left" else 1
    raise ProfileFileError(
        path,
        f"{nchan} channels {names}: say which is the {side} track ({side}_channel = index "
        "or SHORTNAM name)",
    )


def read_erd(
    path,
    *,
    left_channel: int | str | None = None,
    right_channel: int | str | None = None,
    name: str | None = None,
) -> RoadProfile:
    """Read a text ERD profile file (module docstring) into a profile [m].

    ``left_channel``/``right_channel``: channel index (0-based; also as a digit string) or
    SHORTNAM name. By default
    a channel whose name contains "left"/"right" is used, else channels 0 and 1 of a
    two-channel file; a one-channel file gives identical tracks (recorded in ``meta``).
    """
    path = Path(path)
    lines = _read_lines(path)
    if not lines or not lines[0].strip():
        raise ProfileFileError(path, "empty file: no ERDFILEV2 identification line", 1)
    if not lines[0].strip().upper().startswith("ERDFILEV2"):
        raise ProfileFileError(
            path, f"expected the ERD identification 'ERDFILEV2.00', got {_printable(lines[0])!r}", 1
        )
    if len(lines) < 2:
        raise ProfileFileError(path, "missing the format line (line 2)", 2)
    fields = [f.strip() for f in lines[1].split(",")]
    fields = [f for f in fields if f]
    if len(fields) < 6:
        raise ProfileFileError(
            path,
            "the format line needs at least 6 comma-separated numbers (channels, samples, "
            f"3 storage codes, sample interval), got {_printable(lines[1])!r}",
            2,
        )
    fmt = _parse_numbers(path, fields, 2, "numbers in the format line", lines[1])
    nchan, npts, interval = int(fmt[0]), int(fmt[1]), fmt[5]
    x_first = fmt[6] if len(fmt) > 6 else 0.0
    if nchan < 1:
        raise ProfileFileError(path, f"number of channels must be >= 1, got {fields[0]}", 2)
    if not interval > 0:
        raise ProfileFileError(path, f"sample interval must be > 0, got {fields[5]}", 2)

    keywords: dict[str, str] = {}
    keyword_lines: dict[str, int] = {}
    end_line = None
    for line_no, raw in enumerate(lines[2:], start=3):
        if raw.strip().upper() == "END":
            end_line = line_no
            break
        if not raw.strip():
            continue
        key, value = raw[:8].strip().upper(), raw[8:].strip()
        keywords[key] = value
        keyword_lines[key] = line_no
    if end_line is None:
        raise ProfileFileError(path, "no END line closing the header", len(lines))

    names = keywords.get("SHORTNAM", "").split() or [f"ch{i + 1}" for i in range(nchan)]
    if len(names) != nchan:
        raise ProfileFileError(
            path,
            f"SHORTNAM lists {len(names)} names for {nchan} channels",
            keyword_lines["SHORTNAM"],
        )
    if "UNITSNAM" not in keywords:
        raise ProfileFileError(path, "missing UNITSNAM line: elevation units unknown")
    units = keywords["UNITSNAM"].split()
    if len(units) != nchan:
        raise ProfileFileError(
            path,
            f"UNITSNAM lists {len(units)} units for {nchan} channels",
            keyword_lines["UNITSNAM"],
        )
    if "XUNITS" not in keywords:
        raise ProfileFileError(path, "missing XUNITS line: distance unit unknown")
    x_scale = _unit_factor(path, keywords["XUNITS"], keyword_lines["XUNITS"], "distance")
    scales = [_unit_factor(path, u, keyword_lines["UNITSNAM"], "elevation") for u in units]

    i_left = _pick_channel(path, left_channel, names, nchan, "left")
    i_right = _pick_channel(path, right_channel, names, nchan, "right")

    rows: list[list[float]] = []
    row_lines: list[int] = []
    for line_no, raw in enumerate(lines[end_line:], start=end_line + 1):
        if not raw.strip():
            continue
        row_lines.append(line_no)
        tokens = raw.replace(",", " ").split()
        what = f"{nchan} numeric value(s), one per channel"
        if len(tokens) != nchan:
            raise ProfileFileError(path, f"expected {what}, got {_printable(raw)!r}", line_no)
        rows.append(_parse_numbers(path, tokens, line_no, what, raw))
    if not rows:
        raise ProfileFileError(path, "no data after the END line")
    if npts > 0 and len(rows) != npts:
        raise ProfileFileError(
            path, f"the format line announces {npts} samples but {len(rows)} data rows follow"
        )
    data = np.array(rows)
    x = (x_first + interval * np.arange(len(rows))) * x_scale
    left = data[:, i_left] * scales[i_left]
    right = data[:, i_right] * scales[i_right]
    _check_elevations(path, left, row_lines, "left")
    _check_elevations(path, right, row_lines, "right")
    meta = {
        "source": str(path),
        "format": "erd",
        "channels": names,
        "left_channel": names[i_left],
        "right_channel": names[i_right],
        "single_track_duplicated": i_left == i_right,
        "format_line": fields,
        "keywords": keywords,
    }
    title = keywords.get("TITLE") or path.stem
    return RoadProfile(x, left, right, name or title, meta)


def write_erd(
    profile: RoadProfile,
    path,
    *,
    elevation_unit: str = "mm",
    significant_digits: int = 10,
    title: str | None = None,
    rtol_uniform: float = 1e-6,
) -> Path:
    """Write ``profile`` as a two-channel text ERD file (module docstring).

    ERD stores a uniform sample interval, so ``profile.x`` must be uniformly spaced (relative
    deviation below ``rtol_uniform``); resample first otherwise (``profile.resampled``).
    Elevations are written in ``elevation_unit`` (any unit of :data:`LENGTH_UNITS_M`),
    distances in metres.
    """
    path = Path(path)
    if not profile.is_uniform(rtol_uniform):
        raise ValueError(
            "ERD needs a uniform sample interval; this profile's spacing varies "
            "(use profile.resampled(dx) first)"
        )
    unit = elevation_unit.strip().lower()
    if unit not in LENGTH_UNITS_M:
        raise ValueError(f"unknown elevation unit {elevation_unit!r}")
    scale = LENGTH_UNITS_M[unit]
    label = re.sub(r"\s+", " ", title or profile.name or "road profile").strip()
    n = profile.x.size
    g = int(significant_digits)
    header = [
        "ERDFILEV2.00",
        f"{2:6d},{n:8d},{-1:7d},{1:7d},{5:7d}, {profile.dx:.{g}g}, {profile.x_min:.{g}g},",
        f"TITLE   {label}",
        f"SHORTNAM{'Left':<8}{'Right':<8}",
        f"UNITSNAM{unit:<8}{unit:<8}",
        "XUNITS  m",
        "END",
    ]
    with path.open("w", encoding="utf-8", newline="\n") as fh:
        fh.write("\n".join(header) + "\n")
        np.savetxt(fh, np.column_stack([profile.left, profile.right]) / scale, fmt=f"%.{g}g")
    return path


# -- dispatch ------------------------------------------------------------------------------
PROFILE_FORMATS = {".csv": "csv", ".erd": "erd"}


def read_profile(path, format: str | None = None, **options) -> RoadProfile:
    """Read a profile file, CSV or ERD by extension (``.csv``/``.erd``) or ``format``.

    ``options`` go to :func:`read_erd` (channel choice) or :func:`read_csv` (``name``).
    """
    path = Path(path)
    fmt = (format or PROFILE_FORMATS.get(path.suffix.lower(), "")).lower()
    if fmt == "csv":
        return read_csv(path, **options)
    if fmt == "erd":
        return read_erd(path, **options)
    raise ProfileFileError(
        path,
        f"unknown profile format {format or path.suffix!r}: use a .csv or .erd file or "
        "format='csv'/'erd'",
    )
