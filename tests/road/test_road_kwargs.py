"""Every road type of ``make_profile``: each documented key accepted, an unknown one refused,
and elevations that are not finite or beyond +-1 m refused (python-control kwargs style)."""

import numpy as np
import pytest

from vbisim.road import dispatch, make_profile
from vbisim.road.dispatch import ROAD_TYPES, road_keys
from vbisim.road.profile import RoadProfile

VALUES = {  # a valid value for every key a road type takes
    "amplitude_m": 0.002,
    "wavelength_m": 6.0,
    "phase_right_rad": 0.3,
    "phase_left_rad": 0.1,
    "height_m": 0.01,
    "start_m": 1.0,
    "end_m": 3.0,
    "position_m": 2.0,
    "rise_m": 0.1,
    "length_m": 0.5,
    "sides": "left",
    "gd_n0_m3": 16e-6,
    "seed": 3,
    "waviness": 2.0,
    "n_min": 0.02,
    "n_max": 2.0,
    "coherence": 0.5,
    "track_width_m": 1.8,
    "period_m": 512.0,
    "format": "csv",
    "offset_m": 0.0,
}


@pytest.fixture
def csv_path(tmp_path):
    path = tmp_path / "p.csv"
    path.write_text("x_m,left_m,right_m\n" + "".join(f"{x},0.001,0\n" for x in range(-5, 30)))
    return path


def _params(kind, csv_path, keys):
    params = {"type": kind, "name": f"{kind} road", "dx_m": 0.05}
    for key in keys:
        params[key] = str(csv_path) if key == "path" else VALUES[key]
    return params


@pytest.mark.parametrize("kind", ROAD_TYPES)
def test_every_key_is_documented(kind):
    required, optional = road_keys(kind)
    for key in required + optional:
        assert f"``{key}``" in dispatch.__doc__, key


@pytest.mark.parametrize("kind", ROAD_TYPES)
def test_every_key_accepted_and_an_unknown_one_refused(kind, csv_path):
    required, optional = road_keys(kind)
    base = _params(kind, csv_path, required)
    if kind == "iso8608":
        base["iso_class"] = "A"
    assert isinstance(make_profile(base, 0.0, 20.0), RoadProfile)
    for key in optional:
        if kind == "iso8608" and key in ("gd_n0_m3", "iso_class"):
            continue  # exactly one of the two
        if kind == "file" and key in ("left_channel", "right_channel"):
            continue  # ERD only
        make_profile({**base, key: VALUES[key]}, 0.0, 20.0)
    for unknown in ("amplitud_m", "_target_", "seed" if kind != "iso8608" else "amplitude_m"):
        with pytest.raises(ValueError, match="does not take"):
            make_profile({**base, unknown: 1}, 0.0, 20.0)


@pytest.mark.parametrize(
    "params",
    [
        {"type": "sine", "amplitude_m": 2.0, "wavelength_m": 5.0},
        {"type": "ramp", "height_m": 1.5, "start_m": 1.0, "end_m": 2.0},
        {"type": "step", "height_m": -3.0, "position_m": 1.0},
        {"type": "bump", "height_m": 1e300, "length_m": 1.0, "start_m": 1.0},
    ],
)
def test_absurd_elevations_are_refused(params):
    with pytest.raises(ValueError, match=r"outside \+-1 m"):
        make_profile(params, 0.0, 10.0)


def test_elevation_limit_is_inclusive():
    p = make_profile({"type": "sine", "amplitude_m": 1.0, "wavelength_m": 5.0}, 0.0, 10.0)
    assert np.max(np.abs(p.left)) <= 1.0
