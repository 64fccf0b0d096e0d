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


def plain_loop(vehicle: Vehicle, road, scenario, bridge, start: int = 0, n_steps=None):
    """The coupled crossing as a plain per-step numpy loop of the same equations: at every
    step the contact modal vectors and slopes from the bridge itself (``modal_load``,
    ``modal_load_slope``, Eq. 17) and the road under each wheel, the dense coupled ``M, C, K``
    and force (:func:`coupled_matrices`, :func:`coupled_force`), one Newmark step
    (average acceleration by default) by ``np.linalg.solve`` of the effective system, and the
    wheel loads (Eqs. 14-19) and girder midspan deflections.

    This is what the compiled solver is timed against (``benchmarks/bench_crossing.py``,
    ``bench_coupled.py``) and tested equal to. It runs the steps ``start .. start + n_steps``
    of the scenario's path (default: all), starting there from the bridge at rest and the
    vehicle in static equilibrium on the road (the solver's initial state when ``start`` is
    0). Returns ``(load, w)``: wheel loads [N] (n, n_w) and girder deflections [m] (n, n_g).
    """
    from vbisim.solve.newmark import newmark_coefficients

    x = scenario.front_axle_path(vehicle.length_m)[start:]
    if n_steps is not None:
        x = x[: n_steps + 1]
    v, dt = float(scenario.speed_m_s), float(scenario.dt_s)
    omega = np.asarray(bridge.omega_rad_s, dtype=float)
    xi = 2.0 * np.asarray(bridge.damping_ratio, dtype=float) * omega
    G = np.asarray(bridge.girder_midspan_modes(), dtype=float)
    nv, nm, nw = vehicle.n_dof, omega.size, vehicle.n_wheels
    y = scenario.lateral_offset_m + np.asarray(vehicle.wheel_y_m, dtype=float)
    B, k, c = vehicle.tyre_b, vehicle.tyre_k, vehicle.tyre_c
    c0, c1, c2, c3, c4, c5 = newmark_coefficients(dt, scenario.beta, scenario.gamma)
    gamma = scenario.gamma

    def contact(xf):
        phi, dphi = np.zeros((nw, nm)), np.zeros((nw, nm))
        r, rd = np.empty(nw), np.empty(nw)
        for w in range(nw):
            xw = np.array([xf + vehicle.wheel_offset_m[w]])
            if 0.0 <= xw[0] <= bridge.span_m:
                phi[w] = bridge.modal_load(xw, y[w])[0]
                dphi[w] = bridge.modal_load_slope(xw, y[w])[0]
            r[w] = road.elevation(xw, vehicle.wheel_sides[w])[0]
            rd[w] = v * road.slope(xw, vehicle.wheel_sides[w])[0]
        return phi, dphi, r, rd

    def outputs(i, u, ud, phi, dphi, r, rd):
        q, a, qd, ad = u[:nv], u[nv:], ud[:nv], ud[nv:]
        z0 = phi @ a - r
        z0d = phi @ ad + v * (dphi @ a) - rd
        load[i] = vehicle.static_load_N + k * (B.T @ q - z0) + c * (B.T @ qd - z0d)
        w_g[i] = G @ a

    n = x.size
    load, w_g = np.empty((n, nw)), np.empty((n, G.shape[0]))
    phi, dphi, r, rd = contact(x[0])
    u = np.zeros(nv + nm)
    if nv and scenario.initial_state == "road":
        u[:nv] = np.linalg.solve(vehicle.K, B @ (k * -r))
    ud = np.zeros_like(u)
    M, C, K = coupled_matrices(vehicle, omega, xi, phi, dphi, v)
    udd = np.linalg.solve(M, coupled_force(vehicle, phi, r, rd) - C @ ud - K @ u)
    outputs(0, u, ud, phi, dphi, r, rd)
    for i in range(1, n):
        phi, dphi, r, rd = contact(x[i])
        M, C, K = coupled_matrices(vehicle, omega, xi, phi, dphi, v)
        rhs = (
            coupled_force(vehicle, phi, r, rd)
            + M @ (c0 * u + c2 * ud + c3 * udd)
            + C @ (c1 * u + c4 * ud + c5 * udd)
        )
        u_new = np.linalg.solve(K + c0 * M + c1 * C, rhs)
        udd_new = c0 * (u_new - u) - c2 * ud - c3 * udd
        ud = ud + dt * ((1.0 - gamma) * udd + gamma * udd_new)
        u, udd = u_new, udd_new
        outputs(i, u, ud, phi, dphi, r, rd)
    return load, w_g
