"""Time-step advice and the automatic step (vbisim.solve.timestep; issue 10, "The time-step
check becomes advice")."""

import math

import numpy as np
import pytest

from vbisim.bridge.simple_beam import build_simple_beam
from vbisim.road import make_profile
from vbisim.solve.timestep import (
    NICE_MANTISSAS,
    TimeStepError,
    auto_time_step,
    is_unconditionally_stable,
    road_content_hz,
    stability_limit_s,
    time_step_advice,
)

BEAM = {
    "model": "simple_beam",
    "span_m": 25.0,
    "EI_Nm2": 3.5e10 * 1.3901,
    "mass_per_m_kg": 18358.0,
    "damping_ratio": 0.0,
    "n_modes": 40,
}


@pytest.fixture(scope="module")
def beam():
    return build_simple_beam(BEAM)


def test_average_acceleration_never_refused(beam):
    """A step far too coarse for mode 40 (tens of kHz) is advice, not an error."""
    advice = time_step_advice(1e-3, [1.0], ["bounce"], beam, beta=0.25, gamma=0.5)
    f = beam.freq_hz
    expected = [k + 1 for k in range(f.size) if f[k] > 1.0 / (20 * 1e-3)]
    assert [int(label.split()[-1]) for label, _ in advice.under_resolved] == expected
    assert "lose accuracy" in advice.message and "bridge mode" in advice.message


def test_static_share_of_the_simple_beam_is_the_closed_form(beam):
    """Midspan flexibility of a simple beam: mode k (odd) contributes 2/(L m w_k^2) sin^2 ...;
    the share of modes above a cut-off equals sum_{odd k > K} k^-4 / sum_{odd k} k^-4."""
    f = beam.freq_hz
    dt = 1.0 / (20 * 0.5 * (f[2] + f[3]))  # resolves modes 1-3, not 4..40
    advice = time_step_advice(dt, [], [], beam)
    odd = np.arange(1, 41, 2, dtype=float)
    expected = np.sum(odd[odd > 3] ** -4) / np.sum(odd**-4)
    assert advice.static_share == pytest.approx(expected, rel=1e-6)


def test_resolved_step_gives_no_message(beam):
    advice = time_step_advice(1e-6, [1.0], ["bounce"], beam)
    assert advice.under_resolved == [] and advice.message == ""


def test_conditionally_stable_rule_beyond_its_limit_is_refused(beam):
    assert is_unconditionally_stable(0.25, 0.5) and not is_unconditionally_stable(0.1, 0.5)
    f_max = float(beam.freq_hz.max())
    limit = stability_limit_s(0.1, 0.5, f_max)
    assert limit == pytest.approx(1 / (math.sqrt(0.25 - 0.1) * 2 * math.pi * f_max))
    time_step_advice(0.99 * limit, [], [], beam, beta=0.1, gamma=0.5)  # stable: advice only
    with pytest.raises(TimeStepError, match="conditionally stable"):
        time_step_advice(1.01 * limit, [], [], beam, beta=0.1, gamma=0.5)


def test_stability_limit_is_where_newmark_diverges():
    """The undamped amplification matrix's spectral radius crosses 1 at the computed limit."""
    beta, gamma, w = 0.1, 0.5, 2 * math.pi * 10.0

    def radius(dt):
        # Newmark on x'' + w^2 x = 0 as a map of (x, v, a) over one step
        o2 = (w * dt) ** 2
        a_new = lambda x, v, a: -(w**2) * (x + dt * v + dt**2 * (0.5 - beta) * a) / (1 + beta * o2)  # noqa: E731
        m = np.zeros((3, 3))
        for j, e in enumerate(np.eye(3)):
            x, v, a = e
            an = a_new(x, v, a)
            xn = x + dt * v + dt**2 * ((0.5 - beta) * a + beta * an)
            vn = v + dt * ((1 - gamma) * a + gamma * an)
            m[:, j] = (xn, vn, an)
        return max(abs(np.linalg.eigvals(m)))

    limit = stability_limit_s(beta, gamma, 10.0)
    assert radius(0.98 * limit) <= 1 + 1e-9
    assert radius(1.02 * limit) > 1 + 1e-6


def test_road_content_frequency():
    iso = make_profile({"type": "iso8608", "gd_n0_m3": 1e-6, "seed": 1}, -10, 100)
    assert road_content_hz(iso, 20.0)[0] == pytest.approx(20.0 * iso.meta["n_max_cycle_m"])
    sine = make_profile({"type": "sine", "amplitude_m": 0.01, "wavelength_m": 2.0}, 0, 50)
    assert road_content_hz(sine, 10.0)[0] == pytest.approx(5.0)
    flat = make_profile({"type": "smooth"}, 0, 50)
    assert road_content_hz(flat, 10.0)[0] == 0.0


def test_auto_step_resolves_what_matters_and_is_a_round_number(beam):
    sine = make_profile({"type": "sine", "amplitude_m": 0.01, "wavelength_m": 0.5}, 0, 50)
    dt, reason = auto_time_step([2.0, 12.0], beam, sine, 20.0, bridge_cutoff_hz=30.0)
    # the sine at 20 m/s over 0.5 m is 40 Hz: the highest that matters
    assert "sine" in reason and dt <= 1 / (20 * 40.0)
    mant = dt / 10 ** math.floor(math.log10(dt))
    assert any(math.isclose(mant, m) for m in NICE_MANTISSAS)
    assert dt > 0.75 * 1 / (20 * 40.0)  # the next round number down is at most 25 % lower
    flat = make_profile({"type": "smooth"}, 0, 50)
    dt2, reason2 = auto_time_step([2.0, 12.0], None, flat, 20.0)
    assert "vehicle" in reason2 and 0.75 / (20 * 12.0) < dt2 <= 1 / (20 * 12.0)
