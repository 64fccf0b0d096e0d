"""Time integration and the simulation pipeline."""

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
    with _one_blas_thread():
        if bridge is None:
            return simulate_rigid(vehicle, road, scenario)
        return simulate_coupled(vehicle, road, scenario, bridge, modal_history=modal_history)


_BLAS = None


def _one_blas_thread():
    """A context limiting BLAS to one thread. The thread pools are discovered once per process
    (``threadpoolctl.ThreadpoolController``, at the first simulation: numpy's and scipy's
    OpenBLAS are loaded by then); ``threadpool_limits`` would search the loaded libraries
    again at every call, about 1 ms, as long as a short simulation."""
    global _BLAS
    if _BLAS is None:
        from threadpoolctl import ThreadpoolController

        _BLAS = ThreadpoolController()
    return _BLAS.limit(limits=1, user_api="blas")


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
