"""Time integration and the simulation pipeline."""

from threadpoolctl import threadpool_limits

from vbisim.solve.checks import OffDeckError, check_on_deck
from vbisim.solve.coupled import simulate_coupled
from vbisim.solve.newmark import NewmarkResult, newmark, newmark_varying
from vbisim.solve.rigid import LiftOffWarning, simulate_rigid, wheel_road_input
from vbisim.solve.scenario import Scenario


def simulate(vehicle, road, scenario, bridge=None, modal_history=False):
    """Simulate one crossing and return a :class:`~vbisim.result.SimulationResult`.

    ``bridge=None`` is the rigid road surface (:func:`simulate_rigid`); a modal bridge model
    gives the coupled solution (:func:`simulate_coupled`). Raises
    :class:`~vbisim.solve.checks.OffDeckError` if a wheel would run off the deck. BLAS runs on
    one thread inside (the matrices are small: more threads only add synchronisation, 5-15x
    slower with 100 modes). ``modal_history=True`` also keeps the bridge's modal coordinates
    (``result.modal_coordinates``, n_t x n_modes; ``None`` otherwise).
    """
    check_on_deck(vehicle, bridge, scenario.lateral_offset_m)
    with threadpool_limits(limits=1, user_api="blas"):
        if bridge is None:
            return simulate_rigid(vehicle, road, scenario)
        return simulate_coupled(vehicle, road, scenario, bridge, modal_history=modal_history)


__all__ = [
    "LiftOffWarning",
    "NewmarkResult",
    "OffDeckError",
    "Scenario",
    "check_on_deck",
    "newmark",
    "newmark_varying",
    "simulate",
    "simulate_coupled",
    "simulate_rigid",
    "wheel_road_input",
]
