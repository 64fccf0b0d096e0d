"""Compact mode shapes along the wheel lines, evaluated by the coupled kernel at each step.

The coupled solver needs, at every step and for every wheel on the span, the contact modal
vector ``phi_w = Phi^T Psi(x_w, y_w)`` (Eq. 17; the same row is the modal force of a unit
wheel load, Eqs. 1 and 3) and its derivative along the span. A wheel runs along a line
``y = const`` of the deck, so everything the kernel needs is the mode shapes along a few
lines: :class:`WheelLines` holds them in a form whose size does not depend on the number of
time steps, and the kernel evaluates the rows in place (no ``n_wheels x n_steps x n_modes``
arrays).

Three exact representations, one per mode-shape field of :mod:`vbisim.bridge.fields`:

* ``linear`` (:class:`~vbisim.bridge.fields.DeckGridField`, girder bridges): the bilinear
  plate shape functions of Eq. (3) restricted to a line ``y = const`` are linear in ``x``
  between grid lines. The table holds the line's nodal values and element slopes; the kernel
  interpolates linearly and takes the slope of the element ahead (``x_k <= x < x_k+1``, last
  element closed), as the field does.
* ``hermite`` (:class:`~vbisim.bridge.fields.HermiteBeamField`, FE simple beam): the nodal
  deflections and slopes; the kernel uses the beam element's own cubic Hermite interpolation.
* ``sine`` (:class:`~vbisim.bridge.fields.SineBeamField`): the closed form
  ``sqrt(2/(m L)) sin(n pi x / L)``, generated for n = 1..N from one ``sin``/``cos`` by the
  rotation recurrence (no table at all).

These reproduce the field to round-off. Any other object with the modal interface
(``modal_load``/``modal_load_slope``, :class:`vbisim.bridge.protocol.ModalDeck`) is sampled
instead (:func:`sampled_wheel_lines`): nodal values and slopes on a uniform grid, cubic
Hermite between them, with the grid halved until the interpolation error measured against
the object's own functions (values at the segment midpoints, slopes at the Gauss points
``s = 1/2 -+ 1/(2 sqrt 3)``, where the cubic's errors peak) is below ``rtol`` of each mode's
peak. That error is returned with the table (:attr:`WheelLines.max_rel_error`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

KINDS = {"linear": 0, "hermite": 1, "sine": 2}
"""Kernel codes of the interpolation kinds."""

DEFAULT_RTOL = 1e-10
"""Default tolerance of a sampled table, relative to each mode's peak value [-]."""

SLOPE_RTOL_FACTOR = 1e3
"""A sampled table's slopes may be this much less accurate than its values (they enter the
solution only through the small convective term ``v c phi'``, Eq. 16 differentiated)."""

MAX_SAMPLED_KNOTS = 1 << 17


@dataclass(frozen=True)
class WheelLines:
    """Mode shapes along the deck lines ``y = line_y_m[l]`` (downward positive, Eq. 17).

    Attributes
    ----------
    kind : str
        ``linear``, ``hermite`` or ``sine`` (module docstring).
    span_m : float
        Span [m]; rows are zero outside ``[0, span_m]``.
    line_y_m : ndarray (n_lines,)
        Lateral positions of the lines [m] (left positive).
    knots_m : ndarray (n_knots,)
        Grid along x [m], ascending, from 0 to the span (all lines share it); unused for
        ``sine`` (length 2).
    values : ndarray (n_lines, n_knots, n_modes)
        Mode values at the knots [m per unit modal coordinate] (``sine``: shape (0, 2, n)).
    slopes : ndarray (n_lines, n_knots, n_modes)
        ``linear``: slope of the element starting at each knot (last row repeats the last
        element); ``hermite``: nodal slopes [1/m per unit modal coordinate].
    amplitude : float
        ``sine`` only: ``sqrt(2 / (m L))`` [1/sqrt(kg)].
    max_rel_error : float
        Largest interpolation error measured against the source, relative to each mode's peak
        (0 for the exact representations).
    """

    kind: str
    span_m: float
    line_y_m: np.ndarray
    knots_m: np.ndarray
    values: np.ndarray
    slopes: np.ndarray
    n_modes: int
    amplitude: float = 0.0
    max_rel_error: float = 0.0

    @property
    def code(self) -> int:
        return KINDS[self.kind]

    @property
    def nbytes(self) -> int:
        """Memory held by the tables [bytes] (independent of the run length)."""
        return self.values.nbytes + self.slopes.nbytes + self.knots_m.nbytes

    def line_index(self, y_m: float) -> int:
        """Index of the line at ``y_m`` [m]."""
        hit = np.flatnonzero(np.abs(self.line_y_m - y_m) <= 1e-12 * max(1.0, abs(y_m)))
        if not hit.size:
            raise KeyError(f"no wheel line at y = {y_m} m")
        return int(hit[0])

    def rows(self, x_m, y_m) -> tuple[np.ndarray, np.ndarray]:
        """Values and slopes (len(x), n_modes) on the line at ``y_m`` (reference evaluation
        in numpy, the same arithmetic as the kernel; for tests and one-off instants)."""
        x = np.atleast_1d(np.asarray(x_m, dtype=float))
        if self.kind == "sine":
            k = np.arange(1, self.n_modes + 1) * (np.pi / self.span_m)
            phi = self.amplitude * np.sin(np.outer(x, k))
            dphi = self.amplitude * k * np.cos(np.outer(x, k))
        else:
            line = self.line_index(y_m)
            X, V, S = self.knots_m, self.values[line], self.slopes[line]
            i = np.clip(np.searchsorted(X, x, side="right") - 1, 0, X.size - 2)
            h = (X[i + 1] - X[i])[:, None]
            s = (x - X[i])[:, None] / h
            if self.kind == "linear":
                phi = V[i] + s * (V[i + 1] - V[i])
                dphi = S[i].copy()
            else:
                phi, dphi = _hermite(s, h, V[i], S[i], V[i + 1], S[i + 1])
        off = (x < 0.0) | (x > self.span_m)
        phi[off] = 0.0
        dphi[off] = 0.0
        return phi, dphi


def _hermite(s, h, v0, s0, v1, s1):
    """Cubic Hermite value and x-derivative on a segment of length h (s in [0, 1])."""
    s2 = s * s
    s3 = s2 * s
    value = (
        (2 * s3 - 3 * s2 + 1) * v0
        + (s3 - 2 * s2 + s) * h * s0
        + (3 * s2 - 2 * s3) * v1
        + (s3 - s2) * h * s1
    )
    slope = (
        (6 * s2 - 6 * s) * v0 + (3 * s2 - 4 * s + 1) * h * s0 + (6 * s - 6 * s2) * v1
        + (3 * s2 - 2 * s) * h * s1
    ) / h  # fmt: skip
    return value, slope


def wheel_lines(bridge, line_y_m, rtol: float = DEFAULT_RTOL) -> WheelLines:
    """The :class:`WheelLines` of ``bridge`` on the lines ``line_y_m`` [m].

    Uses the bridge's own exact representation (``bridge.wheel_lines``, provided by
    :class:`~vbisim.bridge.ModalBridge`) when it has one, else samples its ``modal_load`` and
    ``modal_load_slope`` (:func:`sampled_wheel_lines`).
    """
    ys = np.unique(np.asarray(line_y_m, dtype=float))
    own = getattr(bridge, "wheel_lines", None)
    if callable(own):
        return own(ys)
    return sampled_wheel_lines(bridge, ys, rtol)


def field_wheel_lines(field, span_m: float, line_y_m) -> WheelLines:
    """Exact :class:`WheelLines` of a :mod:`vbisim.bridge.fields` field on ``line_y_m``."""
    from vbisim.bridge.fields import DeckGridField, HermiteBeamField, SineBeamField

    ys = np.unique(np.asarray(line_y_m, dtype=float))
    n = field.n_modes
    if isinstance(field, SineBeamField):
        return WheelLines(
            "sine", float(span_m), ys, np.array([0.0, span_m]), np.zeros((0, 2, n)),
            np.zeros((0, 2, n)), n, amplitude=float(field.amplitude),
        )  # fmt: skip
    if isinstance(field, DeckGridField):
        values, slopes = [], []
        for y in ys:
            v, s = field.line(y)
            values.append(v)
            slopes.append(np.vstack([s, s[-1:]]))
        return WheelLines(
            "linear", float(span_m), ys, field.x_nodes.copy(), np.stack(values), np.stack(slopes), n
        )
    if isinstance(field, HermiteBeamField):
        nl = ys.size
        return WheelLines(
            "hermite", float(span_m), ys, field.x_nodes.copy(),
            np.repeat(field.w[None], nl, axis=0), np.repeat(field.slope[None], nl, axis=0), n,
        )  # fmt: skip
    raise TypeError(f"no exact wheel-line representation for {type(field).__name__}")


def sampled_wheel_lines(bridge, line_y_m, rtol: float = DEFAULT_RTOL) -> WheelLines:
    """Cubic Hermite tables of ``bridge.modal_load`` / ``modal_load_slope`` on a uniform grid,
    refined (halved) until the measured error is below ``rtol`` of each mode's peak value
    (slopes: ``SLOPE_RTOL_FACTOR * rtol`` of each mode's peak slope).

    Raises ``ValueError`` if ``MAX_SAMPLED_KNOTS`` knots do not reach the tolerance.
    """
    if not rtol > 0:
        raise ValueError(f"rtol must be > 0, got {rtol}")
    ys = np.unique(np.asarray(line_y_m, dtype=float))
    span = float(bridge.span_m)
    n_modes = int(bridge.n_modes)
    g1 = 0.5 - 0.5 / np.sqrt(3.0)
    n_seg = 64
    while True:
        x = np.linspace(0.0, span, n_seg + 1)
        h = span / n_seg
        values = np.stack([bridge.modal_load(x, y) for y in ys])
        slopes = np.stack([bridge.modal_load_slope(x, y) for y in ys])
        err = 0.0
        for line, y in enumerate(ys):
            V, S = values[line], slopes[line]
            vscale = _scale(np.abs(V).max(axis=0))
            sscale = _scale(np.abs(S).max(axis=0))
            for s_loc, check_slope in ((0.5, False), (g1, True), (1.0 - g1, True)):
                xs = x[:-1] + s_loc * h
                hv, hs = _hermite(s_loc, h, V[:-1], S[:-1], V[1:], S[1:])
                if check_slope:
                    exact = bridge.modal_load_slope(xs, y)
                    e = np.abs(hs - exact).max(axis=0) / sscale / SLOPE_RTOL_FACTOR
                else:
                    exact = bridge.modal_load(xs, y)
                    e = np.abs(hv - exact).max(axis=0) / vscale
                err = max(err, float(e.max()))
        if err <= rtol:
            return WheelLines("hermite", span, ys, x, values, slopes, n_modes, max_rel_error=err)
        n_seg *= 2
        if n_seg > MAX_SAMPLED_KNOTS:
            raise ValueError(
                f"sampled wheel lines: {n_seg // 2} segments leave a relative error of "
                f"{err:.2e} > rtol = {rtol:.1e}; the mode shapes are not smooth enough for "
                "cubic Hermite tables (give the bridge a wheel_lines() method)"
            )


def _scale(peaks: np.ndarray) -> np.ndarray:
    """Per-mode error scale: the mode's peak, floored at 1e-6 of the largest peak (a mode that
    vanishes on a line, e.g. torsion on the centreline, is judged against the others)."""
    top = float(peaks.max()) if peaks.size else 0.0
    return np.maximum(peaks, max(top * 1e-6, np.finfo(float).tiny))
