"""CSV and ERD files: round trips to the precision written, a hand-written ERD in the LTPP
layout, and malformed files whose errors name the file, the line and the problem."""

import numpy as np
import pytest

from vbisim.road import (
    ProfileFileError,
    RoadProfile,
    iso8608,
    read_csv,
    read_erd,
    read_profile,
    write_csv,
    write_erd,
)


@pytest.fixture
def rough():
    return iso8608(-20.0, 80.0, iso_class="C", seed=4, coherence=0.0, name="rough road")


def test_csv_round_trip_default_precision(tmp_path, rough):
    path = write_csv(rough, tmp_path / "road.csv")
    back = read_csv(path)
    # 12 significant digits written: relative error <= 5e-12 of each value
    np.testing.assert_allclose(back.x, rough.x, rtol=1e-11, atol=1e-11)
    scale = np.max(np.abs(rough.left))
    np.testing.assert_allclose(back.left, rough.left, rtol=1e-11, atol=1e-11 * scale)
    np.testing.assert_allclose(back.right, rough.right, rtol=1e-11, atol=1e-11 * scale)
    assert back.meta["format"] == "csv" and "road profile rough road" in back.meta["comments"]


def test_csv_round_trip_at_four_digits(tmp_path, rough):
    path = write_csv(rough, tmp_path / "coarse.csv", significant_digits=4)
    back = read_csv(path)
    # 4 significant digits: relative rounding error <= 5e-4 per value
    assert np.all(np.abs(back.left - rough.left) <= 5e-4 * np.abs(rough.left) + 1e-18)
    assert np.all(np.abs(back.x - rough.x) <= 5e-4 * np.abs(rough.x) + 1e-18)


def test_csv_non_uniform_grid_and_comments_anywhere(tmp_path):
    text = "# measured\n\nx_m, left_m , right_m\n0,0,0\n# mid comment\n0.5,0.001,-0.001\n2,0,0\n"
    (tmp_path / "n.csv").write_text(text)
    p = read_csv(tmp_path / "n.csv")
    np.testing.assert_array_equal(p.x, [0.0, 0.5, 2.0])
    assert p.right[1] == -0.001


@pytest.mark.parametrize("unit", ["mm", "m", "in", "ft"])
def test_erd_round_trip(tmp_path, rough, unit):
    path = write_erd(rough, tmp_path / "road.erd", elevation_unit=unit)
    back = read_erd(path)
    # 10 significant digits in the data, the interval and the start: x within ~1e-10 of the
    # length; elevations within 1e-9 relative
    np.testing.assert_allclose(back.x, rough.x, rtol=0, atol=1e-8)
    scale = np.max(np.abs(rough.left))
    np.testing.assert_allclose(back.left, rough.left, rtol=1e-9, atol=1e-9 * scale)
    np.testing.assert_allclose(back.right, rough.right, rtol=1e-9, atol=1e-9 * scale)
    assert back.name == "rough road"
    assert read_profile(path).x.size == rough.x.size


def test_erd_writer_refuses_non_uniform_spacing(tmp_path):
    p = RoadProfile([0.0, 1.0, 3.0], [0, 0, 0], [0, 0, 0])
    with pytest.raises(ValueError, match="uniform"):
        write_erd(p, tmp_path / "x.erd")
    write_erd(p.resampled(0.5), tmp_path / "x.erd")


LTPP_STYLE = """ERDFILEV2.00
      3,      5,     -1,      1,      5,       0.0250,      0.0,
TITLE   LTPP-like section
SHORTNAMLElev   CElev   RElev
UNITSNAMmm      mm      mm
XUNITS  m
DATE    11/Apr/1997

END
 0.0 9.0 0.0
 1.0 9.0 -1.0
 2.0 9.0 -2.0
 3.0 9.0 -3.0
 4.0 9.0 -4.0
"""


def test_erd_three_channels_by_name_and_units(tmp_path):
    path = tmp_path / "ltpp.erd"
    path.write_text(LTPP_STYLE)
    with pytest.raises(ProfileFileError, match="say which is the left track"):
        read_erd(path)
    p = read_erd(path, left_channel="LElev", right_channel=2)
    np.testing.assert_allclose(p.x, [0.0, 0.025, 0.05, 0.075, 0.1])
    np.testing.assert_allclose(p.left, [0.0, 1e-3, 2e-3, 3e-3, 4e-3])
    np.testing.assert_allclose(p.right, [0.0, -1e-3, -2e-3, -3e-3, -4e-3])
    assert p.name == "LTPP-like section" and p.meta["keywords"]["DATE"] == "11/Apr/1997"


def test_erd_in_feet_and_inches(tmp_path):
    text = "ERDFILEV2.00\n1, 3, -1, 1, 5, 0.5, 10,\nUNITSNAMin\nXUNITS  ft\nEND\n1\n2\n3\n"
    (tmp_path / "ft.erd").write_text(text)
    p = read_erd(tmp_path / "ft.erd")
    np.testing.assert_allclose(p.x, np.array([10.0, 10.5, 11.0]) * 0.3048)
    np.testing.assert_allclose(p.left, np.array([1.0, 2.0, 3.0]) * 0.0254)
    assert np.array_equal(p.left, p.right) and p.meta["single_track_duplicated"]


CSV_CASES = [
    ("", None, "empty file"),
    ("# only a comment\n", None, "no header line"),
    ("x,left,right\n0,0,0\n1,0,0\n", 1, "expected the header line 'x_m,left_m,right_m'"),
    ("x_m,left_m,right_m\n", None, "no data rows"),
    ("x_m,left_m,right_m\n0,0,0\n", None, "at least 2 data rows"),
    (
        "x_m,left_m,right_m\n0,0,0\nabc,1\n",
        3,
        "expected 3 numeric columns x_m,left_m,right_m, got 'abc,1'",
    ),
    ("x_m,left_m,right_m\n0,0,0\n1,0,zero\n", 3, "expected 3 numeric columns"),
    ("x_m,left_m,right_m\n0,0,0\n1,0,0,0\n", 3, "expected 3 numeric columns"),
    ("x_m,left_m,right_m\n0,0,0\n1,nan,0\n", 3, "non-finite value 'nan'"),
    ("x_m,left_m,right_m\n0,0,0\n1,0,inf\n", 3, "non-finite value 'inf'"),
    (
        "# c\nx_m,left_m,right_m\n0,0,0\n2,0,0\n# c\n1.5,0,0\n",
        6,
        "x = 1.5 m does not increase (previous x = 2.0 m at line 4)",
    ),
    ("x_m,left_m,right_m\n0,0,0\n0,0,0\n", 3, "does not increase"),
]


@pytest.mark.parametrize(("text", "line", "problem"), CSV_CASES)
def test_malformed_csv_names_file_line_and_problem(tmp_path, text, line, problem):
    path = tmp_path / "road.csv"
    path.write_text(text)
    with pytest.raises(ProfileFileError) as info:
        read_csv(path)
    message = str(info.value)
    where = f"road.csv line {line}: " if line is not None else "road.csv: "
    assert message.startswith(where), message
    assert problem in message, message
    assert isinstance(info.value, ValueError) and info.value.line == line


GOOD_HEAD = "ERDFILEV2.00\n2, 3, -1, 1, 5, 0.1, 0,\nUNITSNAMmm      mm\nXUNITS  m\nEND\n"
ERD_CASES = [
    ("", 1, "empty file"),
    ("ERD FILE\n", 1, "expected the ERD identification 'ERDFILEV2.00'"),
    ("ERDFILEV2.00\n", 2, "missing the format line"),
    ("ERDFILEV2.00\n2, 3, 0.1\nEND\n", 2, "at least 6 comma-separated numbers"),
    ("ERDFILEV2.00\n2, 3, -1, 1, 5, x, 0\nEND\n", 2, "expected numbers in the format line"),
    ("ERDFILEV2.00\n2, 3, -1, 1, 5, 0, 0\nEND\n", 2, "sample interval must be > 0"),
    (
        "ERDFILEV2.00\n2, 3, -1, 1, 5, 0.1, 0,\nUNITSNAMmm      mm\nXUNITS  m\n1 2\n",
        5,
        "no END line",
    ),
    ("ERDFILEV2.00\n2, 3, -1, 1, 5, 0.1, 0,\nXUNITS  m\nEND\n1 2\n", None, "missing UNITSNAM"),
    (
        "ERDFILEV2.00\n2, 3, -1, 1, 5, 0.1, 0,\nUNITSNAMmm      mm\nEND\n1 2\n",
        None,
        "missing XUNITS",
    ),
    (
        "ERDFILEV2.00\n2, 3, -1, 1, 5, 0.1, 0,\nUNITSNAMmm      furlong\nXUNITS  m\nEND\n",
        3,
        "unknown elevation unit 'furlong'",
    ),
    (
        "ERDFILEV2.00\n2, 3, -1, 1, 5, 0.1, 0,\nUNITSNAMmm\nXUNITS  m\nEND\n",
        3,
        "UNITSNAM lists 1 units for 2 channels",
    ),
    (GOOD_HEAD + "1 2\n3\n5 6\n", 7, "expected 2 numeric value(s), one per channel, got '3'"),
    (GOOD_HEAD + "1 2\n3 four\n5 6\n", 7, "expected 2 numeric value(s)"),
    (GOOD_HEAD + "1 2\n3 nan\n5 6\n", 7, "non-finite value 'nan'"),
    (GOOD_HEAD + "1 2\n3 4\n", None, "announces 3 samples but 2 data rows follow"),
    (GOOD_HEAD, None, "no data after the END line"),
]


@pytest.mark.parametrize(("text", "line", "problem"), ERD_CASES)
def test_malformed_erd_names_file_line_and_problem(tmp_path, text, line, problem):
    path = tmp_path / "road.erd"
    path.write_text(text)
    with pytest.raises(ProfileFileError) as info:
        read_erd(path)
    message = str(info.value)
    where = f"road.erd line {line}: " if line is not None else "road.erd: "
    assert message.startswith(where), message
    assert problem in message, message


def test_missing_file_and_unknown_format(tmp_path):
    with pytest.raises(ProfileFileError, match="nope.csv: file not found"):
        read_profile(tmp_path / "nope.csv")
    (tmp_path / "road.txt").write_text("x_m,left_m,right_m\n0,0,0\n1,0,0\n")
    with pytest.raises(ProfileFileError, match="unknown profile format"):
        read_profile(tmp_path / "road.txt")
    assert read_profile(tmp_path / "road.txt", format="csv").x_max == 1.0


def test_a_file_that_is_not_a_regular_file_is_refused_with_its_kind(tmp_path):
    """A FIFO is refused without waiting for a writer (it is opened without blocking and
    looked at before a byte is read), a device or a directory with what it is."""
    import os
    import threading

    fifo = tmp_path / "pipe.csv"
    os.mkfifo(fifo)
    raised: list[BaseException] = []

    def read():
        try:
            read_csv(fifo)
        except BaseException as exc:  # noqa: BLE001 - what the reader raised
            raised.append(exc)

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    reader.join(20)
    if reader.is_alive():
        with open(fifo, "w"):
            pass  # release the reader
        pytest.fail("read_csv waited on a FIFO")
    assert str(raised[0]) == "pipe.csv: is a FIFO, not a regular file"
    with pytest.raises(ProfileFileError, match=r"^zero: is a character device, not a regular"):
        read_profile("/dev/zero", format="csv")
    with pytest.raises(ProfileFileError, match=r"^road.erd: is a directory, not a regular file"):
        (tmp_path / "road.erd").mkdir()
        read_erd(tmp_path / "road.erd")
