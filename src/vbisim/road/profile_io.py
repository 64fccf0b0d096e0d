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
file, the line and the problem. A file that is not a regular file (a FIFO, a device, a
directory) or not UTF-8 text (binary content, another encoding) is refused, and no message
ever echoes bytes of it that are not printable text. Elevations must be finite and within
+-``MAX_ELEVATION_M`` (1 m) after unit conversion.

Files are read a block of lines at a time (:mod:`vbisim.road.reading`); numpy's parser reads
the plain data rows, the line parser the rest and every line numpy refuses, so the checks
and messages are those of a line-by-line reading. With ``window=(x_from, x_to)`` a reader
keeps only the samples that part of the road needs (a crossing reads a long measured
profile in memory proportional to its approach, run and exit, not to the file).
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from vbisim.road.profile import RoadProfile
from vbisim.road.reading import (
    MAX_ELEVATION_M,
    WINDOW_PAD,
    ProfileFileError,
    Samples,
    decode_text,
    fast_rows,
    parse_numbers,
    pieces,
    printable,
    samples_profile,
    text_blocks,
)

__all__ = [
    "CSV_HEADER",
    "LENGTH_UNITS_M",
    "MAX_ELEVATION_M",
    "PROFILE_FORMATS",
    "WINDOW_PAD",
    "ProfileFileError",
    "decode_text",
    "read_csv",
    "read_erd",
    "read_profile",
    "write_csv",
    "write_erd",
]

CSV_HEADER = ("x_m", "left_m", "right_m")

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


# -- CSV -----------------------------------------------------------------------------------
_CSV_ROW = f"3 numeric columns {','.join(CSV_HEADER)}"


def _content(lines: list[str], first: int, comments: list[str]):
    """``(index, line number, line, stripped)`` of the lines of a block that are neither blank
    nor comments; the comments' text goes to ``comments`` as they pass."""
    for i, raw in enumerate(lines):
        stripped = raw.strip()
        if stripped.startswith("#"):
            comments.append(stripped[1:].strip())
        elif stripped:
            yield i, first + i, raw, stripped


def _csv_header(path, lines: list[str], first: int, comments: list[str]) -> int | None:
    """Index in ``lines`` of the line after the header, or None if the block has none;
    comment lines before it go to ``comments``."""
    for i, line_no, raw, stripped in _content(lines, first, comments):
        if tuple(f.strip().lower() for f in stripped.split(",")) != CSV_HEADER:
            raise ProfileFileError(
                path,
                f"expected the header line {','.join(CSV_HEADER)!r}, got {printable(raw)!r}",
                line_no,
            )
        return i + 1
    return None


def _csv_lines(path, lines: list[str], first: int):
    """The data lines of a CSV block one by one: ``(rows, line numbers, comments)``."""
    rows, row_lines, comments = [], [], []
    for _, line_no, raw, stripped in _content(lines, first, comments):
        fields = [f.strip() for f in stripped.split(",")]
        if len(fields) != 3:
            raise ProfileFileError(path, f"expected {_CSV_ROW}, got {printable(raw)!r}", line_no)
        rows.append(parse_numbers(path, fields, line_no, _CSV_ROW, raw))
        row_lines.append(line_no)
    return np.array(rows, dtype=float).reshape(-1, 3), np.array(row_lines, dtype=np.int64), comments


def read_csv(path, name: str | None = None, window: tuple[float, float] | None = None):
    """Read a ``x_m,left_m,right_m`` CSV file (module docstring) into a profile [m].

    ``window`` = ``(x_from, x_to)`` [m] keeps only the samples that give the elevation and
    slope over ``[x_from, x_to]`` exactly as the whole file does (those within it and
    :data:`WINDOW_PAD` beyond each end): the file is read a block at a time
    (:func:`vbisim.road.reading.text_blocks`), so memory follows the samples kept. Every
    line is checked all the same. ``meta`` records the file's rows, first and last x and
    steps (``file_rows``, ``file_x_m``, ``file_step_m``) and the window.
    """
    path = Path(path)
    samples = Samples(path, window)
    comments: list[str] = []
    header_seen = False

    def fast(lines):
        return fast_rows(lines, 3, ",")

    def slow(lines, first):
        return _csv_lines(path, lines, first)

    for first, lines in text_blocks(path):
        start = 0
        if not header_seen:
            start = _csv_header(path, lines, first, comments)
            if start is None:
                continue
            header_seen = True
        for rows, row_lines, notes in pieces(lines[start:], first + start, fast, slow):
            comments.extend(notes)
            samples.add(rows[:, 0], rows[:, 1], rows[:, 2], row_lines)
    if not header_seen:
        raise ProfileFileError(path, f"empty file: no header line {','.join(CSV_HEADER)!r} found")
    if samples.n == 0:
        raise ProfileFileError(path, "no data rows after the header")
    meta = {"source": str(path), "format": "csv", "comments": comments}
    return samples_profile(samples, name or path.stem, meta)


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


class _ErdHeader:
    """The lines of an ERD file up to its ``END`` line, fed a block at a time, checked as
    they come (identification, format line), then the channels (:meth:`channels`)."""

    def __init__(self, path):
        self.path = path
        self.n_lines = 0
        self.fields: list[str] = []
        self.keywords: dict[str, str] = {}
        self.keyword_lines: dict[str, int] = {}

    def feed(self, lines: list[str], first: int) -> int | None:
        """Index in ``lines`` of the line after ``END``, or None if the header goes on."""
        path = self.path
        for i, raw in enumerate(lines):
            line_no = first + i
            self.n_lines = line_no
            if line_no == 1:
                if not raw.strip():
                    raise ProfileFileError(path, "empty file: no ERDFILEV2 identification line", 1)
                if not raw.strip().upper().startswith("ERDFILEV2"):
                    raise ProfileFileError(
                        path,
                        f"expected the ERD identification 'ERDFILEV2.00', got {printable(raw)!r}",
                        1,
                    )
            elif line_no == 2:
                self._format_line(raw)
            elif raw.strip().upper() == "END":
                return i + 1
            elif raw.strip():
                key, value = raw[:8].strip().upper(), raw[8:].strip()
                self.keywords[key] = value
                self.keyword_lines[key] = line_no
        return None

    def _format_line(self, raw: str) -> None:
        path = self.path
        fields = [f for f in (f.strip() for f in raw.split(",")) if f]
        if len(fields) < 6:
            raise ProfileFileError(
                path,
                "the format line needs at least 6 comma-separated numbers (channels, samples, "
                f"3 storage codes, sample interval), got {printable(raw)!r}",
                2,
            )
        fmt = parse_numbers(path, fields, 2, "numbers in the format line", raw)
        self.fields = fields
        self.nchan, self.npts, self.interval = int(fmt[0]), int(fmt[1]), fmt[5]
        self.x_first = fmt[6] if len(fmt) > 6 else 0.0
        if self.nchan < 1:
            raise ProfileFileError(path, f"number of channels must be >= 1, got {fields[0]}", 2)
        if not self.interval > 0:
            raise ProfileFileError(path, f"sample interval must be > 0, got {fields[5]}", 2)

    def unfinished(self) -> ProfileFileError:
        """The error of a file that ends before its ``END`` line."""
        if self.n_lines == 0:
            return ProfileFileError(self.path, "empty file: no ERDFILEV2 identification line", 1)
        if self.n_lines < 2:
            return ProfileFileError(self.path, "missing the format line (line 2)", 2)
        return ProfileFileError(self.path, "no END line closing the header", self.n_lines)

    def channels(self, left_channel, right_channel):
        """``(names, scales [m per unit], x_scale [m per unit], i_left, i_right)``."""
        path, nchan, keywords, where = self.path, self.nchan, self.keywords, self.keyword_lines
        names = keywords.get("SHORTNAM", "").split() or [f"ch{i + 1}" for i in range(nchan)]
        if len(names) != nchan:
            raise ProfileFileError(
                path, f"SHORTNAM lists {len(names)} names for {nchan} channels", where["SHORTNAM"]
            )
        if "UNITSNAM" not in keywords:
            raise ProfileFileError(path, "missing UNITSNAM line: elevation units unknown")
        units = keywords["UNITSNAM"].split()
        if len(units) != nchan:
            raise ProfileFileError(
                path, f"UNITSNAM lists {len(units)} units for {nchan} channels", where["UNITSNAM"]
            )
        if "XUNITS" not in keywords:
            raise ProfileFileError(path, "missing XUNITS line: distance unit unknown")
        x_scale = _unit_factor(path, keywords["XUNITS"], where["XUNITS"], "distance")
        scales = [_unit_factor(path, u, where["UNITSNAM"], "elevation") for u in units]
        i_left = _pick_channel(path, left_channel, names, nchan, "left")
        i_right = _pick_channel(path, right_channel, names, nchan, "right")
        return names, scales, x_scale, i_left, i_right


def _erd_lines(path, lines: list[str], first: int, nchan: int):
    """The data lines of an ERD block one by one: ``(rows, line numbers, ())``."""
    rows, row_lines = [], []
    what = f"{nchan} numeric value(s), one per channel"
    for line_no, raw in enumerate(lines, start=first):
        if not raw.strip():
            continue
        tokens = raw.replace(",", " ").split()
        if len(tokens) != nchan:
            raise ProfileFileError(path, f"expected {what}, got {printable(raw)!r}", line_no)
        rows.append(parse_numbers(path, tokens, line_no, what, raw))
        row_lines.append(line_no)
    return np.array(rows, dtype=float).reshape(-1, nchan), np.array(row_lines, dtype=np.int64), ()


def read_erd(
    path,
    *,
    left_channel: int | str | None = None,
    right_channel: int | str | None = None,
    name: str | None = None,
    window: tuple[float, float] | None = None,
) -> RoadProfile:
    """Read a text ERD profile file (module docstring) into a profile [m].

    ``left_channel``/``right_channel``: channel index (0-based; also as a digit string) or
    SHORTNAM name. By default
    a channel whose name contains "left"/"right" is used, else channels 0 and 1 of a
    two-channel file; a one-channel file gives identical tracks (recorded in ``meta``).
    ``window`` = ``(x_from, x_to)`` [m]: only the samples that part of the road needs are
    kept, as in :func:`read_csv`.
    """
    path = Path(path)
    head = _ErdHeader(path)
    samples = None
    n_rows = 0
    for first, lines in text_blocks(path):
        start = 0
        if samples is None:
            start = head.feed(lines, first)
            if start is None:
                continue
            names, scales, x_scale, i_left, i_right = head.channels(left_channel, right_channel)
            nchan = head.nchan
            samples = Samples(path, window)

            def fast(block, nchan=nchan):
                rows = fast_rows(block, nchan, None)
                if rows is None and "," in block[0]:
                    rows = fast_rows([ln.replace(",", " ") for ln in block], nchan, None)
                return rows

            def slow(block, first, nchan=nchan):
                return _erd_lines(path, block, first, nchan)

        for rows, row_lines, _ in pieces(lines[start:], first + start, fast, slow):
            index = np.arange(n_rows, n_rows + len(rows))
            n_rows += len(rows)
            x = (head.x_first + head.interval * index) * x_scale
            left = rows[:, i_left] * scales[i_left]
            right = rows[:, i_right] * scales[i_right]
            samples.add(x, left, right, row_lines)
    if samples is None:
        raise head.unfinished()
    if n_rows == 0:
        raise ProfileFileError(path, "no data after the END line")
    if head.npts > 0 and n_rows != head.npts:
        raise ProfileFileError(
            path, f"the format line announces {head.npts} samples but {n_rows} data rows follow"
        )
    meta = {
        "source": str(path),
        "format": "erd",
        "channels": names,
        "left_channel": names[i_left],
        "right_channel": names[i_right],
        "single_track_duplicated": i_left == i_right,
        "format_line": head.fields,
        "keywords": head.keywords,
    }
    return samples_profile(samples, name or head.keywords.get("TITLE") or path.stem, meta)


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

    ``options`` go to :func:`read_erd` (channel choice, ``name``, ``window``) or
    :func:`read_csv` (``name``, ``window``).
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
