"""A sine road from vbisim.road.sine is a sine: the trucks' steady wheel-load amplitudes equal
the frequency response of the same matrices within 0.2 % at any input frequency up to 20 Hz.

The road's elevation and slope under each wheel come from the closed form (RoadProfile.shape),
so the only approximation left is Newmark's: at dt = 0.25 ms its period error
(omega dt)^2 / 12 is below 0.01 % at 20 Hz. A 0.05 m sampled, linearly interpolated sine with
central-difference slopes loses 0.8 % (7-DOF) to 1.2 % (8-DOF) of the amplitude at 20 Hz.
"""

import warnings

import numpy as np
import pytest
from test_rigid_surface import frequency_response_loads, steady_amplitude

from vbisim.road import sine
from vbisim.road.profile import RoadProfile
from vbisim.solve import LiftOffWarning, Scenario, simulate
from vbisim.vehicle import build_vehicle

SPEED = 20.0  # [m/s]
AMPLITUDE = 0.002  # [m]
PHASE_RIGHT = 0.7  # [rad]: left and right out of phase, so roll and tramp are excited too
PERIODS = 20  # periods of the input over which the steady amplitude is read


def crossing(params, freq_hz, sampled=False):
    vehicle = build_vehicle(params)
    # The 7-DOF body modes have ~0.3 % damping (time constant ~28 s): 160 s of run-up lets
    # the start transient decay below 0.01 % before the amplitude is read.
    settle_s = 160.0 if vehicle.n_dof == 7 else 20.0
    sc = Scenario(
        speed_m_s=SPEED,
        approach_m=SPEED * (settle_s + PERIODS / freq_hz),
        run_m=SPEED * 1.0,
        dt_s=2.5e-4,
    )
    road = sine(
        *sc.road_range(vehicle.length_m),
        amplitude_m=AMPLITUDE,
        wavelength_m=SPEED / freq_hz,
        phase_right_rad=PHASE_RIGHT,
    )
    if sampled:
        road = RoadProfile(road.x, road.left, road.right, "sampled sine")
    with warnings.catch_warnings():
        # 2 mm at a body resonance can unload a wheel; the linear response is still the
        # reference being checked
        warnings.simplefilter("ignore", LiftOffWarning)
        res = simulate(vehicle, road, sc)
    omega = 2 * np.pi * freq_hz
    expected = frequency_response_loads(vehicle, AMPLITUDE, SPEED / freq_hz, PHASE_RIGHT, omega)
    got = np.array(
        [
            steady_amplitude(res.t_s, res.dynamic_load_N(w), omega, periods=PERIODS)
            for w in res.wheel_ids
        ]
    )
    return got, expected


@pytest.mark.parametrize("preset", ["tno_params", "dump_params"])
@pytest.mark.parametrize("freq_hz", [1.0, 12.0, 20.0])
def test_sine_road_wheel_loads_match_frequency_response(preset, freq_hz, request):
    got, expected = crossing(request.getfixturevalue(preset), freq_hz)
    np.testing.assert_allclose(got, expected, rtol=2e-3)


@pytest.mark.slow
@pytest.mark.parametrize("preset", ["tno_params", "dump_params"])
@pytest.mark.parametrize(
    "freq_hz",
    [
        0.5,
        1.5,
        2.0,
        3.0,
        4.0,
        5.0,
        6.0,
        8.0,
        9.0,
        10.0,
        11.0,
        13.0,
        14.0,
        15.0,
        16.0,
        17.0,
        18.0,
        19.0,
    ],
)
def test_sine_road_frequency_sweep(preset, freq_hz, request):
    got, expected = crossing(request.getfixturevalue(preset), freq_hz)
    np.testing.assert_allclose(got, expected, rtol=2e-3)


@pytest.mark.parametrize("preset", ["tno_params", "dump_params"])
def test_sampled_sine_road_falls_short_where_the_exact_one_does_not(preset, request):
    # the reason for the closed form: sampled every 0.05 m, a 1 m wavelength (20 Hz at 20 m/s)
    # loses more than 0.5 % of the wheel-load amplitude to the road sampling alone
    got, expected = crossing(request.getfixturevalue(preset), 20.0, sampled=True)
    assert np.all(got / expected - 1 < -5e-3)
