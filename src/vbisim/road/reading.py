"""Reading profile files a block of whole lines at a time, never whole.

A measured profile may be hundreds of megabytes; its readers (:mod:`vbisim.road.profile_io`)
take it block by block (:func:`text_blocks`, :data:`BLOCK_BYTES`), so that their memory
follows one block and the samples they keep (:class:`Samples`), not the file.

Text: every block passes the checks a whole file would: the file is a regular file (a FIFO
would block the reader, a device never ends), holds no NUL byte, is UTF-8 (an optional
byte-order mark at its start dropped) and has no control character but tab, line and form
feeds and carriage return. The blocks end at a line feed, so their ``str.splitlines`` lines
and line numbers are those of the whole text.

Rows: numpy's parser reads the runs of plain rows of numbers (:func:`fast_rows`); every line
it refuses goes to the line parser of the format, which names the line (:func:`pieces`).

Samples: :class:`Samples` checks every sample as it passes (x increasing, elevations within
+-:data:`MAX_ELEVATION_M`) and keeps those a window of the road needs.

A failed check raises :class:`ProfileFileError` naming the file and where the problem is,
without echoing it.
"""

from __future__ import annotations

import math
import os
import re
import stat
import warnings
from collections.abc import Iterator
from pathlib import Path
from typing import BinaryIO

import numpy as np

from vbisim.road.profile import RoadProfile

MAX_ELEVATION_M = 1.0
"""Largest elevation magnitude accepted [m] (as ``vbisim.road.dispatch.MAX_ELEVATION_M``)."""
BLOCK_BYTES = 4 * 2**20
"""Bytes read at a time [bytes] (a block ends at the next line feed after them)."""

#: C0 and C1 control characters but tab, line feed, vertical tab, form feed, carriage return.
_CONTROL = re.compile("[\x00-\x08\x0e-\x1f\x7f-\x9f]")
_BOM = b"\xef\xbb\xbf"
_NOT_REGULAR = (
    (stat.S_ISDIR, "a directory"),
    (stat.S_ISFIFO, "a FIFO"),
    (stat.S_ISCHR, "a character device"),
    (stat.S_ISBLK, "a block device"),
    (stat.S_ISSOCK, "a socket"),
)


class ProfileFileError(ValueError):
    """A road-profile file that cannot be read; the message names file, line and problem."""

    def __init__(self, path, problem: str, line: int | None = None):
        self.path = str(path)
        self.line = line
        self.problem = problem
        where = f"{Path(path).name} line {line}" if line is not None else f"{Path(path).name}"
        super().__init__(f"{where}: {problem}")


def _kind_problem(mode: int) -> str | None:
    for test, kind in _NOT_REGULAR:
        if test(mode):
            return f"is {kind}, not a regular file"
    return None if stat.S_ISREG(mode) else "is not a regular file"


def _os_problem(err: OSError) -> str:
    if isinstance(err, FileNotFoundError | NotADirectoryError):
        return "file not found"
    return f"cannot be read ({err.strerror or err})"


def file_problem(path) -> str | None:
    """Why ``path`` cannot be read as an input file, or None for a regular file.

    Looks at the file's status only (``os.stat``, following links) and never opens it, so a
    FIFO (named pipe) is not blocked on: ``"file not found"``, ``"is a FIFO, not a regular
    file"`` (likewise a directory, a character or block device, a socket) or ``"cannot be
    read (...)"``.
    """
    try:
        mode = os.stat(Path(path).expanduser()).st_mode
    except OSError as err:
        return _os_problem(err)
    return _kind_problem(mode)


def open_binary(path) -> BinaryIO:
    """``path`` opened for reading bytes, if it is a regular file; else
    :class:`ProfileFileError` (:func:`file_problem`'s reasons). The file is opened without
    blocking and checked on its descriptor, so a FIFO put in its place meanwhile is refused
    too, never waited on."""
    try:
        fd = os.open(Path(path).expanduser(), os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except OSError as err:
        raise ProfileFileError(path, _os_problem(err)) from None
    try:
        problem = _kind_problem(os.fstat(fd).st_mode)
        if problem is not None:
            raise ProfileFileError(path, problem)
        if hasattr(os, "set_blocking"):
            os.set_blocking(fd, True)
        return os.fdopen(fd, "rb")
    except BaseException:
        os.close(fd)
        raise


def _checked(path, data: bytes, byte_offset: int, char_offset: int) -> str:
    """``data`` (bytes from ``byte_offset`` of the file, ``char_offset`` characters of text
    before them) decoded, or :class:`ProfileFileError` saying where the first non-text byte
    or character is."""
    nul = data.find(b"\x00")
    if nul >= 0:
        raise ProfileFileError(path, f"is not a text file (NUL byte at offset {byte_offset + nul})")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as err:
        raise ProfileFileError(
            path,
            f"is not UTF-8 text (undecodable byte at offset {byte_offset + err.start}); "
            "save it as UTF-8",
        ) from None
    bad = _CONTROL.search(text)
    if bad is not None:
        raise ProfileFileError(
            path,
            f"is not a text file (control character U+{ord(bad.group()):04X} at char "
            f"{char_offset + bad.start()})",
        )
    return text


def decode_text(path, data: bytes) -> str:
    """``data`` (a whole file's bytes) as UTF-8 text, an optional BOM dropped, else
    :class:`ProfileFileError` saying where the first non-text byte is, without echoing it."""
    start = len(_BOM) if data.startswith(_BOM) else 0
    return _checked(path, data[start:], start, 0)


def text_blocks(path, block_bytes: int | None = None) -> Iterator[tuple[int, list[str]]]:
    """``(number of its first line, its lines)`` for each block of the text file ``path``.

    Lines as ``str.splitlines`` gives them, numbered from 1; each block holds whole lines of
    about ``block_bytes`` bytes (default :data:`BLOCK_BYTES`; a longer line is one block). Raises
    :class:`ProfileFileError` when ``path`` is not a regular file or not UTF-8 text, at the
    block where the problem is.
    """
    with open_binary(path) as fh:
        buf = bytearray(fh.read(len(_BOM)))
        byte_offset = len(_BOM) if buf == _BOM else 0
        if byte_offset:
            buf.clear()
        char_offset, line_no = 0, 1
        size = block_bytes or BLOCK_BYTES
        while True:
            chunk = fh.read(size)
            buf += chunk
            cut = buf.rfind(b"\n") + 1 if chunk else len(buf)
            if chunk and cut == 0:
                continue  # no line end yet: read on
            data = bytes(buf[:cut])
            del buf[:cut]
            if data:
                text = _checked(path, data, byte_offset, char_offset)
                lines = text.splitlines()
                yield line_no, lines
                byte_offset += len(data)
                char_offset += len(text)
                line_no += len(lines)
            if not chunk:
                return


def check_text(path, block_bytes: int | None = None) -> None:
    """Read ``path`` through, block by block (:func:`text_blocks`): a :class:`ProfileFileError`
    if it is not a regular UTF-8 text file."""
    for _ in text_blocks(path, block_bytes):
        pass


# -- rows of numbers -----------------------------------------------------------------------
#: Largest piece of a block parsed line by line when numpy's parser refuses it [lines].
SLOW_LINES = 512


def printable(raw: str, limit: int = 80) -> str:
    """A data line for an error message: stripped, cut to ``limit`` characters."""
    text = raw.strip()
    return text if len(text) <= limit else text[: limit - 3] + "..."


def parse_numbers(path, fields: list[str], line_no: int, what: str, raw: str) -> list[float]:
    try:
        values = [float(f) for f in fields]
    except ValueError:
        raise ProfileFileError(path, f"expected {what}, got {printable(raw)!r}", line_no) from None
    for f, v in zip(fields, values, strict=True):
        if not math.isfinite(v):
            raise ProfileFileError(path, f"non-finite value {f.strip()!r}", line_no)
    return values


def fast_rows(lines: list[str], ncols: int, delimiter: str | None) -> np.ndarray | None:
    """``lines`` as an ``(n, ncols)`` array when every one is a row of ``ncols`` finite numbers
    that numpy's parser reads, else None (then :func:`pieces` parses them one by one).

    numpy's parser takes a subset of what ``float`` does (no ``1_000``), and skips blank lines,
    which the row count catches; so a block it reads is one the line parser would read the
    same, and anything else goes to the line parser, which names the line.
    """
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # "input contained no data"
            rows = np.loadtxt(lines, delimiter=delimiter, comments=None, ndmin=2, dtype=float)
    except ValueError:
        return None
    if rows.shape != (len(lines), ncols) or not np.isfinite(rows).all():
        return None
    return rows


def pieces(lines: list[str], first: int, fast, slow):
    """``(rows, their line numbers, comments)`` of ``lines`` (numbered from ``first``) in file
    order: numpy's parser (``fast(lines)``) where it reads a run of lines, the line parser
    (``slow(lines, first)``, which raises naming the line) on pieces of at most
    :data:`SLOW_LINES` lines where it does not, so that a stray comment costs a piece of
    lines parsed in Python, not a block."""
    if not lines:
        return
    rows = fast(lines)
    if rows is not None:
        yield rows, np.arange(first, first + len(lines)), ()
    elif len(lines) <= SLOW_LINES:
        yield slow(lines, first)
    else:
        mid = len(lines) // 2
        yield from pieces(lines[:mid], first, fast, slow)
        yield from pieces(lines[mid:], first + mid, fast, slow)


# -- profile samples ------------------------------------------------------------------------
#: Samples kept beyond each end of a read window: the two that linear interpolation and the
#: central-difference slope (``numpy.gradient`` at a sample uses its neighbours) need there.
WINDOW_PAD = 2


class Samples:
    """The samples of a profile file as they stream past: checked, and kept where needed.

    :meth:`add` takes a block's x, left and right [m] and their line numbers; it notes the
    first x that does not increase and the first elevation beyond +-``MAX_ELEVATION_M`` on
    each track, and keeps the samples within ``window`` = ``(x_from, x_to)`` [m] and
    :data:`WINDOW_PAD` beyond each end of it (every sample without a window).
    :meth:`checked` raises what was noted, in the order a check of the whole file reports it,
    and returns the kept samples.
    """

    def __init__(self, path, window: tuple[float, float] | None):
        self.path = path
        self.window = None if window is None else (float(window[0]), float(window[1]))
        self.lo, self.hi = self.window or (-math.inf, math.inf)
        self.before = np.empty((0, 3))
        self.inside: list[np.ndarray] = []
        self.after: list[np.ndarray] = []
        self.n_after = self.n = 0
        self.first_x = self.last_x = self.last_line = None
        self.step_m = [math.inf, -math.inf]
        self.not_increasing: tuple | None = None
        self.outside: dict[str, tuple | None] = {"left": None, "right": None}

    def add(self, x: np.ndarray, left: np.ndarray, right: np.ndarray, lines: np.ndarray) -> None:
        if x.size == 0:
            return
        if self.last_x is None:
            self.first_x, xs, ls = float(x[0]), x, lines
        else:
            xs, ls = np.concatenate(([self.last_x], x)), np.concatenate(([self.last_line], lines))
        steps = np.diff(xs)
        if steps.size:
            self.step_m = [min(self.step_m[0], steps.min()), max(self.step_m[1], steps.max())]
            bad = np.flatnonzero(steps <= 0)
            if bad.size and self.not_increasing is None:
                i = int(bad[0]) + 1
                self.not_increasing = (xs[i], ls[i], xs[i - 1], ls[i - 1])
        for side, values in (("left", left), ("right", right)):
            bad = np.flatnonzero(~(np.abs(values) <= MAX_ELEVATION_M))
            if bad.size and self.outside[side] is None:
                self.outside[side] = (values[bad[0]], lines[bad[0]])
        self.n += x.size
        self.last_x, self.last_line = float(x[-1]), int(lines[-1])
        rows = np.column_stack((x, left, right))
        below, above = x < self.lo, x > self.hi
        if below.any():
            self.before = np.concatenate((self.before, rows[below]))[-WINDOW_PAD:]
        inside = ~(below | above)
        if inside.any():
            self.inside.append(rows if inside.all() else rows[inside])
        if above.any() and self.n_after < WINDOW_PAD:
            more = rows[above][: WINDOW_PAD - self.n_after]
            self.after.append(more)
            self.n_after += len(more)

    def checked(self) -> np.ndarray:
        """The kept samples as rows ``x, left, right`` [m], or the first problem noted."""
        if self.n < 2:
            raise ProfileFileError(self.path, f"needs at least 2 data rows, found {self.n}")
        if self.not_increasing is not None:
            x, line, prev, prev_line = self.not_increasing
            raise ProfileFileError(
                self.path,
                f"x = {float(x)!r} m does not increase (previous x = {float(prev)!r} m at line "
                f"{int(prev_line)})",
                int(line),
            )
        for side in ("left", "right"):
            if self.outside[side] is not None:
                value, line = self.outside[side]
                raise ProfileFileError(
                    self.path,
                    f"{side} elevation {float(value):.6g} m is outside +-{MAX_ELEVATION_M:g} m "
                    "(wrong unit, or an absolute level instead of a profile?)",
                    int(line),
                )
        return np.concatenate([self.before, *self.inside, *self.after])

    def meta(self) -> dict:
        """What the file holds beside the samples kept: its rows, its first and last x and
        its smallest and largest step [m], and the window read."""
        out = {
            "file_rows": self.n,
            "file_x_m": [self.first_x, self.last_x],
            "file_step_m": [float(v) for v in self.step_m],
        }
        if self.window is not None:
            out["window_m"] = list(self.window)
        return out


def samples_profile(samples: Samples, name: str, meta: dict) -> RoadProfile:
    rows = samples.checked()
    return RoadProfile(rows[:, 0], rows[:, 1], rows[:, 2], name, {**meta, **samples.meta()})
