"""make_profile: every road type from a parameter mapping, with the documented config keys."""

import numpy as np
import pytest

from vbisim.road import ProfileFileError, iso8608, make_profile, sine, write_csv

X0, X1 = -40.0, 120.0


@pytest.mark.parametrize(
    "params",
    [
        {"type": "smooth"},
        {"type": "sine", "amplitude_m": 0.002, "wavelength_m": 6.0, "phase_right_rad": np.pi},
        {"type": "ramp", "height_m": 0.01, "start_m": 10.0, "end_m": 20.0},
        {"type": "step", "height_m": 0.01, "position_m": 5.0, "sides": "left"},
        {"type": "bump", "height_m": 0.03, "length_m": 1.0, "start_m": 50.0},
        {"type": "iso8608", "iso_class": "B", "seed": 3},
        {"type": "iso8608", "gd_n0_m3": 1e-5, "iso_class": None, "seed": 3, "coherence": 0.0},
    ],
)
def test_every_type_covers_the_run_and_records_provenance(params):
    p = make_profile(params, X0, X1)
    p.require(X0, X1)
    assert np.all(np.isfinite(p.left)) and np.all(np.isfinite(p.right))
    assert p.meta["generator"] == params["type"]


def test_sine_keys_reach_the_generator():
    params = {
        "type": "sine",
        "amplitude_m": 0.002,
        "wavelength_m": 6.0,
        "phase_right_rad": np.pi / 2,
        "dx_m": 0.02,
        "name": "s",
    }
    p = make_profile(params, 0.0, 30.0)
    q = sine(0.0, 30.0, amplitude_m=0.002, wavelength_m=6.0, phase_right_rad=np.pi / 2, dx=0.02)
    assert np.array_equal(p.x, q.x) and np.array_equal(p.right, q.right) and p.name == "s"


def test_iso8608_through_the_dispatcher_equals_the_direct_call():
    p = make_profile({"type": "iso8608", "iso_class": "C", "seed": 9}, X0, X1)
    q = iso8608(X0, X1, iso_class="C", seed=9)
    assert np.array_equal(p.left, q.left) and np.array_equal(p.right, q.right)


def test_file_with_offset_and_coverage_check(tmp_path):
    src = sine(0.0, 100.0, amplitude_m=0.001, wavelength_m=8.0)
    path = write_csv(src, tmp_path / "measured.csv")
    p = make_profile({"type": "file", "path": str(path), "offset_m": -50.0}, -50.0, 50.0)
    assert p.x_min == pytest.approx(-50.0) and p.meta["offset_m"] == -50.0
    np.testing.assert_allclose(p.left, src.left, rtol=1e-10, atol=1e-15)
    with pytest.raises(ProfileFileError) as info:
        make_profile({"type": "file", "path": str(path)}, -10.0, 50.0)
    message = str(info.value)
    assert message.startswith("measured.csv: covers x = 0.000 .. 100.000 m")
    assert "needs -10.000 .. 50.000 m" in message
    erd = tmp_path / "measured.dat"
    erd.write_text(path.read_text())
    read = make_profile({"type": "file", "path": str(erd), "format": "csv"}, 0, 10)
    assert read.meta["format"] == "csv" and read.meta["file_x_m"] == [0.0, 100.0]


@pytest.mark.parametrize(
    ("params", "match"),
    [
        ({"type": "gravel"}, "road type must be one of"),
        ({}, "road type must be one of"),
        ({"type": "sine", "amplitude_m": 0.001}, r"needs \['wavelength_m'\]"),
        (
            {"type": "sine", "amplitude_m": 0.001, "wavelength_m": 5, "wavelenght_m": 5},
            "does not take",
        ),
        ({"type": "iso8608"}, "exactly one"),
        ({"type": "file"}, r"needs \['path'\]"),
    ],
)
def test_bad_parameters_are_refused(params, match):
    with pytest.raises(ValueError, match=match):
        make_profile(params, 0.0, 10.0)


def test_descriptive_keys_are_ignored_and_instantiation_keys_refused():
    p = make_profile({"type": "smooth", "description": "flat", "notes": "n"}, 0.0, 1.0)
    assert np.all(p.left == 0)
    for key in ("_target_", "_args_", "_partial_"):
        with pytest.raises(ValueError, match=key):
            make_profile({"type": "smooth", key: "os.system"}, 0.0, 1.0)


def test_command_line_strings_are_understood(tmp_path):
    # Hydra overrides arrive as strings: a numeric coherence and a digit channel index.
    p = make_profile({"type": "iso8608", "iso_class": "A", "coherence": "1"}, 0.0, 50.0)
    assert np.array_equal(p.left, p.right)
    with pytest.raises(ValueError, match=r"\[0, 1\]"):
        make_profile({"type": "iso8608", "iso_class": "A", "coherence": "2"}, 0.0, 50.0)
    erd = tmp_path / "three.erd"
    erd.write_text(
        "ERDFILEV2.00\n3, 2, -1, 1, 5, 1.0, 0,\nUNITSNAMm       m       m\nXUNITS  m\nEND\n"
        "0.1 0.2 0.3\n0.4 0.5 0.6\n"
    )
    q = make_profile(
        {"type": "file", "path": str(erd), "left_channel": "0", "right_channel": "2"}, 0.0, 1.0
    )
    np.testing.assert_array_equal(q.left, [0.1, 0.4])
    np.testing.assert_array_equal(q.right, [0.3, 0.6])


def test_file_resampled_to_dx_m_when_given(tmp_path):
    src = sine(0.0, 40.0, amplitude_m=0.001, wavelength_m=8.0, dx=0.1)
    path = write_csv(src, tmp_path / "m.csv")
    p = make_profile({"type": "file", "path": str(path), "dx_m": 0.025}, 0.0, 40.0)
    np.testing.assert_allclose(np.diff(p.x), 0.025, rtol=1e-9)
    # linear interpolation of 0.1 m samples errs by <= a (k dx)^2 / 8 = 7.7e-7 m
    np.testing.assert_allclose(p.left, 0.001 * np.sin(2 * np.pi * p.x / 8.0), atol=1e-6)
    with pytest.raises(ValueError, match="rise_m"):
        make_profile({"type": "step", "height_m": 0.01, "position_m": 1.0, "rise_m": 0}, 0, 5)
