"""Newmark-beta direct integration of ``M u'' + C u' + K u = f(t)``.

The paper integrates the coupled bridge-vehicle equations "using Newmark-beta method as direct
integration method" (Section 2). With ``gamma = 1/2``, ``beta = 1/4`` (average acceleration,
the default) the scheme is unconditionally stable and second-order accurate.

Two entry points:

- :func:`newmark` for constant matrices. The step is a fixed linear map of the state
  ``(u, v, a)`` and the new load, so the effective stiffness is factorised once and the
  recurrence runs in a compiled loop (numba).
- :func:`newmark_varying` for matrices that change with time (the bridge coupling: moving
  wheel positions). It refactorises at every step; the coupled solver has its own kernel,
  this function is the readable reference implementation it is checked against.

Update (Bathe's notation)::

    a0 = 1/(beta dt^2)  a1 = gamma/(beta dt)  a2 = 1/(beta dt)
    a3 = 1/(2 beta) - 1  a4 = gamma/beta - 1  a5 = dt/2 (gamma/beta - 2)
    (K + a0 M + a1 C) u1 = f1 + M (a0 u + a2 v + a3 a) + C (a1 u + a4 v + a5 a)
    a1_ = a0 (u1 - u) - a2 v - a3 a
    v1 = v + dt ((1 - gamma) a + gamma a1_)
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from vbisim._jit import KERNEL, njit


@dataclass(frozen=True)
class NewmarkResult:
    """Time histories from a Newmark integration.

    Attributes
    ----------
    t : ndarray (n_t,)   time [s]
    u, v, a : ndarray (n_t, n)   displacement, velocity, acceleration [SI of the DOFs]
    """

    t: np.ndarray
    u: np.ndarray
    v: np.ndarray
    a: np.ndarray


def newmark_coefficients(dt: float, beta: float, gamma: float) -> tuple[float, ...]:
    """The six integration constants ``a0..a5`` (module docstring) for step ``dt`` [s]."""
    if not dt > 0:
        raise ValueError(f"dt must be > 0, got {dt}")
    if not (beta > 0 and gamma >= 0.5):
        raise ValueError(f"Newmark needs beta > 0 and gamma >= 1/2, got beta={beta}, gamma={gamma}")
    return (
        1.0 / (beta * dt * dt),
        gamma / (beta * dt),
        1.0 / (beta * dt),
        1.0 / (2.0 * beta) - 1.0,
        gamma / beta - 1.0,
        0.5 * dt * (gamma / beta - 2.0),
    )


@njit(**KERNEL)
def _lti_kernel(f, SiT, PuT, PvT, PaT, u, v, a, c0, c2, c3, dt, gamma):  # pragma: no cover - jit
    """Newmark steps 1..n_t-1 of an LTI system in place (rows 0 of ``u, v, a`` given).

    ``u_{k+1} = S^-1 f_{k+1} + Pu u_k + Pv v_k + Pa a_k`` with the operators passed
    transposed (``SiT = (S^-1)^T`` ...) so that every update is a contiguous axpy."""
    n_t, n = f.shape
    x = np.empty(n)
    for k in range(n_t - 1):
        m = k + 1
        for i in range(n):
            x[i] = 0.0
        for j in range(n):
            fj = f[m, j]
            uj = u[k, j]
            vj = v[k, j]
            aj = a[k, j]
            for i in range(n):
                x[i] += SiT[j, i] * fj + PuT[j, i] * uj + PvT[j, i] * vj + PaT[j, i] * aj
        for i in range(n):
            an = c0 * (x[i] - u[k, i]) - c2 * v[k, i] - c3 * a[k, i]
            u[m, i] = x[i]
            a[m, i] = an
            v[m, i] = v[k, i] + dt * ((1.0 - gamma) * a[k, i] + gamma * an)


def _initial_acceleration(M, C, K, f0, u0, v0):
    return np.linalg.solve(M, f0 - C @ v0 - K @ u0)


def newmark(
    M: np.ndarray,
    C: np.ndarray,
    K: np.ndarray,
    force: np.ndarray,
    dt: float,
    u0: np.ndarray | None = None,
    v0: np.ndarray | None = None,
    beta: float = 0.25,
    gamma: float = 0.5,
) -> NewmarkResult:
    """Integrate a linear time-invariant system with Newmark-beta.

    Parameters
    ----------
    M, C, K : ndarray (n, n)
        Mass, damping and stiffness matrices (M non-singular).
    force : ndarray (n_t, n)
        Load at each of the ``n_t`` time instants ``t_k = k dt`` [N or N m].
    dt : float
        Time step [s].
    u0, v0 : ndarray (n,), optional
        Initial displacement and velocity (default zero); the initial acceleration follows
        from equilibrium at t = 0.
    beta, gamma : float
        Newmark parameters (default average acceleration, 1/4 and 1/2).
    """
    force = np.ascontiguousarray(force, dtype=float)
    n_t, n = force.shape
    u0 = np.zeros(n) if u0 is None else np.asarray(u0, dtype=float)
    v0 = np.zeros(n) if v0 is None else np.asarray(v0, dtype=float)
    c0, c1, c2, c3, c4, c5 = newmark_coefficients(dt, beta, gamma)
    S = K + c0 * M + c1 * C
    # numpy's LU solve (LAPACK gesv), not scipy.linalg's: that import is 0.15 s of a run
    ops = [
        np.ascontiguousarray(np.linalg.solve(S, rhs).T) if n else np.zeros((0, 0))
        for rhs in (np.eye(n), c0 * M + c1 * C, c2 * M + c4 * C, c3 * M + c5 * C)
    ]  # S^-1, Pu, Pv, Pa, transposed
    u, v, a = (np.empty((n_t, n)) for _ in range(3))
    u[0], v[0] = u0, v0
    a[0] = _initial_acceleration(M, C, K, force[0], u0, v0) if n else np.zeros(0)
    _lti_kernel(force, *ops, u, v, a, c0, c2, c3, float(dt), float(gamma))
    return NewmarkResult(np.arange(n_t) * dt, u, v, a)


def newmark_varying(
    matrices: Callable[[int, float], tuple[np.ndarray, np.ndarray, np.ndarray]],
    force: Callable[[int, float], np.ndarray] | np.ndarray,
    dt: float,
    n_steps: int,
    u0: np.ndarray,
    v0: np.ndarray | None = None,
    beta: float = 0.25,
    gamma: float = 0.5,
) -> NewmarkResult:
    """Integrate ``M(t) u'' + C(t) u' + K(t) u = f(t)`` with Newmark-beta.

    ``matrices(k, t_k)`` returns ``(M, C, K)`` at instant ``k``; ``force`` is an array
    (n_steps + 1, n) or a callable ``force(k, t_k)``. Equilibrium is enforced at the end of
    each step with the matrices of that instant (the usual choice for moving-load problems).
    """
    u0 = np.asarray(u0, dtype=float)
    n = u0.size
    v0 = np.zeros(n) if v0 is None else np.asarray(v0, dtype=float)
    c0, c1, c2, c3, c4, c5 = newmark_coefficients(dt, beta, gamma)
    get_f = (lambda k, t: force[k]) if isinstance(force, np.ndarray) else force
    u = np.empty((n_steps + 1, n))
    v = np.empty_like(u)
    a = np.empty_like(u)
    M, C, K = matrices(0, 0.0)
    u[0], v[0] = u0, v0
    a[0] = _initial_acceleration(M, C, K, get_f(0, 0.0), u0, v0)
    for k in range(n_steps):
        t1 = (k + 1) * dt
        M, C, K = matrices(k + 1, t1)
        rhs = (
            get_f(k + 1, t1)
            + M @ (c0 * u[k] + c2 * v[k] + c3 * a[k])
            + C @ (c1 * u[k] + c4 * v[k] + c5 * a[k])
        )
        u[k + 1] = np.linalg.solve(K + c0 * M + c1 * C, rhs)
        a[k + 1] = c0 * (u[k + 1] - u[k]) - c2 * v[k] - c3 * a[k]
        v[k + 1] = v[k] + dt * ((1.0 - gamma) * a[k] + gamma * a[k + 1])
    return NewmarkResult(np.arange(n_steps + 1) * dt, u, v, a)
