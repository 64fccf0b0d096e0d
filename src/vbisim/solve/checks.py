"""Physics checks that every entry point to the solver enforces.

:func:`vbisim.solve.simulate` calls them, so a crossing set up from a notebook is refused
exactly like one from ``python -m validate`` (whose ``validate.build`` reports the same
failures as one-line config errors naming the key). See docs/architecture.md, Solver.
"""

from __future__ import annotations

import numpy as np


class OffDeckError(ValueError):
    """A wheel of the vehicle would run off the bridge deck.

    Attributes
    ----------
    lateral_offset_m : the offending offset of the vehicle centreline [m] (left +)
    allowed_m : (lo, hi), the offsets that keep every wheel on the deck [m]
    detail : which vehicle, which bridge and the deck's lateral extent
    """

    def __init__(self, lateral_offset_m: float, allowed_m: tuple[float, float], detail: str):
        self.lateral_offset_m = lateral_offset_m
        self.allowed_m = allowed_m
        self.detail = detail
        lo, hi = allowed_m
        super().__init__(
            f"lateral_offset_m = {lateral_offset_m:g} m puts a wheel off the deck; allowed: "
            f"{lo:.3f} .. {hi:.3f} m ({detail})"
        )


def on_deck_offsets_m(vehicle, bridge) -> tuple[float, float]:
    """Range of vehicle-centreline offsets [m] (left +) that keep every wheel of ``vehicle``
    within the deck's lateral extent ``bridge.deck_y_range_m`` [m] (edges included)."""
    lo, hi = bridge.deck_y_range_m
    y = np.asarray(vehicle.wheel_y_m, dtype=float)
    if y.size == 0:
        return float(lo), float(hi)
    return float(lo - y.min()), float(hi - y.max())


def check_on_deck(vehicle, bridge, lateral_offset_m: float) -> None:
    """Raise :class:`OffDeckError` if a wheel at ``vehicle.wheel_y_m + lateral_offset_m`` [m]
    lies outside ``bridge.deck_y_range_m`` [m]. ``bridge=None`` (rigid road) always passes."""
    if bridge is None:
        return
    lo, hi = bridge.deck_y_range_m
    y = np.asarray(vehicle.wheel_y_m, dtype=float) + lateral_offset_m
    if y.size and (y.min() < lo or y.max() > hi):
        raise OffDeckError(
            lateral_offset_m,
            on_deck_offsets_m(vehicle, bridge),
            f"keeps every wheel of {vehicle.name} on the deck of {bridge.name} "
            f"(y = {lo:.2f} .. {hi:.2f} m)",
        )
