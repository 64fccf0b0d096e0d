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
answer (tested), 80-300 times slower (``benchmarks/bench_coupled.py``, docs/performance.md).

Memory is flat in the run length: the kernel evaluates ``phi_w`` and ``phi'_w`` at each step
from the mode shapes along the wheel lines (:mod:`vbisim.bridge.wheel_lines`: exact tables
of the bridge's own interpolation, or the closed-form sines), and computes the wheel loads,
contact displacements, girder accelerations and static deflections as it goes, so a run holds
only its output histories. :func:`wheel_paths` (the precomputed ``n_w x n_t x n_modes`` arrays)
remains as the reference for tests.
"""

from __future__ import annotations

import numpy as np

from vbisim._jit import KERNEL, njit
from vbisim.result import SimulationResult
from vbisim.road.profile import RoadProfile
from vbisim.solve.newmark import newmark_coefficients
from vbisim.solve.rigid import check_lift_off, crossing_result, wheel_road_input
from vbisim.solve.scenario import Scenario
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


LANES = 8
"""The kernel pads the mode axis to a multiple of this (zero modes), so that its loops over
modes run as whole SIMD vectors (8 doubles = one AVX-512 register)."""

RESYNC_STEPS = 256
"""Sine modes: the contact angles advance by a fixed rotation each step and are recomputed
exactly (``cos``, ``sin``) every this many steps (rotation round-off stays below ~1e-13)."""


@njit(**KERNEL)
def _contact_rows(kind, X, V, S, amp, span, nmodes, line, same, offset, xf, ptr, cth, sth, P, dP):
    """Contact modal vectors ``P`` and slopes ``dP`` (n_w, n_pad) of every wheel with the
    first axle at ``xf`` [m], from the wheel-line tables (:mod:`vbisim.bridge.wheel_lines`).

    ``ptr`` (n_w,) remembers each wheel's element (wheels move forward: amortised O(1)).
    ``kind == 2`` (sine modes) takes ``cos``/``sin`` of each wheel's angle ``pi x_w / L`` from
    ``cth, sth`` and builds ``sin(n theta)``, ``cos(n theta)`` for n = 1..nmodes by rotation:
    n = 1..8 one after the other, then in blocks of 8 (one vector rotation by 8 theta).
    ``same[w]`` is an earlier wheel with the same offset on the same line (rows copied) or -1.
    """
    nw, nm = P.shape
    nk = X.size
    for w in range(nw):
        twin = same[w]
        if twin >= 0:  # an earlier wheel at the same point of the same line: same rows
            for i in range(nm):
                P[w, i] = P[twin, i]
                dP[w, i] = dP[twin, i]
            ptr[w] = ptr[twin]
            continue
        xw = xf + offset[w]
        if xw < 0.0 or xw > span:
            for i in range(nm):
                P[w, i] = 0.0
                dP[w, i] = 0.0
            continue
        if kind == 2:
            kx = np.pi / span
            c1 = cth[w]
            s1 = sth[w]
            cn = c1
            sn = s1
            head = min(nmodes, 8)
            for i in range(head):
                P[w, i] = sn
                dP[w, i] = cn
                cn, sn = cn * c1 - sn * s1, sn * c1 + cn * s1
            # (cn, sn) is now (cos, sin) of 9 theta; rotate by 8 theta in blocks of 8
            c8 = cn * c1 + sn * s1
            s8 = sn * c1 - cn * s1
            for i in range(8, nmodes):
                P[w, i] = P[w, i - 8] * c8 + dP[w, i - 8] * s8
                dP[w, i] = dP[w, i - 8] * c8 - P[w, i - 8] * s8
            for i in range(nmodes):
                P[w, i] = amp * P[w, i]
                dP[w, i] = amp * kx * (i + 1) * dP[w, i]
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
            for i in range(nm):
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


@njit(**KERNEL)
def _angles(span, offset, xf, cth, sth):  # pragma: no cover
    """``cos``, ``sin`` of every wheel's angle ``pi x_w / L`` (sine modes)."""
    for w in range(offset.size):
        th = np.pi * (xf + offset[w]) / span
        cth[w] = np.cos(th)
        sth[w] = np.sin(th)


@njit(**KERNEL)
def _solve_in_place(A, b):  # pragma: no cover
    """Solve ``A x = b`` (n x n in the first n columns of ``A``, rows padded with zeros to a
    whole vector) by Gauss-Jordan elimination with partial pivoting; ``b`` becomes ``x``.
    Whole-row operations keep every update one SIMD instruction wide."""
    n = b.size
    width = A.shape[1]
    for col in range(n):
        piv = col
        big = abs(A[col, col])
        for r in range(col + 1, n):
            if abs(A[r, col]) > big:
                piv = r
                big = abs(A[r, col])
        if piv != col:
            for j in range(width):
                A[col, j], A[piv, j] = A[piv, j], A[col, j]
            b[col], b[piv] = b[piv], b[col]
        inv = 1.0 / A[col, col]
        for j in range(width):
            A[col, j] *= inv
        b[col] *= inv
        for r in range(n):
            if r != col:
                f = A[r, col]
                for j in range(width):
                    A[r, j] -= f * A[col, j]
                b[r] -= f * b[col]


@njit(**KERNEL)
def _coupled_kernel(
    TqT, TqdT, TqddT, YT, B, F, k, c, g, Ps,
    xi, Dinv, speed,
    kind, X, V, S, amp, span, line, same, offset,
    x, r, rd, Gm, Gs,
    c0, c1, c2, c3, c4, c5, dt, gamma,
    q, qd, qdd, a, ad, add,
    wc_out, load_out, racc_out, rstat_out,
):  # pragma: no cover  # fmt: skip
    """Newmark steps 1..n_t-1 of the coupled system (module docstring), in place.

    Inputs: the constant vehicle operators, transposed: ``TqT, TqdT, TqddT`` (predictor
    ``Sv^-1 (a_k M + a_l C)``), ``YT = (Sv^-1 B)^T``; ``B`` (n_v, n_wp) and ``F = I - diag(g)
    B^T Y`` (n_w, n_wp) with the wheel axis padded by zero columns to ``n_wp``, a multiple of
    ``LANES``; tyre ``k, c``, ``g = k + a1 c``, static loads ``Ps``; bridge
    ``xi = 2 zeta omega``, ``Dinv = 1/(omega^2 + a0 + a1 xi)``; the wheel-line tables;
    the first-axle path ``x`` (``x[m] = x[0] + m v dt``) and road input
    ``r, rd`` (n_t, n_w); output projections ``Gm`` (girder midspan per mode) and
    ``Gs = Gm / omega^2``. Every per-mode array (``xi, Dinv, V, S, Gm, Gs, ad, add``) is
    padded with zero modes to ``n_pad``, a multiple of ``LANES``.
    State: ``q, qd, qdd`` (n_t, n_v) and ``a`` (n_t, n_m) hold row 0 on entry and are filled;
    ``ad, add`` (n_pad,) are the current bridge velocity and acceleration.
    Outputs per step: contact deflection ``wc_out`` and wheel load ``load_out`` (n_t, n_w),
    girder acceleration ``racc_out`` and static deflection ``rstat_out`` (n_t, n_g).
    """
    n_t = x.size
    nv = q.shape[1]
    nmodes = a.shape[1]
    nm = Dinv.size
    nw = k.size
    nwp = B.shape[1]
    ng = Gm.shape[0]
    vc = speed * c
    P = np.zeros((nw, nm))
    dP = np.zeros((nw, nm))
    PD = np.empty((nw, nm))
    H = np.empty((nw, nm))
    ptr = np.zeros(nw, dtype=np.int64)
    cur = np.zeros(nm)
    ca = np.empty(nm)
    rbD = np.empty(nm)
    fs = np.empty(nm)
    qv = np.empty(nv)
    u = np.empty(nw)
    phic = np.empty(nw)
    road = np.empty(nw)
    beta_ = np.empty(nw)
    sigma = np.zeros(nwp)
    sn = np.zeros(nwp)
    bq = np.zeros(nwp)
    zz = np.empty(nw)
    E = np.empty((nw, nw))
    A = np.zeros((nw, nwp))
    z = np.empty(nw)
    cth = np.empty(nw)
    sth = np.empty(nw)
    for i in range(nmodes):
        cur[i] = a[0, i]
    dth = np.pi * (x[1] - x[0]) / span if n_t > 1 else 0.0
    cd = np.cos(dth)
    sd = np.sin(dth)

    # row 0 of the outputs, from the initial state
    if kind == 2:
        _angles(span, offset, x[0], cth, sth)
    _contact_rows(kind, X, V, S, amp, span, nmodes, line, same, offset, x[0], ptr, cth, sth, P, dP)
    _outputs_at(0, P, dP, Gm, Gs, B, k, c, Ps, speed, q, qd, cur, ad, add, r, rd,
                wc_out, load_out, racc_out, rstat_out)  # fmt: skip

    for n in range(n_t - 1):
        m = n + 1
        if kind == 2:
            if m % RESYNC_STEPS == 0:
                _angles(span, offset, x[m], cth, sth)
            else:
                for w in range(nw):
                    ct = cth[w]
                    cth[w] = ct * cd - sth[w] * sd
                    sth[w] = sth[w] * cd + ct * sd
        _contact_rows(
            kind,
            X,
            V,
            S,
            amp,
            span,
            nmodes,
            line,
            same,
            offset,
            x[m],
            ptr,
            cth,
            sth,
            P,
            dP,
        )
        # Newmark history terms (vbisim.solve.newmark): ca = a1 a + a4 a' + a5 a''
        for w in range(nwp):
            bq[w] = 0.0
        for i in range(nv):
            cqi = c1 * q[n, i] + c4 * qd[n, i] + c5 * qdd[n, i]
            for w in range(nwp):
                bq[w] += B[i, w] * cqi  # b_w . cq
        for i in range(nm):
            cai = c1 * cur[i] + c4 * ad[i] + c5 * add[i]
            ca[i] = cai
            rbD[i] = c0 * cur[i] + c2 * ad[i] + c3 * add[i] + xi[i] * cai
            fs[i] = 0.0
        # per wheel: road input, the history part of the contact rate, modal load weights,
        # P / D and the contact rows h_w = g_w phi_w + v c_w phi'_w
        for w in range(nw):
            rw = k[w] * r[m, w] + c[w] * rd[m, w]
            s = 0.0
            for i in range(nm):
                s += P[w, i] * ca[i]
            bcq = bq[w]
            road[w] = rw
            phic[w] = s
            u[w] = rw + c[w] * s
            f = Ps[w] + rw + c[w] * (s - bcq)
            ps = Ps[w]
            gw = g[w]
            vw = vc[w]
            for i in range(nm):
                pwi = P[w, i]
                rbD[i] += pwi * f
                fs[i] += pwi * ps
                PD[w, i] = pwi * Dinv[i]
                H[w, i] = gw * pwi + vw * dP[w, i]
        for i in range(nm):
            rbD[i] *= Dinv[i]
        # contact elimination: z_w = h_w . a,  (I + E F) z = beta + E G sigma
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
        # vehicle predictor qv = Tq q + Tqd q' + Tqdd q'' - Y u (axpy form)
        for i in range(nv):
            qv[i] = 0.0
        for j in range(nv):
            qj = q[n, j]
            vj = qd[n, j]
            aj = qdd[n, j]
            for i in range(nv):
                qv[i] += TqT[j, i] * qj + TqdT[j, i] * vj + TqddT[j, i] * aj
        for w in range(nw):
            uw = u[w]
            for i in range(nv):
                qv[i] -= YT[w, i] * uw
        for w in range(nwp):
            sigma[w] = 0.0
        for i in range(nv):
            qi = qv[i]
            for w in range(nwp):
                sigma[w] += B[i, w] * qi
        # A = I + E F (whole padded rows), rhs = beta + E diag(g) sigma
        for j in range(nw):
            for w in range(nwp):
                A[j, w] = 0.0
            A[j, j] = 1.0
            s = beta_[j]
            for l in range(nw):
                e = E[j, l]
                s += e * g[l] * sigma[l]
                for w in range(nwp):
                    A[j, w] += e * F[l, w]
            z[j] = s
        _solve_in_place(A, z)
        for i in range(nv):
            q[m, i] = qv[i]
        for w in range(nw):
            zw = z[w]
            for i in range(nv):
                q[m, i] += YT[w, i] * zw
        for w in range(nwp):
            sn[w] = 0.0
        for i in range(nv):
            qi = q[m, i]
            for w in range(nwp):
                sn[w] += B[i, w] * qi
        for w in range(nw):
            zz[w] = z[w] - g[w] * sn[w]
        # new modal coordinates; Newmark updates of the bridge (ad, add) in place
        for i in range(nm):
            ca[i] = cur[i]  # a at step n
            cur[i] = rbD[i]
        for w in range(nw):
            zw = zz[w]
            for i in range(nm):
                cur[i] -= PD[w, i] * zw
        for i in range(nm):
            acc = c0 * (cur[i] - ca[i]) - c2 * ad[i] - c3 * add[i]
            ad[i] = ad[i] + dt * ((1.0 - gamma) * add[i] + gamma * acc)
            add[i] = acc
        for i in range(nmodes):
            a[m, i] = cur[i]
        for i in range(nv):
            acc = c0 * (q[m, i] - q[n, i]) - c2 * qd[n, i] - c3 * qdd[n, i]
            qd[m, i] = qd[n, i] + dt * ((1.0 - gamma) * qdd[n, i] + gamma * acc)
            qdd[m, i] = acc
        # outputs: contact deflection, wheel load (Eqs. 14-19), girder responses
        for w in range(nwp):
            bq[w] = 0.0
        for i in range(nv):
            vi = qd[m, i]
            for w in range(nwp):
                bq[w] += B[i, w] * vi  # b_w . q'
        for w in range(nw):
            s = 0.0
            for i in range(nm):
                s += P[w, i] * cur[i]
            wc_out[m, w] = s
            bqd = bq[w]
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


@njit(**KERNEL)
def _outputs_at(m, P, dP, Gm, Gs, B, k, c, Ps, speed, q, qd, acur, ad, add, r, rd,
                wc_out, load_out, racc_out, rstat_out):  # pragma: no cover  # fmt: skip
    """Outputs of row ``m`` from the state directly (used for the initial row)."""
    nw, nm = P.shape
    nv = q.shape[1]
    for w in range(nw):
        wc = 0.0
        wd = 0.0
        for i in range(nm):
            wc += P[w, i] * acur[i]
            wd += P[w, i] * ad[i] + speed * dP[w, i] * acur[i]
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


def _twins(line_of_wheel, offset) -> np.ndarray:
    """For each wheel, an earlier wheel on the same line at the same offset (identical contact
    rows), or -1."""
    out = np.full(len(offset), -1, dtype=np.int64)
    for w in range(len(offset)):
        for e in range(w):
            if line_of_wheel[e] == line_of_wheel[w] and offset[e] == offset[w]:
                out[w] = e
                break
    return out


def _pad(array, n_pad, axis=-1):
    """``array`` with zeros appended along ``axis`` up to ``n_pad`` entries, C-contiguous."""
    array = np.asarray(array, dtype=float)
    width = [(0, 0)] * array.ndim
    width[axis] = (0, n_pad - array.shape[axis])
    return np.ascontiguousarray(np.pad(array, width))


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
    offset = np.asarray(offset_m, dtype=float)
    P = np.zeros((nw, lines.n_modes))
    dP = np.zeros_like(P)
    cth, sth = np.empty(nw), np.empty(nw)
    if lines.kind == "sine":
        _angles(lines.span_m, offset, float(x_front), cth, sth)
    _contact_rows(
        lines.code, lines.knots_m, lines.values, lines.slopes, lines.amplitude, lines.span_m,
        lines.n_modes, np.asarray(line_of_wheel, dtype=np.int64), _twins(line_of_wheel, offset),
        offset, float(x_front),
        np.zeros(nw, dtype=np.int64), cth, sth, P, dP,
    )  # fmt: skip
    return P, dP


def kernel_setup(vehicle: Vehicle, road: RoadProfile, scenario: Scenario, bridge):
    """Everything :func:`_coupled_kernel` needs for one crossing: ``(args, out)`` with the
    kernel's positional arguments and a dict of the arrays it fills (and the inputs the
    result needs). Separate from :func:`simulate_coupled` so benchmarks can time the kernel
    alone."""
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
    n_pad = -(-nm // LANES) * LANES
    ad = np.zeros(n_pad)
    add = _pad(acc0[nv:], n_pad)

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
    Y = Sv_inv @ B
    n_wpad = -(-k.size // LANES) * LANES
    F = _pad(np.eye(k.size) - g[:, None] * (B.T @ Y), n_wpad)
    Dinv = _pad(1.0 / (omega**2 + c0 + c1 * xi), n_pad)

    girders = np.ascontiguousarray(bridge.girder_midspan_modes(), dtype=float)  # (n_g, n_m)
    ng = girders.shape[0]
    wc = np.empty((nt, k.size))
    load = np.empty((nt, k.size))
    racc = np.empty((nt, ng))
    rstat = np.empty((nt, ng))
    args = (
        _pad(Tq.T, nv), _pad(Tqd.T, nv), _pad(Tqdd.T, nv), _pad(Y.T, nv), _pad(B, n_wpad), F,
        k, c, g, np.ascontiguousarray(vehicle.static_load_N, dtype=float),
        _pad(xi, n_pad), Dinv, v,
        lines.code, lines.knots_m, _pad(lines.values, n_pad), _pad(lines.slopes, n_pad),
        lines.amplitude, lines.span_m, line_of_wheel, _twins(line_of_wheel, offset), offset,
        x, r, rd, _pad(girders, n_pad), _pad(girders / omega**2, n_pad),
        c0, c1, c2, c3, c4, c5, float(scenario.dt_s), float(scenario.gamma),
        q, qd, qdd, a, ad, add,
        wc, load, racc, rstat,
    )  # fmt: skip
    out = dict(x=x, r=r, q=q, qd=qd, qdd=qdd, a=a, wc=wc, load=load, racc=racc, rstat=rstat,
               girders=girders, n_modes=nm)  # fmt: skip
    return args, out


def simulate_coupled(
    vehicle: Vehicle, road: RoadProfile, scenario: Scenario, bridge
) -> SimulationResult:
    """Simulate ``vehicle`` crossing ``bridge`` (a :class:`~vbisim.bridge.protocol.ModalDeck`,
    e.g. a ``ModalBridge``) on ``road``.

    The bridge starts at rest; the vehicle in static equilibrium on the approach
    (``scenario.initial_state``). The evaluation window is the span. Memory: the wheel-line
    tables (independent of the run length) plus the output histories.
    """
    args, out = kernel_setup(vehicle, road, scenario, bridge)
    _coupled_kernel(*args)
    x, r, q, qd, qdd, a = (out[name] for name in ("x", "r", "q", "qd", "qdd", "a"))
    wc, load, racc, rstat, girders = (out[n] for n in ("wc", "load", "racc", "rstat", "girders"))
    nm = out["n_modes"]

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
