"""Deterministic shapes: values and slopes against their formulas, coverage, provenance."""

import numpy as np
import pytest

from vbisim.road import bump, ramp, sine, smooth, step


def _interior(x, kinks, dx):
    """Samples farther than 1.5 dx from every kink (central differences are exact there for
    piecewise-linear shapes)."""
    keep = np.ones(x.size, bool)
    for k in kinks:
        keep &= np.abs(x - k) > 1.5 * dx
    keep[[0, -1]] = False
    return keep


def test_smooth_is_zero_and_covers_the_range():
    p = smooth(-30.0, 70.0, dx=0.1)
    assert p.x_min == -30.0 and p.x_max == 70.0
    assert np.max(np.diff(p.x)) <= 0.1 + 1e-12
    assert np.all(p.left == 0) and np.all(p.right == 0)
    assert np.all(p.slope(np.linspace(-30, 70, 7), "left") == 0)
    assert p.meta["generator"] == "smooth"


def test_sine_values_slopes_and_right_phase():
    a, lam, dphi = 2e-3, 5.0, np.pi / 3
    p = sine(0.0, 50.0, amplitude_m=a, wavelength_m=lam, phase_right_rad=dphi, dx=0.01)
    k = 2 * np.pi / lam
    xq = np.array([0.0, 1.25, 3.3, 17.0, 49.9])
    # values at samples are exact; between samples linear interpolation errs by at most
    # a (k dx)^2 / 8 = 3e-7 m
    np.testing.assert_allclose(p.elevation(xq, "left"), a * np.sin(k * xq), atol=a * 2e-4)
    np.testing.assert_allclose(p.elevation(xq, "right"), a * np.sin(k * xq + dphi), atol=a * 2e-4)
    # central-difference slope errs by a k (k dx)^2 / 6 = 2.6e-5 relative
    inner = np.array([1.25, 3.3, 17.0, 30.0])
    np.testing.assert_allclose(p.slope(inner, "left"), a * k * np.cos(k * inner), atol=a * k * 1e-4)
    assert p.meta["phase_right_rad"] == dphi and p.meta["wavelength_m"] == lam


def test_sine_default_tracks_in_phase():
    p = sine(0.0, 20.0, amplitude_m=1e-3, wavelength_m=4.0)
    assert np.array_equal(p.left, p.right)


def test_ramp_values_and_slope():
    h, x0, x1, dx = 0.01, 25.0 / 3, 12.5, 0.05
    p = ramp(-5.0, 30.0, height_m=h, start_m=x0, end_m=x1, dx=dx)
    assert p.elevation(x0, "left") == pytest.approx(0.0, abs=1e-15)  # kink on the grid
    assert p.elevation(x1, "left") == pytest.approx(h, rel=1e-12)
    assert p.elevation(0.5 * (x0 + x1), "right") == pytest.approx(0.5 * h, rel=1e-12)
    assert np.all(p.elevation(np.array([-5.0, 0.0, x0 - 1]), "left") == 0)
    assert np.allclose(p.elevation(np.array([x1 + 0.5, 30.0]), "left"), h)
    inside = _interior(p.x, (x0, x1), dx) & (p.x > x0) & (p.x < x1)
    np.testing.assert_allclose(p.slope(p.x[inside], "left"), h / (x1 - x0), rtol=1e-9)
    flat = _interior(p.x, (x0, x1), dx) & ((p.x < x0) | (p.x > x1))
    np.testing.assert_allclose(p.slope(p.x[flat], "left"), 0.0, atol=1e-12)


def test_ramp_on_one_side_only():
    p = ramp(0.0, 10.0, height_m=0.02, start_m=2.0, end_m=4.0, sides="right")
    assert np.all(p.left == 0)
    assert p.elevation(10.0, "right") == pytest.approx(0.02)
    with pytest.raises(ValueError, match="sides"):
        ramp(0.0, 10.0, height_m=0.02, start_m=2.0, end_m=4.0, sides="middle")


def test_step_rises_over_rise_m():
    p = step(0.0, 10.0, height_m=0.03, position_m=4.0, rise_m=0.02, dx=0.1)
    assert p.elevation(4.0, "left") == pytest.approx(0.0, abs=1e-15)
    assert p.elevation(4.01, "left") == pytest.approx(0.015, rel=1e-9)
    assert p.elevation(4.02, "left") == pytest.approx(0.03, rel=1e-12)
    assert p.meta["generator"] == "step" and p.meta["rise_m"] == 0.02


def test_bump_values_and_slopes():
    h, length, s, dx = 0.05, 2.0, 10.0, 0.01
    p = bump(0.0, 20.0, height_m=h, length_m=length, start_m=s, dx=dx)
    assert p.elevation(s + length / 2, "left") == pytest.approx(h, rel=1e-12)
    assert p.elevation(s + length / 4, "left") == pytest.approx(h / 2, rel=1e-9)
    assert np.all(p.elevation(np.array([0.0, s, s + length, 19.0]), "left") == 0)
    x = np.array([s + 0.3, s + 0.5, s + 1.4])
    exact = 0.5 * h * 2 * np.pi / length * np.sin(2 * np.pi * (x - s) / length)
    # central differences: relative error (2 pi dx / l)^2 / 6 = 1.6e-4 of the peak slope
    np.testing.assert_allclose(p.slope(x, "left"), exact, atol=2e-4 * np.max(np.abs(exact)))
    dip = bump(0.0, 20.0, height_m=-h, length_m=length, start_m=s, sides="left")
    assert dip.elevation(s + 1.0, "left") == pytest.approx(-h)
    assert np.all(dip.right == 0)


@pytest.mark.parametrize(
    "make",
    [
        lambda: ramp(0.0, 5.0, height_m=0.01, start_m=3.0, end_m=2.0),
        lambda: bump(0.0, 5.0, height_m=0.01, length_m=0.0, start_m=1.0),
        lambda: sine(0.0, 5.0, amplitude_m=0.01, wavelength_m=-1.0),
        lambda: smooth(5.0, 5.0),
        lambda: smooth(0.0, 5.0, dx=0.0),
    ],
)
def test_bad_shape_arguments_are_refused(make):
    with pytest.raises(ValueError):
        make()


# -- closed-form evaluation (RoadProfile.shape) ---------------------------------------------


def test_sine_is_evaluated_exactly_between_coarse_samples():
    a, lam, dphi = 3e-3, 0.9, 0.4
    p = sine(-5.0, 20.0, amplitude_m=a, wavelength_m=lam, phase_right_rad=dphi, dx=0.25)
    k = 2 * np.pi / lam
    x = np.linspace(-5.0, 20.0, 4001)  # mostly between the 0.25 m samples
    np.testing.assert_allclose(p.elevation(x, "left"), a * np.sin(k * x), rtol=0, atol=a * 1e-13)
    np.testing.assert_allclose(
        p.slope(x, "right"), a * k * np.cos(k * x + dphi), rtol=0, atol=a * k * 1e-13
    )
    # the samples are the same closed form
    np.testing.assert_array_equal(p.left, a * np.sin(k * p.x))


def test_ramp_slope_is_exact_up_to_its_corners():
    h, x0, x1 = 0.01, 2.0, 2.3
    p = ramp(0.0, 5.0, height_m=h, start_m=x0, end_m=x1, dx=0.5)
    x = np.array([0.0, x0 - 1e-9, x0, x0 + 1e-9, 2.15, x1 - 1e-9, x1, 4.0])
    expected = np.array([0, 0, 1, 1, 1, 1, 0, 0]) * h / (x1 - x0)  # right derivative at kinks
    np.testing.assert_array_equal(p.slope(x, "left"), expected)
    assert p.elevation(2.15, "left") == pytest.approx(h / 2, rel=1e-12)
    one_side = ramp(0.0, 5.0, height_m=h, start_m=x0, end_m=x1, sides="left")
    assert np.all(one_side.slope(x, "right") == 0) and np.all(one_side.elevation(x, "right") == 0)


def test_step_and_bump_slopes_are_exact():
    p = step(0.0, 10.0, height_m=0.03, position_m=4.0, rise_m=0.02, dx=0.1)
    assert p.slope(4.01, "left") == pytest.approx(0.03 / 0.02, rel=1e-12)
    assert p.slope(4.5, "left") == 0.0
    h, length, s = 0.05, 2.0, 10.0
    b = bump(0.0, 20.0, height_m=h, length_m=length, start_m=s, dx=0.5)
    x = np.array([s + 0.3, s + 0.77, s + 1.4])
    exact = 0.5 * h * 2 * np.pi / length * np.sin(2 * np.pi * (x - s) / length)
    np.testing.assert_allclose(b.slope(x, "left"), exact, rtol=1e-12)


def test_shifted_shape_stays_exact_and_resampled_profile_is_sampled():
    import pickle

    a, lam = 1e-3, 1.3
    p = sine(0.0, 30.0, amplitude_m=a, wavelength_m=lam, dx=0.2).shifted(-7.0)
    x = np.linspace(-7.0, 23.0, 777)
    np.testing.assert_allclose(
        p.elevation(x, "left"), a * np.sin(2 * np.pi * (x + 7.0) / lam), atol=a * 1e-13
    )
    q = pickle.loads(pickle.dumps(p))  # crosses process boundaries (parallel case runs)
    np.testing.assert_array_equal(q.elevation(x, "left"), p.elevation(x, "left"))
    r = p.resampled(0.1)
    assert r.shape is None
    np.testing.assert_array_equal(r.elevation(r.x, "left"), np.interp(r.x, r.x, r.left))
    with pytest.raises(ValueError, match="side"):
        p.elevation(x, "middle")
