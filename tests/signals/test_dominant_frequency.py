"""The PSD's frequency grid, and the dominant frequency located on the fine grid by a chirp
transform (``scipy.signal.zoom_fft``) against Welch with every segment zero-padded to
fs / 0.01 Hz points (the answer it stands for, at a fraction of the cost)."""

import numpy as np
import pytest
from scipy import signal as sps

from vbisim import signals


def _record(seed: int, n: int, fs: float) -> np.ndarray:
    """Two damped-oscillator responses to white noise plus a tone: a wheel-load-like signal."""
    rng = np.random.default_rng(seed)
    t = np.arange(n) / fs
    x = np.zeros(n)
    for f0, zeta in ((rng.uniform(1.5, 4.0), 0.05), (rng.uniform(8.0, 14.0), 0.1)):
        b, a = sps.iirpeak(f0, 1.0 / (2 * zeta), fs=fs)
        x += sps.lfilter(b, a, rng.standard_normal(n))
    return x + 0.3 * np.sin(2 * np.pi * rng.uniform(0.5, 20.0) * t) + 5.0  # offset: detrend


def test_default_grid_is_twice_the_segment_not_a_fixed_fine_grid():
    fs = 1000.0
    spec = signals.psd(_record(2, 937, fs), fs)
    assert spec.freq_hz.size == 2048 // 2 + 1  # 2 x 937 -> 2048 points, not 131 072
    assert spec.freq_hz[1] <= spec.resolution_hz / 2
    fine = signals.psd(_record(2, 937, fs), fs, df_hz=0.01)
    assert fine.freq_hz.size == 131072 // 2 + 1


def _zero_padded_dominant(x, fs, fmin_hz=0.0, fmax_hz=None, segment_s=None):
    """Welch with every segment zero-padded to 2^ceil(log2(fs / 0.01)) points: the peak."""
    nperseg = x.size if segment_s is None else int(round(segment_s * fs))
    nfft = max(nperseg, int(2 ** np.ceil(np.log2(fs / 0.01))))
    f, p = sps.welch(
        x,
        fs=fs,
        window="hann",
        nperseg=nperseg,
        noverlap=nperseg // 2 if nperseg < x.size else 0,
        nfft=nfft,
        detrend="constant",
    )
    sel = (f > fmin_hz) & (f <= (fmax_hz if fmax_hz is not None else np.inf))
    return f[sel][np.argmax(p[sel])]


@pytest.mark.parametrize("seed", range(12))
@pytest.mark.parametrize(
    ("n", "fs", "segment_s"),
    [(830, 1000.0, None), (8400, 1000.0, None), (6000, 500.0, 2.0), (300, 200.0, None)],
)
def test_dominant_frequency_equals_the_zero_padded_answer(seed, n, fs, segment_s):
    x = _record(seed, n, fs)
    found = signals.dominant_frequency(x, fs, segment_s=segment_s)
    padded = _zero_padded_dominant(x, fs, segment_s=segment_s)
    assert found == pytest.approx(padded, abs=1e-9)


def test_dominant_frequency_respects_the_band():
    fs = 1000.0
    x = _record(3, 2000, fs)
    found = signals.dominant_frequency(x, fs, fmin_hz=6.0, fmax_hz=18.0)
    assert 6.0 < found <= 18.0
    assert found == pytest.approx(_zero_padded_dominant(x, fs, 6.0, 18.0), abs=1e-9)


def test_dominant_frequency_of_a_tone_between_bins():
    """A 2.3456 Hz tone over 0.9 s (bins 1.11 Hz apart): the peak is found to the fine grid."""
    fs = 1000.0
    t = np.arange(900) / fs
    f = signals.dominant_frequency(np.sin(2 * np.pi * 2.3456 * t), fs)
    assert abs(f - 2.3456) < 0.2  # the Hann-windowed 0.9 s record biases a lone tone a little
    assert f == pytest.approx(_zero_padded_dominant(np.sin(2 * np.pi * 2.3456 * t), fs), abs=1e-9)
