"""Coupled bridge-vehicle interaction: Eq. (1) with Eqs. (5)-(19), Newmark-beta.

Unknowns: the vehicle DOFs ``q`` (from static equilibrium) and the bridge's normal coordinates
``a`` (mass-normalised modes, Eq. 2). For wheel ``w`` at road position ``x_w(t)`` and lateral
position ``y_w``, ``phi_w = Phi^T Psi_w`` is the modal vector of its contact point (Eq. 17), and
``phi'_w`` its derivative along x. The contact relative displacement is (Eq. 16)::

    Z0_w = phi_w . a - r_w,     Z0_w' = phi_w . a' + v phi'_w . a - r_w'

(the middle term is the convective part of the moving contact's rate, kept exactly). With the
tyre force ``v_w = k_w (b_w . q - Z0_w) + c_w (b_w . q' - Z0_w')`` (Eqs. 14-15) and the wheel
load ``P_w = P_static,w + v_w`` (Eqs. 18-19) acting downward on the deck (Eq. 3)::

    M q'' + C q' + K q = sum_w b_w (k_w Z0_w + c_w Z0_w')
    a'' + diag(2 zeta omega) a' + diag(omega^2) a = sum_w phi_w P_w

Moving everything in ``(q, a)`` to the left gives time-varying matrices; the convective term
makes them unsymmetric. A wheel off the span has ``phi_w = 0``: it runs on the rigid approach
or exit road.

Each Newmark step solves the effective system without forming it. The vehicle block is
constant (its inverse is precomputed), the bridge block is diagonal plus a rank-``n_w``
coupling, so eliminating through the contact variables ``z_w = h_w . a`` leaves an
``n_w x n_w`` system per step (``h_w = (k_w + a1 c_w) phi_w + v c_w phi'_w``). The dense
reference :func:`coupled_matrices` with :func:`vbisim.solve.newmark_varying` gives the same
answer (tested), at a hundredth of the speed.
"""

from __future__ import annotations

import numpy as np

from vbisim._jit import FASTMATH, njit
from vbisim.result import SimulationResult
from vbisim.road.profile import RoadProfile
from vbisim.solve.newmark import newmark_coefficients
from vbisim.solve.rigid import check_lift_off, crossing_result, wheel_road_input
from vbisim.solve.scenario import Scenario
from vbisim.vehicle.model import Vehicle


def wheel_paths(bridge, vehicle: Vehicle, x_front: np.ndarray, lateral_offset_m: float):
    """Modal vectors of every contact along the run and their x-derivatives.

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


@njit(fastmath=FASTMATH)
def _contact_rows(kind, X, V, S, amp, span, line, offset, xf, ptr, P, dP):  # pragma: no cover
    """Contact modal vectors ``P`` and slopes ``dP`` (n_w, n_m) of every wheel with the first
    axle at ``xf`` [m], from the wheel-line tables (:mod:`vbisim.bridge.wheel_lines`);
    ``ptr`` (n_w,) remembers each wheel's element (wheels move forward: amortised O(1))."""
    nw, nm = P.shape
    nk = X.size
    for w in range(nw):
        xw = xf + offset[w]
        if xw < 0.0 or xw > span:
            for i in range(nm):
                P[w, i] = 0.0
                dP[w, i] = 0.0
            continue
        if kind == 2:  # closed-form sine modes, sin/cos(n theta) by rotation
            kx = np.pi / span
            c1 = np.cos(kx * xw)
            s1 = np.sin(kx * xw)
            cn = c1
            sn = s1
            for i in range(nm):
                P[w, i] = amp * sn
                dP[w, i] = amp * kx * (i + 1) * cn
                cn, sn = cn * c1 - sn * s1, sn * c1 + cn * s1
            continue
        p = ptr[w]
        while p > 0 and xw < X[p]:
            p -= 1
        while p < nk - 2 and xw >= X[p + 1]:
            p += 1
        ptr[w] = p
        h = X[p + 1] - X[p]
        s = (xw - X[p]) / h
        ln = line[w]
        if kind == 0:  # bilinear plate field along a line: linear, element slope ahead
            for i in range(nm):
                v0 = V[ln, p, i]
                P[w, i] = v0 + s * (V[ln, p + 1, i] - v0)
                dP[w, i] = S[ln, p, i]
        else:  # cubic Hermite
            s2 = s * s
            s3 = s2 * s
            h00 = 2.0 * s3 - 3.0 * s2 + 1.0
            h10 = (s3 - 2.0 * s2 + s) * h
            h01 = 3.0 * s2 - 2.0 * s3
            h11 = (s3 - s2) * h
            d00 = (6.0 * s2 - 6.0 * s) / h
            d10 = 3.0 * s2 - 4.0 * s + 1.0
            d01 = -d00
            d11 = 3.0 * s2 - 2.0 * s
            for i in range(nm):
                v0 = V[ln, p, i]
                t0 = S[ln, p, i]
                v1 = V[ln, p + 1, i]
                t1 = S[ln, p + 1, i]
                P[w, i] = h00 * v0 + h10 * t0 + h01 * v1 + h11 * t1
                dP[w, i] = d00 * v0 + d10 * t0 + d01 * v1 + d11 * t1


@njit(fastmath=FASTMATH)
def _solve_in_place(A, b):  # pragma: no cover - Gaussian elimination, partial pivoting
    n = b.size
    for col in range(n):
        piv = col
        for r in range(col + 1, n):
            if abs(A[r, col]) > abs(A[piv, col]):
                piv = r
        if piv != col:
            for j in range(n):
                A[col, j], A[piv, j] = A[piv, j], A[col, j]
            b[col], b[piv] = b[piv], b[col]
        inv = 1.0 / A[col, col]
        for r in range(col + 1, n):
            f = A[r, col] * inv
            for j in range(col + 1, n):
                A[r, j] -= f * A[col, j]
            b[r] -= f * b[col]
    for r in range(n - 1, -1, -1):
        s = b[r]
        for j in range(r + 1, n):
            s -= A[r, j] * b[j]
        b[r] = s / A[r, r]


@njit(fastmath=FASTMATH)
def _coupled_kernel(
    Tq, Tqd, Tqdd, Y, B, F, k, c, g, Ps,
    xi, Dinv, speed,
    kind, X, V, S, amp, span, line, offset,
    x, r, rd, Gm, Gs,
    c0, c1, c2, c3, c4, c5, dt, gamma,
    q, qd, qdd, a, ad, add,
    wc_out, load_out, racc_out, rstat_out,
):  # pragma: no cover  # fmt: skip
    """Newmark steps 1..n_t-1 of the coupled system (module docstring), in place.

    Inputs: the constant vehicle operators ``Tq, Tqd, Tqdd`` (predictor ``Sv^-1 (a_k M + a_l
    C)``), ``Y = Sv^-1 B``, ``F = I - diag(g) B^T Y``; tyre ``k, c``, ``g = k + a1 c``, static
    loads ``Ps``; bridge ``xi = 2 zeta omega``, ``Dinv = 1/(omega^2 + a0 + a1 xi)``; the
    wheel-line tables; the first-axle path ``x`` and road input ``r, rd`` (n_t, n_w); output
    projections ``Gm`` (girder midspan per mode) and ``Gs = Gm / omega^2``.
    State: ``q, qd, qdd`` (n_t, n_v) and ``a`` (n_t, n_m) hold row 0 on entry and are filled;
    ``ad, add`` (n_m,) are the current bridge velocity and acceleration.
    Outputs per step: contact deflection ``wc_out`` and wheel load ``load_out`` (n_t, n_w),
    girder acceleration ``racc_out`` and static deflection ``rstat_out`` (n_t, n_g).
    """
    n_t = x.size
    nv = q.shape[1]
    nm = a.shape[1]
    nw = k.size
    ng = Gm.shape[0]
    vc = speed * c
    P = np.zeros((nw, nm))
    dP = np.zeros((nw, nm))
    PD = np.empty((nw, nm))
    H = np.empty((nw, nm))
    ptr = np.zeros(nw, dtype=np.int64)
    ca = np.empty(nm)
    rbD = np.empty(nm)
    fs = np.empty(nm)
    cq = np.empty(nv)
    qv = np.empty(nv)
    u = np.empty(nw)
    fw = np.empty(nw)
    phic = np.empty(nw)
    road = np.empty(nw)
    beta_ = np.empty(nw)
    sigma = np.empty(nw)
    sn = np.empty(nw)
    zz = np.empty(nw)
    E = np.empty((nw, nw))
    A = np.empty((nw, nw))
    z = np.empty(nw)

    # row 0 of the outputs, from the initial state
    _contact_rows(kind, X, V, S, amp, span, line, offset, x[0], ptr, P, dP)
    _outputs_at(0, P, dP, Gm, Gs, B, k, c, Ps, speed, q, qd, a, ad, add, r, rd,
                wc_out, load_out, racc_out, rstat_out)  # fmt: skip

    for n in range(n_t - 1):
        m = n + 1
        _contact_rows(kind, X, V, S, amp, span, line, offset, x[m], ptr, P, dP)
        # Newmark history terms (vbisim.solve.newmark): ca = a1 a + a4 a' + a5 a''
        for i in range(nv):
            cq[i] = c1 * q[n, i] + c4 * qd[n, i] + c5 * qdd[n, i]
        for i in range(nm):
            cai = c1 * a[n, i] + c4 * ad[i] + c5 * add[i]
            ca[i] = cai
            rbD[i] = c0 * a[n, i] + c2 * ad[i] + c3 * add[i] + xi[i] * cai
        # per wheel: road input, the history part of the contact rate, modal load weights
        for w in range(nw):
            rw = k[w] * r[m, w] + c[w] * rd[m, w]
            s = 0.0
            for i in range(nm):
                s += P[w, i] * ca[i]
            bcq = 0.0
            for i in range(nv):
                bcq += B[i, w] * cq[i]
            road[w] = rw
            phic[w] = s
            u[w] = rw + c[w] * s
            fw[w] = Ps[w] + rw + c[w] * (s - bcq)
        for i in range(nm):
            s = rbD[i]
            t = 0.0
            for w in range(nw):
                s += P[w, i] * fw[w]
                t += P[w, i] * Ps[w]
            rbD[i] = s * Dinv[i]
            fs[i] = t
        # contact elimination: z_w = h_w . a,  (I + E F) z = beta + E G sigma
        for w in range(nw):
            gw = g[w]
            vw = vc[w]
            for i in range(nm):
                PD[w, i] = P[w, i] * Dinv[i]
                H[w, i] = gw * P[w, i] + vw * dP[w, i]
        for j in range(nw):
            s = 0.0
            for i in range(nm):
                s += H[j, i] * rbD[i]
            beta_[j] = s
            for w in range(nw):
                t = 0.0
                for i in range(nm):
                    t += H[j, i] * PD[w, i]
                E[j, w] = t
        for i in range(nv):
            s = 0.0
            for j in range(nv):
                s += Tq[i, j] * q[n, j] + Tqd[i, j] * qd[n, j] + Tqdd[i, j] * qdd[n, j]
            for w in range(nw):
                s -= Y[i, w] * u[w]
            qv[i] = s
        for w in range(nw):
            s = 0.0
            for i in range(nv):
                s += B[i, w] * qv[i]
            sigma[w] = g[w] * s
        for j in range(nw):
            s = beta_[j]
            for w in range(nw):
                t = 1.0 if j == w else 0.0
                for l in range(nw):
                    t += E[j, l] * F[l, w]
                A[j, w] = t
                s += E[j, w] * sigma[w]
            z[j] = s
        _solve_in_place(A, z)
        for i in range(nv):
            s = qv[i]
            for w in range(nw):
                s += Y[i, w] * z[w]
            q[m, i] = s
        for w in range(nw):
            s = 0.0
            for i in range(nv):
                s += B[i, w] * q[m, i]
            sn[w] = s
            zz[w] = z[w] - g[w] * s
        for i in range(nm):
            s = rbD[i]
            for w in range(nw):
                s -= PD[w, i] * zz[w]
            a[m, i] = s
        # Newmark updates
        for i in range(nv):
            acc = c0 * (q[m, i] - q[n, i]) - c2 * qd[n, i] - c3 * qdd[n, i]
            qd[m, i] = qd[n, i] + dt * ((1.0 - gamma) * qdd[n, i] + gamma * acc)
            qdd[m, i] = acc
        for i in range(nm):
            acc = c0 * (a[m, i] - a[n, i]) - c2 * ad[i] - c3 * add[i]
            ad[i] = ad[i] + dt * ((1.0 - gamma) * add[i] + gamma * acc)
            add[i] = acc
        # outputs: contact deflection, wheel load (Eqs. 14-19), girder responses
        for w in range(nw):
            s = 0.0
            for i in range(nm):
                s += P[w, i] * a[m, i]
            wc_out[m, w] = s
            bqd = 0.0
            for i in range(nv):
                bqd += B[i, w] * qd[m, i]
            # k Z0 + c Z0' = z - c phic - road  (Z0' = phi.a' + v phi'.a - r', a' = a1 a - ca)
            load_out[m, w] = Ps[w] + k[w] * sn[w] + c[w] * bqd - (z[w] - c[w] * phic[w] - road[w])
        for j in range(ng):
            s = 0.0
            t = 0.0
            for i in range(nm):
                s += Gm[j, i] * add[i]
                t += Gs[j, i] * fs[i]
            racc_out[m, j] = s
            rstat_out[m, j] = t


@njit(fastmath=FASTMATH)
def _outputs_at(m, P, dP, Gm, Gs, B, k, c, Ps, speed, q, qd, a, ad, add, r, rd,
                wc_out, load_out, racc_out, rstat_out):  # pragma: no cover  # fmt: skip
    """Outputs of row ``m`` from the state directly (used for the initial row)."""
    nw, nm = P.shape
    nv = q.shape[1]
    for w in range(nw):
        wc = 0.0
        wd = 0.0
        for i in range(nm):
            wc += P[w, i] * a[m, i]
            wd += P[w, i] * ad[i] + speed * dP[w, i] * a[m, i]
        bq = 0.0
        bqd = 0.0
        for i in range(nv):
            bq += B[i, w] * q[m, i]
            bqd += B[i, w] * qd[m, i]
        wc_out[m, w] = wc
        load_out[m, w] = Ps[w] + k[w] * (bq - wc + r[m, w]) + c[w] * (bqd - wd + rd[m, w])
    for j in range(Gm.shape[0]):
        s = 0.0
        t = 0.0
        for i in range(nm):
            s += Gm[j, i] * add[i]
            f = 0.0
            for w in range(nw):
                f += P[w, i] * Ps[w]
            t += Gs[j, i] * f
        racc_out[m, j] = s
        rstat_out[m, j] = t


def wheel_line_tables(bridge, vehicle: Vehicle, lateral_offset_m: float):
    """The bridge's mode shapes along the vehicle's wheel lines and each wheel's line index.

    Returns ``(lines, line_of_wheel)``: a :class:`~vbisim.bridge.wheel_lines.WheelLines`
    (exact for a :class:`~vbisim.bridge.ModalBridge`, sampled to a measured tolerance for
    any other :class:`~vbisim.bridge.protocol.ModalDeck`) and (n_w,) indices into it.
    """
    from vbisim.bridge.wheel_lines import wheel_lines  # not at import: vbisim.bridge pulls scipy

    yw = lateral_offset_m + np.asarray(vehicle.wheel_y_m, dtype=float)
    lines = wheel_lines(bridge, yw)
    index = np.array([lines.line_index(y) for y in yw], dtype=np.int64)
    if lines.kind == "sine":
        index[:] = 0
    return lines, index


def contact_rows(lines, line_of_wheel, offset_m, x_front: float):
    """Contact modal vectors and slopes (n_w, n_m) with the first axle at ``x_front`` [m],
    evaluated exactly as the kernel does."""
    nw = len(line_of_wheel)
    P = np.zeros((nw, lines.n_modes))
    dP = np.zeros_like(P)
    _contact_rows(
        lines.code, lines.knots_m, lines.values, lines.slopes, lines.amplitude, lines.span_m,
        np.asarray(line_of_wheel, dtype=np.int64), np.asarray(offset_m, dtype=float),
        float(x_front), np.zeros(nw, dtype=np.int64), P, dP,
    )  # fmt: skip
    return P, dP


def simulate_coupled(
    vehicle: Vehicle, road: RoadProfile, scenario: Scenario, bridge
) -> SimulationResult:
    """Simulate ``vehicle`` crossing ``bridge`` (a :class:`~vbisim.bridge.protocol.ModalDeck`,
    e.g. a ``ModalBridge``) on ``road``.

    The bridge starts at rest; the vehicle in static equilibrium on the approach
    (``scenario.initial_state``). The evaluation window is the span. Memory: the wheel-line
    tables (independent of the run length) plus the output histories.
    """
    x = scenario.front_axle_path(vehicle.length_m)
    road.require(*scenario.road_range(vehicle.length_m), what="the run (approach + span + exit)")
    v = float(scenario.speed_m_s)
    r, rd = wheel_road_input(vehicle, road, x, v)
    lines, line_of_wheel = wheel_line_tables(bridge, vehicle, scenario.lateral_offset_m)
    offset = np.ascontiguousarray(vehicle.wheel_offset_m, dtype=float)
    omega = np.asarray(bridge.omega_rad_s, dtype=float)
    xi = 2.0 * np.asarray(bridge.damping_ratio, dtype=float) * omega
    nv, nm, nt = vehicle.n_dof, omega.size, x.size
    c0, c1, c2, c3, c4, c5 = newmark_coefficients(scenario.dt_s, scenario.beta, scenario.gamma)

    q = np.zeros((nt, nv))
    qd = np.zeros_like(q)
    qdd = np.zeros_like(q)
    a = np.zeros((nt, nm))
    # Initial state: bridge at rest; vehicle in static equilibrium on the road at the start.
    P0, dP0 = contact_rows(lines, line_of_wheel, offset, x[0])
    if nv and scenario.initial_state == "road":
        z00 = P0 @ a[0] - r[0]
        q[0] = np.linalg.solve(vehicle.K, vehicle.tyre_b @ (vehicle.tyre_k * z00))
    M0, C0, K0 = coupled_matrices(vehicle, omega, xi, P0, dP0, v)
    u0 = np.concatenate([q[0], a[0]])
    acc0 = np.linalg.solve(M0, coupled_force(vehicle, P0, r[0], rd[0]) - K0 @ u0)
    qdd[0] = acc0[:nv]
    ad = np.zeros(nm)
    add = np.ascontiguousarray(acc0[nv:])

    # Constant vehicle operators of the eliminated step (module docstring).
    B = np.ascontiguousarray(vehicle.tyre_b, dtype=float)
    k = np.ascontiguousarray(vehicle.tyre_k, dtype=float)
    c = np.ascontiguousarray(vehicle.tyre_c, dtype=float)
    g = k + c1 * c
    Sv = vehicle.K + c0 * vehicle.M + c1 * vehicle.C
    Sv_inv = np.linalg.inv(Sv) if nv else np.zeros((0, 0))
    Mv, Cv = vehicle.M, vehicle.C
    Tq, Tqd, Tqdd = (
        np.ascontiguousarray(Sv_inv @ (ca_ * Mv + cc_ * Cv))
        for ca_, cc_ in ((c0, c1), (c2, c4), (c3, c5))
    )
    Y = np.ascontiguousarray(Sv_inv @ B)
    F = np.ascontiguousarray(np.eye(k.size) - g[:, None] * (B.T @ Y))
    Dinv = 1.0 / (omega**2 + c0 + c1 * xi)

    girders = np.ascontiguousarray(bridge.girder_midspan_modes(), dtype=float)  # (n_g, n_m)
    ng = girders.shape[0]
    wc = np.empty((nt, k.size))
    load = np.empty((nt, k.size))
    racc = np.empty((nt, ng))
    rstat = np.empty((nt, ng))
    _coupled_kernel(
        Tq, Tqd, Tqdd, Y, B, F, k, c, g, np.ascontiguousarray(vehicle.static_load_N, dtype=float),
        xi, Dinv, v,
        lines.code, lines.knots_m, lines.values, lines.slopes, lines.amplitude, lines.span_m,
        line_of_wheel, offset,
        x, r, rd, girders, np.ascontiguousarray(girders / omega**2),
        c0, c1, c2, c3, c4, c5, float(scenario.dt_s), float(scenario.gamma),
        q, qd, qdd, a, ad, add,
        wc, load, racc, rstat,
    )  # fmt: skip

    has_strain = getattr(bridge, "has_strain", True)
    strain_modes = np.asarray(bridge.girder_midspan_strain_modes()) if has_strain else None
    check_lift_off(vehicle.wheel_ids, load)
    wc -= r  # the contact relative displacement Z0 = w - r (Eq. 16)

    return crossing_result(
        vehicle,
        road,
        scenario,
        x,
        q,
        qd,
        qdd,
        load,
        r,
        wc,
        run_m=bridge.span_m,
        bridge_name=bridge.name,
        meta={"n_modes": nm},
        response_ids=tuple(bridge.girder_ids),
        response_w_m=a @ girders.T,
        response_acc_m_s2=racc,
        response_strain=None if strain_modes is None else a @ strain_modes.T,
        static_response_w_m=rstat,
        modal_coordinates=a,
    )
