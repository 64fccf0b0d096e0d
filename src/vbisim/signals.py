"""Signal metrics of response histories (docs/architecture.md, Metrics).

- :func:`rms` and :func:`dynamic_rms`: RMS of the dynamic wheel load ``P(t) - P_static``.
- :func:`psd`: Welch power spectral density. Units flow as in ``scipy.signal.welch``: the
  PSD of a signal in N is in N^2/Hz.
- :func:`dominant_frequency`: frequency of the PSD's largest peak.
- :func:`dif`: dynamic increment factor, max dynamic / max static response.
- :func:`pearson`: correlation coefficient between two series (Table 3).

The evaluation windows of the paper are short (one span, 1-4 s), so by default the PSD is a
single Hann-windowed segment over the whole record (Welch with one segment), zero-padded to a
0.01 Hz grid so that the peak can be located between the record's natural bins. The true
frequency resolution stays ``1 / T``; :class:`PSD` carries it as ``resolution_hz`` and every
dominant frequency should be read with it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import signal as sps


@dataclass(frozen=True)
class PSD:
    """One-sided power spectral density.

    Attributes
    ----------
    freq_hz : ndarray   frequencies [Hz]
    psd : ndarray       density [unit^2/Hz] (N^2/Hz for a force in N)
    resolution_hz : float   true resolution of the estimate, 1 / segment length [Hz]
    """

    freq_hz: np.ndarray
    psd: np.ndarray
    resolution_hz: float


def _finite_1d(x, name: str = "signal") -> np.ndarray:
    x = np.asarray(x, dtype=float)
    if x.ndim != 1:
        raise ValueError(f"{name} must be one-dimensional, got shape {x.shape}")
    if not np.all(np.isfinite(x)):
        raise ValueError(f"{name} contains NaN or Inf")
    return x


def rms(x) -> float:
    """Root mean square of ``x`` [unit of x]."""
    x = _finite_1d(x)
    if x.size == 0:
        raise ValueError("rms of an empty signal")
    return float(np.sqrt(np.mean(x * x)))


def dynamic_rms(load, static: float) -> float:
    """RMS of the dynamic part ``load - static`` of a wheel load [unit of load]."""
    return rms(np.asarray(load, dtype=float) - static)


def psd(
    x,
    fs: float,
    segment_s: float | None = None,
    overlap: float = 0.5,
    df_hz: float = 0.01,
    window: str = "hann",
) -> PSD:
    """Welch PSD of ``x`` sampled at ``fs`` [Hz].

    ``segment_s`` is the segment length [s] (default: the whole record, i.e. one segment);
    segments overlap by ``overlap``; each is mean-removed (``detrend="constant"``),
    Hann-windowed and zero-padded to the frequency grid ``df_hz`` [Hz].
    """
    x = _finite_1d(x)
    if not fs > 0:
        raise ValueError(f"fs must be > 0, got {fs}")
    if x.size < 8:
        raise ValueError(f"PSD needs at least 8 samples, got {x.size}")
    nperseg = x.size if segment_s is None else min(x.size, max(8, int(round(segment_s * fs))))
    nfft = max(nperseg, int(2 ** np.ceil(np.log2(fs / df_hz))))
    f, p = sps.welch(
        x,
        fs=fs,
        window=window,
        nperseg=nperseg,
        noverlap=int(overlap * nperseg) if nperseg < x.size else 0,
        nfft=nfft,
        detrend="constant",
        scaling="density",
    )
    return PSD(f, p, fs / nperseg)


def dominant_frequency(
    x, fs: float, fmin_hz: float = 0.0, fmax_hz: float | None = None, **psd_kwargs
) -> float:
    """Frequency [Hz] of the largest PSD value in ``(fmin_hz, fmax_hz]`` (zero bin excluded).

    Returns NaN when the signal has no variation (a flat PSD has no dominant frequency).
    """
    spec = psd(x, fs, **psd_kwargs)
    sel = (spec.freq_hz > max(fmin_hz, 0.0)) & (
        spec.freq_hz <= (fmax_hz if fmax_hz is not None else np.inf)
    )
    if not np.any(sel):
        raise ValueError(f"no PSD bins in ({fmin_hz}, {fmax_hz}] Hz")
    p = spec.psd[sel]
    if not np.any(p > 0):
        return float("nan")
    return float(spec.freq_hz[sel][np.argmax(p)])


def dif(dynamic, static) -> float:
    """Dynamic increment factor: ``max(dynamic) / max(static)`` [-].

    Both are histories of the same response (e.g. midspan deflection, downward positive)
    under the moving dynamic loads and under the static wheel loads at the same positions.
    """
    d = _finite_1d(dynamic, "dynamic response")
    s = _finite_1d(static, "static response")
    smax = float(np.max(s))
    if not smax > 0:
        raise ValueError("static response has no positive maximum; DIF undefined")
    return float(np.max(d)) / smax


def pearson(x, y) -> float:
    """Pearson correlation coefficient of two equally long series [-]."""
    x = _finite_1d(x, "x")
    y = _finite_1d(y, "y")
    if x.size != y.size or x.size < 2:
        raise ValueError(f"pearson needs two series of equal length >= 2, got {x.size}, {y.size}")
    if np.std(x) == 0 or np.std(y) == 0:
        return float("nan")
    return float(np.corrcoef(x, y)[0, 1])
