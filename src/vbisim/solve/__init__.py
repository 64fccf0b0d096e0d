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

    Parameters
    ----------
    vehicle : vbisim.vehicle.Vehicle
        The truck (M, C, K and its wheels), e.g. ``build_vehicle(load_preset("vehicle", ...))``.
    road : vbisim.road.RoadProfile
        Elevations of the two wheel tracks along the running distance [m].
    scenario : Scenario
        Speed, approach, evaluation window, exit, lateral offset, time step.
    bridge : vbisim.bridge.ModalBridge, optional
        The bridge's modal model (Eq. 17 interface); None for the rigid surface.
    modal_history : bool
        Keep the bridge's modal coordinates in the result.

    Returns
    -------
    vbisim.result.SimulationResult
        Histories in SI units: wheel loads, vehicle DOFs, girder deflections and strains.

    References
    ----------
    .. [1] M. Kawatani and C. W. Kim, "Computer simulation for dynamic wheel loads of heavy
       vehicles", Structural Engineering and Mechanics 12(4):409-428 (2001), Eqs. (5)-(17)
       (vehicle, contact and coupled equations).
    .. [2] N. M. Newmark, "A method of computation for structural dynamics", Journal of the
       Engineering Mechanics Division (ASCE) 85(EM3):67-94 (1959) (beta = 1/4, gamma = 1/2).
    """
    check_on_deck(vehicle, bridge, scenario.lateral_offset_m)
    with _one_blas_thread():
        if bridge is None:
            return simulate_rigid(vehicle, road, scenario)
        return simulate_coupled(vehicle, road, scenario, bridge, modal_history=modal_history)


_BLAS = None
_BLAS_MODULES = -1


def _one_blas_thread():
    """A context limiting BLAS to one thread. The thread pools are discovered once
    (``threadpoolctl.ThreadpoolController``) and again only when modules were imported since,
    which is how a new BLAS gets loaded (scipy's OpenBLAS, with ``scipy.linalg``, may come
    after the first simulation: a simulation itself imports no scipy); ``threadpool_limits``
    would search the loaded libraries again at every call, about 1 ms, as long as a short
    simulation."""
    import sys

    global _BLAS, _BLAS_MODULES
    loaded = len(sys.modules)
    if _BLAS is None or loaded != _BLAS_MODULES:
        from threadpoolctl import ThreadpoolController

        _BLAS = ThreadpoolController()
        _BLAS_MODULES = len(sys.modules)  # threadpoolctl's own imports included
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
