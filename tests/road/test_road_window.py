"""Profile files read a block at a time, keeping only the part of the road a crossing needs.

The part kept must give the elevation and slope the whole file gives over the window (the
solver sees no difference), every line outside it must still be checked, the messages must
not depend on where the blocks end, and the memory must follow the window, not the file.
"""

import tracemalloc

import numpy as np
import pytest

from vbisim.road import ProfileFileError, make_profile, read_csv, read_erd, reading, write_erd
from vbisim.road.profile import RoadProfile

LO, HI = 140.0, 190.0  # the window read [m]


@pytest.fixture(scope="module")
def measured() -> RoadProfile:
    """A 'measured' road: non-uniform x (jittered 0.1 m steps), mm-level elevations."""
    rng = np.random.default_rng(7)
    x = np.cumsum(rng.uniform(0.05, 0.15, 4000)) - 30.0
    return RoadProfile(x, rng.normal(0, 2e-3, x.size), rng.normal(0, 2e-3, x.size), "m")


@pytest.fixture(scope="module")
def csv_file(tmp_path_factory, measured) -> str:
    """The road as CSV, with a comment, a blank line and a row numpy's parser refuses
    (``1_0`` is a number for ``float``) inside, so both parsers are used."""
    rows = [
        ",".join(repr(float(v)) for v in row)
        for row in np.column_stack([measured.x, measured.left, measured.right])
    ]
    rows[1500] = rows[1500] + "\n# a note in the middle\n"
    rows[2500] = rows[2500][0] + "_" + rows[2500][1:]  # x ~ 220 m: "2_20.1..."
    rows[3000] = rows[3000] + "\n   "
    path = tmp_path_factory.mktemp("window") / "measured.csv"
    path.write_text("# measured\nx_m,left_m,right_m\n" + "\n".join(rows) + "\n")
    return str(path)


@pytest.fixture(params=[64, None], ids=["a row a block", "default blocks"])
def blocks(request, monkeypatch):
    if request.param is not None:
        monkeypatch.setattr(reading, "BLOCK_BYTES", request.param)
    return request.param


def _same_under_the_wheels(part: RoadProfile, whole: RoadProfile, lo: float, hi: float):
    x = np.linspace(lo, hi, 5001)
    for side in ("left", "right"):
        assert np.array_equal(part.elevation(x, side), whole.elevation(x, side))
        # numpy.gradient's formula at a sample uses its two neighbours only: equal to rounding
        np.testing.assert_allclose(part.slope(x, side), whole.slope(x, side), rtol=1e-12)


def test_a_window_keeps_only_its_samples_and_gives_the_whole_files_road(csv_file, blocks):
    whole = read_csv(csv_file)
    part = read_csv(csv_file, window=(LO, HI))
    inside = np.count_nonzero((whole.x >= LO) & (whole.x <= HI))
    assert part.x.size == inside + 2 * reading.WINDOW_PAD
    assert part.x[reading.WINDOW_PAD] >= LO > part.x[reading.WINDOW_PAD - 1]
    assert part.meta["file_rows"] == whole.x.size == 4000
    assert part.meta["file_x_m"] == [whole.x_min, whole.x_max]
    assert part.meta["comments"] == whole.meta["comments"] == ["measured", "a note in the middle"]
    _same_under_the_wheels(part, whole, LO, HI)


def test_the_block_size_changes_nothing(csv_file, monkeypatch):
    default = read_csv(csv_file)
    monkeypatch.setattr(reading, "BLOCK_BYTES", 100)
    small = read_csv(csv_file)
    assert np.array_equal(small.x, default.x) and np.array_equal(small.right, default.right)


@pytest.mark.parametrize("offset_m", [0.0, -100.0])
@pytest.mark.parametrize("dx_m", [None, 0.05, 0.3])
def test_make_profile_reads_the_crossing_as_the_whole_file_would(csv_file, offset_m, dx_m):
    params = {"type": "file", "path": csv_file, "offset_m": offset_m, "dx_m": dx_m}
    lo, hi = LO + offset_m, HI + offset_m
    part = make_profile(params, lo, hi)
    whole = read_csv(csv_file).shifted(offset_m)
    if dx_m is not None:
        whole = whole.resampled(dx_m)
        assert part.meta["resampled_dx_m"] == whole.meta["resampled_dx_m"]
    assert part.x.size < 0.2 * whole.x.size
    _same_under_the_wheels(part, whole, lo, hi)


def test_an_erd_window_gives_the_whole_files_road(tmp_path, measured, blocks):
    uniform = measured.resampled(0.1)
    path = write_erd(uniform, tmp_path / "m.erd")
    whole, part = read_erd(path), read_erd(path, window=(LO, HI))
    assert part.x.size < 0.2 * whole.x.size and part.meta["file_rows"] == whole.x.size
    _same_under_the_wheels(part, whole, LO, HI)
    part = make_profile({"type": "file", "path": str(path), "dx_m": 0.1}, LO, HI)
    assert part.x.size < 0.2 * whole.x.size  # on the file's own grid: not resampled
    _same_under_the_wheels(part, whole, LO, HI)


def _bad(csv_file, tmp_path, line_no: int, new: str) -> str:
    lines = open(csv_file).read().splitlines()
    lines[line_no - 1] = new.format(x=lines[line_no - 1].split(",")[0])
    path = tmp_path / "bad.csv"
    path.write_text("\n".join(lines) + "\n")
    return str(path)


@pytest.mark.parametrize(
    ("new", "problem"),
    [
        ("1e9,0,0", "does not increase (previous x = 1000000000.0 m at line 3500)"),
        ("{x},0.002,5", "right elevation 5 m is outside +-1 m"),
        ("{x},0.002", "expected 3 numeric columns"),
        ("{x},0.002,nan", "non-finite value 'nan'"),
        ("\x1b[2J", "control character U+001B"),
    ],
)
def test_every_line_beyond_the_window_is_still_checked(csv_file, tmp_path, blocks, new, problem):
    line_no = 3500  # x ~ 320 m, far beyond the window read
    path = _bad(csv_file, tmp_path, line_no, new)
    with pytest.raises(ProfileFileError) as whole:
        read_csv(path)
    with pytest.raises(ProfileFileError) as part:
        read_csv(path, window=(LO, HI))
    assert str(part.value) == str(whole.value) and problem in str(part.value)
    if "control" not in problem:
        assert part.value.line == line_no + (1 if "does not increase" in problem else 0)


def test_the_first_problem_of_the_file_is_reported_whatever_its_kind(csv_file, tmp_path):
    """A bad row is reported before an x that does not increase earlier in the file, as a
    reading of the whole file reports them (rows are parsed first, then the samples checked)."""
    lines = open(csv_file).read().splitlines()
    lines[99], lines[3599] = "1e9,0,0", "oops"
    path = tmp_path / "two.csv"
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(ProfileFileError, match=r"line 3600: expected 3 numeric columns"):
        read_csv(path, window=(LO, HI))


def test_memory_follows_the_window_not_the_file(tmp_path, monkeypatch):
    """A 5 MB profile read for a 100 m window allocates a small part of what its rows would
    take as arrays (24 bytes a row, 5.5 MB here); the whole file read takes more than that."""
    n = 230_000
    x = np.arange(n) * 0.01
    data = np.column_stack([x, np.full(n, 0.001), np.full(n, -0.001)])
    path = tmp_path / "long.csv"
    with path.open("w") as fh:
        fh.write("x_m,left_m,right_m\n")
        np.savetxt(fh, data, fmt="%.8g", delimiter=",")
    monkeypatch.setattr(reading, "BLOCK_BYTES", 64 * 1024)
    tracemalloc.start()
    part = read_csv(path, window=(1000.0, 1100.0))
    _, peak_part = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    tracemalloc.start()
    whole = read_csv(path)
    _, peak_whole = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert part.x.size == 10001 + 2 * reading.WINDOW_PAD and whole.x.size == n
    assert peak_part < 3e6 < 24 * n < peak_whole, (peak_part, peak_whole)
