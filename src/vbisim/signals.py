"""Signal metrics of response histories (docs/architecture.md, Metrics).

- :func:`rms` and :func:`dynamic_rms`: RMS of the dynamic wheel load ``P(t) - P_static``.
- :func:`psd`: Welch power spectral density. Units flow as in ``scipy.signal.welch``: the
  PSD of a signal in N is in N^2/Hz.
- :func:`dominant_frequency`: frequency of the PSD's largest peak.
- :func:`dif`: dynamic increment factor, max dynamic / max static response.
- :func:`pearson`: correlation coefficient between two series (Table 3).

PSD estimate and frequency grid. The evaluation windows of the paper are short (one span,
1-10 s), so by default the PSD is a single Hann-windowed segment over the whole record
(Welch with one segment, ``scipy.signal.welch``). Its true frequency resolution is ``1 / T``
(T the segment length [s]; :class:`PSD` carries it as ``resolution_hz``), and every dominant
frequency should be read with it. The spectrum is evaluated on the grid of an FFT of
``nfft`` points, the smallest power of two holding twice the segment (grid spacing
``fs / nfft`` <= 1 / (2 T)), not on a fixed fine grid: an FFT of 131 072 points per channel
cost more than the simulation. :func:`dominant_frequency` then locates the peak on a fine
grid (``df_hz``, default 0.01 Hz) by evaluating the same Welch estimate on that grid with
``scipy.signal.zoom_fft`` (a chirp transform of a few hundred bins) around the largest local
maxima of the FFT grid: the answer is that of zero-padding every segment to ``fs / df_hz``
points, at a small fraction of the cost.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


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
    """Root mean square of ``x`` [unit of x].

    Examples
    --------
    The RMS of A sin(2 pi f t) over whole periods is A / sqrt(2):

    >>> t = np.arange(10_000) / 1000.0
    >>> round(rms(2.0 * np.sin(2 * np.pi * 10.0 * t)), 6)
    1.414214
    >>> rms([3.0, -3.0, 3.0, -3.0])
    3.0
    """
    x = _finite_1d(x)
    if x.size == 0:
        raise ValueError("rms of an empty signal")
    return float(np.sqrt(np.mean(x * x)))


def dynamic_rms(load, static: float) -> float:
    """RMS of the dynamic part ``load - static`` of a wheel load [unit of load].

    Examples
    --------
    >>> dynamic_rms([101.0, 99.0, 101.0, 99.0], static=100.0)
    1.0
    """
    return rms(np.asarray(load, dtype=float) - static)


def _segment_length(n: int, fs: float, segment_s: float | None) -> int:
    return n if segment_s is None else min(n, max(8, int(round(segment_s * fs))))


def _check(x, fs: float) -> np.ndarray:
    x = _finite_1d(x)
    if not fs > 0:
        raise ValueError(f"fs must be > 0, got {fs}")
    if x.size < 8:
        raise ValueError(f"PSD needs at least 8 samples, got {x.size}")
    return x


@dataclass(frozen=True)
class _Segments:
    """How :func:`psd` cuts a signal: ``nperseg`` samples a segment, ``noverlap`` shared
    with the next, zero-padded to ``nfft``."""

    nperseg: int
    noverlap: int
    nfft: int


def _segments(n: int, fs: float, segment_s: float | None, overlap: float, df_hz) -> _Segments:
    nperseg = _segment_length(n, fs, segment_s)
    noverlap = int(overlap * nperseg) if nperseg < n else 0
    nfft = int(2 ** np.ceil(np.log2(2 * nperseg)))
    if df_hz is not None:
        if not df_hz > 0:
            raise ValueError(f"df_hz must be > 0, got {df_hz}")
        nfft = max(nfft, int(2 ** np.ceil(np.log2(fs / df_hz))))
    return _Segments(nperseg, noverlap, nfft)


def psd(
    x,
    fs: float,
    segment_s: float | None = None,
    overlap: float = 0.5,
    df_hz: float | None = None,
    window: str = "hann",
) -> PSD:
    """Welch PSD of ``x`` sampled at ``fs`` [Hz], one-sided [unit^2/Hz]
    (``scipy.signal.welch``, density scaling, mean of the segments).

    ``segment_s`` is the segment length T [s] (default: the whole record, i.e. one segment);
    segments overlap by ``overlap``; each is mean-removed (constant detrend), windowed
    (``window``, any name of ``scipy.signal.get_window``; periodic Hann by default) and
    zero-padded to ``nfft`` points. ``nfft`` is the smallest power of two >= 2 x the
    segment, so the grid spacing is ``fs / nfft`` <= 1 / (2 T); ``df_hz`` [Hz] asks for a
    finer grid (``nfft`` = the power of two >= ``fs / df_hz``), e.g. for a smooth plot.
    Either way the true resolution is 1 / T (``resolution_hz``); the Hann window's -3 dB
    main-lobe width is 1.44 / T.

    References
    ----------
    .. [1] P. D. Welch, "The use of fast Fourier transform for the estimation of power
       spectra", IEEE Trans. Audio Electroacoustics 15(2):70-73 (1967).

    Examples
    --------
    The PSD integrates to the variance: 2 sin(2 pi 10 t) over 10 s at 1 kHz has variance 2
    and resolution 0.1 Hz:

    >>> t = np.arange(10_000) / 1000.0
    >>> spec = psd(2.0 * np.sin(2 * np.pi * 10.0 * t), fs=1000.0)
    >>> spec.resolution_hz
    0.1
    >>> round(float(spec.psd.sum() * (spec.freq_hz[1] - spec.freq_hz[0])), 6)
    2.0
    """
    from scipy.signal import welch

    x = _check(x, fs)
    cut = _segments(x.size, fs, segment_s, overlap, df_hz)
    f, p = welch(
        x,
        fs=fs,
        window=window,
        nperseg=cut.nperseg,
        noverlap=cut.noverlap,
        nfft=cut.nfft,
        detrend="constant",
        scaling="density",
        average="mean",
    )
    return PSD(f, p, fs / cut.nperseg)


def _windowed_segments(x: np.ndarray, cut: _Segments, window: str) -> tuple[np.ndarray, float]:
    """The segments of :func:`psd`'s estimate of ``x``, detrended and windowed as
    ``scipy.signal.welch`` does, and ``sum(window^2)``."""
    from scipy.signal import detrend, get_window

    step = cut.nperseg - cut.noverlap
    segments = np.lib.stride_tricks.sliding_window_view(x, cut.nperseg)[::step]
    win = get_window(window, cut.nperseg)
    return detrend(segments, type="constant", axis=-1) * win, float(np.sum(win * win))


def _density_on_grid(segments, window_power: float, fs: float, k0: int, m: int, n_grid: int):
    """The one-sided Welch density of ``segments`` (:func:`_windowed_segments`) at the ``m``
    frequencies ``(k0 + j) fs / n_grid``, j = 0..m-1 [unit^2/Hz]: the bins ``k0 .. k0+m-1``
    of the estimate with every segment zero-padded to ``n_grid`` points, computed by
    ``scipy.signal.zoom_fft`` (a chirp transform of about ``nperseg + m`` points)."""
    from scipy.signal import zoom_fft

    band = [k0 * fs / n_grid, (k0 + m) * fs / n_grid]
    spectrum = zoom_fft(segments, band, m=m, fs=fs, endpoint=False, axis=-1)
    k = k0 + np.arange(m)
    one_sided = np.where((k > 0) & (2 * k < n_grid), 2.0, 1.0)
    power = np.mean(spectrum.real**2 + spectrum.imag**2, axis=0)
    return power * one_sided / (fs * window_power)


def dominant_frequency(
    x,
    fs: float,
    fmin_hz: float = 0.0,
    fmax_hz: float | None = None,
    df_hz: float = 0.01,
    **psd_kwargs,
) -> float:
    """Frequency [Hz] of the largest PSD value in ``(fmin_hz, fmax_hz]`` (zero bin excluded).

    The PSD is :func:`psd` (``psd_kwargs``: ``segment_s``, ``overlap``, ``window``) on its
    FFT grid; the peak is then located on the grid ``fs / N``, N the power of two >=
    ``fs / df_hz`` (spacing <= ``df_hz``; 0.0076 Hz at 1 kHz and the default 0.01 Hz), by
    evaluating the same estimate at the fine-grid frequencies within one FFT bin of each of
    the (at most 8) local maxima that reach half the largest one. This gives the frequency an
    FFT of N points would give. Returns NaN when the signal has no variation (a flat PSD has no
    dominant frequency).

    Examples
    --------
    A 12.5 Hz sine over 8 s at 1 kHz, within one fine-grid bin (0.0076 Hz):

    >>> t = np.arange(8000) / 1000.0
    >>> round(dominant_frequency(np.sin(2 * np.pi * 12.5 * t), fs=1000.0), 2)
    12.5
    """
    x = _check(x, fs)
    spec = psd(x, fs, **psd_kwargs)
    hi = fmax_hz if fmax_hz is not None else np.inf
    lo = max(fmin_hz, 0.0)
    sel = (spec.freq_hz > lo) & (spec.freq_hz <= hi)
    if not np.any(sel):
        raise ValueError(f"no PSD bins in ({fmin_hz}, {fmax_hz}] Hz")
    f, p = spec.freq_hz[sel], spec.psd[sel]
    if not np.any(p > 0):
        return float("nan")
    coarse_df = spec.freq_hz[1] - spec.freq_hz[0]
    n_fine = int(2 ** np.ceil(np.log2(fs / df_hz)))
    fine_df = fs / n_fine
    if fine_df >= coarse_df * (1 - 1e-12):
        return float(f[np.argmax(p)])
    # local maxima of the FFT grid (the band's ends count), largest first
    left = np.concatenate(([-np.inf], p[:-1]))
    right = np.concatenate((p[1:], [-np.inf]))
    peaks = np.flatnonzero((p >= left) & (p >= right) & (p >= 0.5 * p.max()))
    peaks = peaks[np.argsort(p[peaks])[::-1][:8]]
    ratio = n_fine // (spec.freq_hz.size * 2 - 2)  # fine bins per FFT bin (a power of 2)
    cut = _segments(x.size, fs, psd_kwargs.get("segment_s"), psd_kwargs.get("overlap", 0.5), None)
    segments, window_power = _windowed_segments(x, cut, psd_kwargs.get("window", "hann"))
    best_f, best_p = float(f[np.argmax(p)]), -np.inf
    for i in peaks:
        centre = int(round(f[i] / coarse_df)) * ratio  # the FFT bin on the fine grid
        k = np.arange(centre - ratio, centre + ratio + 1)
        keep = (k * fine_df > lo) & (k * fine_df <= hi)
        if not keep.any():
            continue
        k_lo, k_hi = k[keep][0], k[keep][-1]
        m = int(k_hi - k_lo + 1)
        fine = _density_on_grid(segments, window_power, fs, int(k_lo), m, n_fine)
        j = int(np.argmax(fine))
        if fine[j] > best_p:
            best_f, best_p = float((k_lo + j) * fine_df), float(fine[j])
    return best_f


def dif(dynamic, static) -> float:
    """Dynamic increment factor: ``max(dynamic) / max(static)`` [-].

    Both are histories of the same response (e.g. midspan deflection, downward positive)
    under the moving dynamic loads and under the static wheel loads at the same positions.

    Examples
    --------
    >>> dif([0.0, 1.1, 0.5], [0.0, 1.0, 0.9])
    1.1
    """
    d = _finite_1d(dynamic, "dynamic response")
    s = _finite_1d(static, "static response")
    smax = float(np.max(s))
    if not smax > 0:
        raise ValueError("static response has no positive maximum; DIF undefined")
    return float(np.max(d)) / smax


def dif_columns(dynamic, static) -> list[float]:
    """:func:`dif` of every column of two (n_t, n_r) histories [-], the same values (the
    column maxima and minima in one pass over each array; a NaN or an infinity shows in
    them)."""
    d = np.asarray(dynamic, dtype=float)
    s = np.asarray(static, dtype=float)
    if d.ndim != 2 or s.shape != d.shape:
        raise ValueError(f"dif_columns needs two 2-D arrays of one shape, got {d.shape}, {s.shape}")
    if d.shape[0] == 0:
        raise ValueError("dif of an empty response")
    d_max, d_min = _column_reduce(d, np.maximum), _column_reduce(d, np.minimum)
    s_max, s_min = _column_reduce(s, np.maximum), _column_reduce(s, np.minimum)
    out = []
    for r in range(d.shape[1]):
        if not (np.isfinite(d_max[r]) and np.isfinite(d_min[r])):
            raise ValueError("dynamic response contains NaN or Inf")
        if not (np.isfinite(s_max[r]) and np.isfinite(s_min[r])):
            raise ValueError("static response contains NaN or Inf")
        smax = float(s_max[r])
        if not smax > 0:
            raise ValueError("static response has no positive maximum; DIF undefined")
        out.append(float(d_max[r]) / smax)
    return out


def _column_reduce(a: np.ndarray, op) -> np.ndarray:
    """``op.reduce(a, axis=0)`` for ``op`` = ``np.maximum`` or ``np.minimum`` (exact in any
    order; NaN propagates), over rows of some 2 000 values at a time: a C-ordered (n_t, n_r)
    history with a few columns is reduced row by row, 5-10x slower."""
    n, width = a.shape
    m = max(1, 2048 // max(width, 1))
    k = n // m
    if k < 2 or not a.flags.c_contiguous:
        return op.reduce(a, axis=0)
    out = op.reduce(op.reduce(a[: k * m].reshape(k, m * width), axis=0).reshape(m, width), axis=0)
    if k * m < n:
        out = op(out, op.reduce(a[k * m :], axis=0))
    return out


def pearson(x, y) -> float:
    """Pearson correlation coefficient of two equally long series [-] (NaN when one of them
    is constant).

    Examples
    --------
    >>> pearson([1.0, 2.0, 3.0], [2.0, 4.0, 6.0])
    1.0
    >>> pearson([1.0, 2.0, 3.0, 4.0], [4.0, 3.0, 2.0, 1.0])
    -1.0
    """
    x = _finite_1d(x, "x")
    y = _finite_1d(y, "y")
    if x.size != y.size or x.size < 2:
        raise ValueError(f"pearson needs two series of equal length >= 2, got {x.size}, {y.size}")
    if np.std(x) == 0 or np.std(y) == 0:
        return float("nan")
    return float(np.corrcoef(x, y)[0, 1])
