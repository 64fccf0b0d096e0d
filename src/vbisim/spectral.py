"""Spectra of one crossing: the PSDs behind the paper's Figs. 24-29 and the band metrics of
Section 5.4.

Channels and windows are those of :func:`vbisim.result.summary_metrics`: the dynamic wheel
load ``P - P_static`` of each wheel over the time its contact point is in the evaluation
window [kN], and the dynamic midspan deflection of each girder (total minus the static
response under the same loads at the same positions) over the vehicle window [mm]. PSDs are
one-sided Welch estimates (:func:`vbisim.signals.psd`), in kN^2/Hz and mm^2/Hz.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from vbisim import signals

#: Section 5.4's parallel-hop band ("peaks ... near 14 Hz"): 11-16 Hz covers both trucks'
#: front and rear hop and tramp modes of Table 4's 7-DOF column (11.8-14.5 Hz).
HOP_BAND_HZ = (11.0, 16.0)


def channels(result) -> dict[str, np.ndarray]:
    """``{"P_<wheel>": kN, "w_<girder>": mm}`` dynamic signals over their windows."""
    return dict(iter_channels(result))


def iter_channels(result):
    """The ``(name, signal)`` pairs of :func:`channels`, in its order, each made when asked
    for (a caller that handles one channel at a time holds one of them, not all)."""
    # the windows as row slices: the samples of the boolean masks, without the gathers
    for w, wid in enumerate(result.wheel_ids):
        rows = result.wheel_rows(wid)
        yield f"P_{wid}", (result.wheel_load_N[rows, w] - result.static_load_N[w]) / 1e3
    if result.response_w_m is not None and result.static_response_w_m is not None:
        vrows = result.vehicle_rows()
        for r, rid in enumerate(result.response_ids):
            dyn = result.response_w_m[vrows, r] - result.static_response_w_m[vrows, r]
            dyn *= 1e3  # in place: the same values as ``dyn * 1e3``
            yield f"w_{rid}", dyn


def channel_psds(result, data=None) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    """``({channel: f [Hz]}, {channel: PSD})`` of every channel of :func:`channels` (channels
    that are constant or too short are left out); ``data``: :func:`channels` of ``result``,
    when the caller has it already."""
    freqs, psds = {}, {}
    grids: dict[int, np.ndarray] = {}  # channels of the same length share one frequency axis
    for name, x in (channels(result) if data is None else data).items():
        if x.size < 8 or np.ptp(x) == 0:
            continue
        spectrum = signals.psd(x, result.fs_hz)
        f = np.asarray(spectrum.freq_hz)
        freqs[name] = grids.setdefault(f.size, f)
        psds[name] = np.asarray(spectrum.psd)
    return freqs, psds


def band_fraction(f: np.ndarray, p: np.ndarray, lo_hz: float, hi_hz: float) -> float:
    """Share of a PSD's power between ``lo_hz`` and ``hi_hz`` [-] (rectangle rule on its bins)."""
    total = float(np.sum(p))
    if total <= 0:
        return float("nan")
    band = (f >= lo_hz) & (f <= hi_hz)
    return float(np.sum(p[band]) / total)


def spectral_metrics(result, spectra=None, data=None) -> dict[str, float]:
    """Band metrics of Section 5.4 per channel.

    ``ms_kN2.<wheel>`` mean square of the dynamic wheel load (its PSD's area) [kN^2];
    ``ms_w_mm2.<girder>`` mean square of the dynamic midspan deflection [mm^2];
    ``hop_frac.<wheel|girder>`` share of the PSD's power in :data:`HOP_BAND_HZ` [-].
    ``spectra``: :func:`channel_psds` of ``result``, and ``data``: its :func:`channels`, when
    the caller has them already; without them, see :func:`spectral_summary`.
    """
    if spectra is None and data is None:
        return spectral_summary(result)[0]
    out: dict[str, float] = {}
    data = channels(result) if data is None else data
    freqs, psds = spectra if spectra is not None else channel_psds(result, data)
    for name, x in data.items():
        _channel_metrics(out, name, x, freqs.get(name), psds.get(name))
    return out


def _channel_metrics(out: dict, name: str, x: np.ndarray, f, p) -> None:
    """One channel's entries of :func:`spectral_metrics` into ``out`` (``f``, ``p``: its PSD,
    or None when it has none)."""
    kind, cid = name.split("_", 1)
    key = f"ms_kN2.{cid}" if kind == "P" else f"ms_w_mm2.{cid}"
    out[key] = float(np.mean(x**2)) if x.size else float("nan")
    if p is not None:
        out[f"hop_frac.{cid}"] = band_fraction(f, p, *HOP_BAND_HZ)
    else:
        out[f"hop_frac.{cid}"] = float("nan")


def spectral_summary(
    result, f_max_hz: float | None = None
) -> tuple[dict[str, float], tuple[dict[str, np.ndarray], dict[str, np.ndarray]]]:
    """``(spectral_metrics(result), spectra)`` computed a channel at a time: each channel's
    signal and full PSD are dropped before the next one is made, so the histories' channels
    and spectra are never all held at once. ``spectra`` is ``({channel: f}, {channel: PSD})``
    of :func:`channel_psds` cut to ``f <= f_max_hz`` (what :func:`write_psds` stores of them,
    the same values), or empty dicts when ``f_max_hz`` is None."""
    out: dict[str, float] = {}
    freqs: dict[str, np.ndarray] = {}
    psds: dict[str, np.ndarray] = {}
    grids: dict[int, np.ndarray] = {}  # as channel_psds: one frequency axis per length
    for name, x in iter_channels(result):
        f = p = None
        if x.size >= 8 and np.ptp(x) != 0:
            spectrum = signals.psd(x, result.fs_hz)
            f = np.asarray(spectrum.freq_hz)
            f = grids.setdefault(f.size, f)
            p = np.asarray(spectrum.psd)
            del spectrum
        _channel_metrics(out, name, x, f, p)
        del x
        if p is not None and f_max_hz is not None:
            keep = f <= f_max_hz
            freqs[name], psds[name] = f[keep], p[keep]
        del p
    return out, (freqs, psds)


def write_psds(result, path: Path, f_max_hz: float = 30.0, spectra=None) -> Path:
    """``psd.npz`` of every channel up to ``f_max_hz`` [Hz] (float32): arrays ``f_<ch>`` and
    ``psd_<ch>`` (kN^2/Hz for ``P_<wheel>``, mm^2/Hz for ``w_<girder>``); ``spectra`` as in
    :func:`spectral_metrics`."""
    freqs, psds = spectra if spectra is not None else channel_psds(result)
    arrays = {}
    for name in psds:
        keep = freqs[name] <= f_max_hz
        arrays[f"f_{name}"] = freqs[name][keep].astype(np.float32)
        arrays[f"psd_{name}"] = psds[name][keep].astype(np.float32)
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp.npz")
    np.savez_compressed(tmp, **arrays)
    tmp.replace(path)
    return path


def read_psds(path: Path) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """``{channel: (f, psd)}`` from a file of :func:`write_psds`."""
    with np.load(path) as data:
        names = [k[2:] for k in data.files if k.startswith("f_")]
        return {n: (data[f"f_{n}"].astype(float), data[f"psd_{n}"].astype(float)) for n in names}
