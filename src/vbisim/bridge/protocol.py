"""What the coupled solver and the application need of a bridge: :class:`ModalDeck`.

:class:`~vbisim.bridge.ModalBridge` (girder bridges and simple beams) implements all of it;
a user's own modal model (or a test double) needs only the members of :class:`ModalDeck`.
Everything vertical is **downward positive**; modes are mass-normalised, so the modal
equations are ``a_i'' + 2 zeta_i omega_i a_i' + omega_i^2 a_i = phi_i . P`` (Eq. 1 with
Eqs. 2, 3 and 17).

The solver takes the contact modal vectors from :meth:`ModalDeck.wheel_lines` when the bridge
has it (an exact compact representation of the mode shapes along the wheel lines,
:class:`~vbisim.bridge.wheel_lines.WheelLines`), and otherwise samples ``modal_load`` and
``modal_load_slope`` into cubic Hermite tables to a measured tolerance
(:func:`~vbisim.bridge.wheel_lines.sampled_wheel_lines`).
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np


@runtime_checkable
class ModalDeck(Protocol):
    """The modal interface of a bridge seen by :func:`vbisim.solve.simulate`.

    Attributes
    ----------
    name : str
    span_m : float
        Span [m]; the deck runs from x = 0 (entrance) to x = span.
    n_modes : int
    omega_rad_s, freq_hz : ndarray (n_modes,)
        Natural frequencies [rad/s], [Hz].
    damping_ratio : ndarray (n_modes,)
        Modal damping ratios [-].
    girder_ids : tuple of str
        Names of the response points (``G1..Gn``, or ``mid``).
    """

    name: str
    span_m: float
    n_modes: int
    omega_rad_s: np.ndarray
    freq_hz: np.ndarray
    damping_ratio: np.ndarray
    girder_ids: tuple[str, ...]

    def modal_load(self, x, y) -> np.ndarray:
        """``Phi^T Psi(x, y)`` (len(x), n_modes) [m per unit modal coordinate], Eq. (17);
        0 off the span."""

    def modal_load_slope(self, x, y) -> np.ndarray:
        """d/dx of :meth:`modal_load` (len(x), n_modes) [1/m per unit modal coordinate]."""

    def girder_midspan_modes(self) -> np.ndarray:
        """Downward midspan deflection (n_girders, n_modes) per unit modal coordinate [m]."""

    def girder_midspan_strain_modes(self) -> np.ndarray:
        """Bottom-fibre strain (n_girders, n_modes) per unit modal coordinate [-]."""


@runtime_checkable
class WheelLineSource(Protocol):
    """A bridge that gives its mode shapes along wheel lines exactly (optional, faster)."""

    def wheel_lines(self, line_y_m):
        """:class:`~vbisim.bridge.wheel_lines.WheelLines` on the lines ``y = line_y_m`` [m]."""
