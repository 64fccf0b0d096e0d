"""Calibration of a girder bridge's stiffness factors to target natural frequencies.

The paper gives only the first two natural frequencies of its bridges (Section 3: 2.34 and
3.89 Hz for the 40.4 m steel bridge, 4.69 and 6.65 Hz for the 18.8 m PC bridge), not their
geometry. The presets therefore describe a plausible geometry and fit dimensionless factors
(``calibration.<name>`` in the parameters, all 1 for the geometry as drawn):

* ``girder_bending_scale`` — on each girder's composite bending stiffness ``EI``,
* ``torsion_scale`` — on each girder's torsion constant (own plus closed-cell share),
* ``deck_stiffness_scale`` — on the Young's modulus of the deck's plate elements (transverse
  distribution; the composite girder sections keep the unscaled modular ratio),

by least squares on ``log(f_model / f_target)`` over log-factors (``scipy.optimize.
least_squares``), each target matched to the lowest mode of its required type (e.g. f1 the
first ``bending`` mode, f2 the first ``torsion`` mode, identified from the mode shapes).

Usage for a user's own bridge (``params`` a plain mapping, e.g. read from YAML)::

    result = calibrate_frequencies(params, targets_hz=(2.34, 3.89),
                                   target_mode_types=("bending", "torsion"))
    result.params  # params with the fitted factors, ready to save
"""

from __future__ import annotations

import copy
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import least_squares

from vbisim.bridge.build import solve_girder_bridge
from vbisim.bridge.girder_modes import classify_modes

CALIBRATION_FACTORS = ("girder_bending_scale", "torsion_scale", "deck_stiffness_scale")


@dataclass(frozen=True)
class CalibrationResult:
    """Outcome of :func:`calibrate_frequencies`.

    Attributes
    ----------
    factors : dict
        Fitted factors ``{name: value}`` [-].
    initial_factors : dict
        Starting values [-].
    targets_hz, achieved_hz : tuple of float
        Target and fitted frequencies [Hz].
    target_mode_types : tuple of str
    mode_numbers : tuple of int
        Mode number (from 1) of the mode matched to each target.
    mode_types : tuple of str
        Types of the lowest modes of the fitted model (for the ordering check).
    relative_error : ndarray
        ``achieved / target - 1`` [-].
    n_evaluations : int
        Model evaluations (FE builds and eigen-solutions).
    success : bool
    message : str
    params : dict
        A deep copy of the input parameters with the fitted factors filled in.
    history : list
        ``(factors, frequencies_hz)`` of every evaluation.
    """

    factors: dict
    initial_factors: dict
    targets_hz: tuple
    achieved_hz: tuple
    target_mode_types: tuple
    mode_numbers: tuple
    mode_types: tuple
    relative_error: np.ndarray
    n_evaluations: int
    success: bool
    message: str
    params: dict
    history: list = field(default_factory=list)

    @property
    def in_order(self) -> bool:
        """True if target k is matched to mode k (f1 is mode 1, f2 mode 2, ...)."""
        return self.mode_numbers == tuple(range(1, len(self.mode_numbers) + 1))


def matched_modes(freq_hz, mode_types, target_mode_types: Sequence[str] | None, n_targets: int):
    """Indices of the modes matched to each target: the lowest not yet taken mode of the
    required type, or simply modes 0..n-1 when no types are required."""
    if not target_mode_types:
        return list(range(n_targets))
    taken: list[int] = []
    for wanted in target_mode_types:
        candidates = [k for k, t in enumerate(mode_types) if t == wanted and k not in taken]
        if not candidates:
            raise ValueError(f"no {wanted!r} mode among the lowest {len(freq_hz)} modes")
        taken.append(candidates[0])
    return taken


def _with_factors(params: Mapping, factors: dict) -> dict:
    out = copy.deepcopy(dict(params))
    cal = dict(out.get("calibration") or {})
    cal.update({k: float(v) for k, v in factors.items()})
    out["calibration"] = cal
    return out


def calibrate_frequencies(
    params: Mapping,
    targets_hz: Sequence[float] | None = None,
    target_mode_types: Sequence[str] | None = None,
    factors: Sequence[str] = ("girder_bending_scale", "torsion_scale"),
    n_modes: int = 8,
    bounds: tuple[float, float] = (0.05, 20.0),
    xtol: float = 1e-10,
) -> CalibrationResult:
    """Fit calibration factors of a ``model: girder`` bridge to target frequencies.

    Parameters
    ----------
    params : mapping
        Bridge parameters; ``calibration.targets_hz`` / ``target_mode_types`` are used when
        the arguments are omitted, current ``calibration.<factor>`` values are the start.
    targets_hz : sequence of float
        Target natural frequencies [Hz].
    target_mode_types : sequence of str, optional
        Required mode type of each target (``bending``, ``torsion``, ...).
    factors : sequence of str
        Factors to fit, from :data:`CALIBRATION_FACTORS`; as many as targets for an exact
        fit.
    n_modes : int
        Modes computed per evaluation (enough to contain each target's mode type).
    bounds : (float, float)
        Bounds of every factor [-].
    xtol : float
        Tolerance on the log-factors.
    """
    cal = dict(params.get("calibration") or {})
    targets = tuple(
        float(f) for f in (targets_hz if targets_hz is not None else cal.get("targets_hz", ()))
    )
    types = tuple(
        target_mode_types if target_mode_types is not None else cal.get("target_mode_types", ())
    )
    if not targets:
        raise ValueError("calibration needs targets_hz")
    if types and len(types) != len(targets):
        raise ValueError("one target mode type per target frequency")
    unknown = set(factors) - set(CALIBRATION_FACTORS)
    if unknown:
        raise ValueError(f"unknown calibration factors {sorted(unknown)}")
    initial = {k: float(cal.get(k, 1.0)) for k in factors}
    history: list = []

    def evaluate(log_x):
        trial = dict(zip(factors, np.exp(log_x), strict=True))
        model, modes = solve_girder_bridge(_with_factors(params, trial), n_modes=n_modes)
        mode_types, _ = classify_modes(model, modes)
        picked = matched_modes(modes.freq_hz, mode_types, types, len(targets))
        freqs = modes.freq_hz[picked]
        history.append((trial, tuple(float(f) for f in freqs)))
        return freqs, picked, mode_types

    def residual(log_x):
        freqs, _, _ = evaluate(log_x)
        return np.log(freqs / np.asarray(targets))

    x0 = np.log([initial[k] for k in factors])
    lo, hi = np.log(bounds[0]), np.log(bounds[1])
    fit = least_squares(residual, x0, bounds=(lo, hi), xtol=xtol, ftol=1e-12, gtol=1e-12,
                        diff_step=1e-6)  # fmt: skip
    fitted = dict(zip(factors, (float(v) for v in np.exp(fit.x)), strict=True))
    freqs, picked, mode_types = evaluate(fit.x)
    return CalibrationResult(
        factors=fitted,
        initial_factors=initial,
        targets_hz=targets,
        achieved_hz=tuple(float(f) for f in freqs),
        target_mode_types=types,
        mode_numbers=tuple(int(k) + 1 for k in picked),
        mode_types=tuple(mode_types),
        relative_error=np.asarray(freqs) / np.asarray(targets) - 1,
        n_evaluations=len(history),
        success=bool(fit.success),
        message=str(fit.message),
        params=_with_factors(params, fitted),
        history=history,
    )
