"""Dense reference of the coupled step (tests and benchmarks): the contact modal vectors of a
whole run, precomputed (``n_w x n_t x n_modes``), and the full ``M, C, K`` and force of the
coupled system at one instant, to be integrated by :func:`vbisim.solve.newmark_varying`.

Same equations as :mod:`vbisim.solve.coupled` (its docstring): Eq. (1) with Eqs. (5)-(19).
The solver does not use these; they are the plain per-step path it is tested and timed
against.
"""

from __future__ import annotations

import numpy as np

from vbisim.vehicle.model import Vehicle


def wheel_paths(bridge, vehicle: Vehicle, x_front: np.ndarray, lateral_offset_m: float):
    """Modal vectors of every contact along the run and their x-derivatives (reference for
    tests and the dense path; the solver itself evaluates them step by step).

    Returns ``phi, dphi`` of shape (n_w, n_t, n_modes) [1/sqrt(kg)], [1/(m sqrt(kg))].
    """
    n_m = bridge.n_modes
    phi = np.zeros((vehicle.n_wheels, x_front.size, n_m))
    dphi = np.zeros_like(phi)
    for w in range(vehicle.n_wheels):
        xw = x_front + vehicle.wheel_offset_m[w]
        yw = lateral_offset_m + vehicle.wheel_y_m[w]
        on = (xw >= 0.0) & (xw <= bridge.span_m)
        if on.any():
            phi[w, on] = bridge.modal_load(xw[on], yw)
            dphi[w, on] = bridge.modal_load_slope(xw[on], yw)
    return phi, dphi


def coupled_matrices(vehicle: Vehicle, omega, xi, phi_w, dphi_w, speed):
    """Dense M, C, K of the coupled system at one instant (reference implementation).

    ``phi_w``, ``dphi_w``: (n_w, n_m) contact modal vectors and slopes at that instant;
    ``xi`` = 2 zeta omega per mode. DOF order ``[q, a]``.
    """
    nv, nm = vehicle.n_dof, omega.size
    B, k, c = vehicle.tyre_b, vehicle.tyre_k, vehicle.tyre_c
    M = np.zeros((nv + nm, nv + nm))
    M[:nv, :nv] = vehicle.M
    M[nv:, nv:] = np.eye(nm)
    C = np.zeros_like(M)
    K = np.zeros_like(M)
    C[:nv, :nv] = vehicle.C
    K[:nv, :nv] = vehicle.K
    C[nv:, nv:] = np.diag(xi) + (phi_w.T * c) @ phi_w
    K[nv:, nv:] = np.diag(omega**2) + (phi_w.T * k) @ phi_w + speed * (phi_w.T * c) @ dphi_w
    C[:nv, nv:] = -(B * c) @ phi_w
    K[:nv, nv:] = -(B * k) @ phi_w - speed * (B * c) @ dphi_w
    C[nv:, :nv] = -(phi_w.T * c) @ B.T
    K[nv:, :nv] = -(phi_w.T * k) @ B.T
    return M, C, K


def coupled_force(vehicle: Vehicle, phi_w, r, rd):
    """Right-hand side ``[f_v, f_b]`` at one instant: road input and static wheel loads."""
    k, c = vehicle.tyre_k, vehicle.tyre_c
    road = k * r + c * rd
    f_v = -vehicle.tyre_b @ road
    f_b = phi_w.T @ (vehicle.static_load_N + road)
    return np.concatenate([f_v, f_b])
