"""Linear sum assignment of small matrices without ``scipy.optimize``.

:func:`vbisim.vehicle.vehicle_modes` matches a vehicle's modes to its DOFs and its damped
poles to its undamped modes by a linear sum assignment of matrices of a few rows (one per
DOF). ``scipy.optimize.linear_sum_assignment`` does that, but importing ``scipy.optimize``
costs 0.1-0.3 s of a run's start-up. :func:`linear_sum_assignment` here is the same
algorithm, step by step: the shortest augmenting path method of Crouse (2016) in the form of
SciPy's ``rectangular_lsap.cpp`` (the same visiting order of the columns, the same tie
breaks, the same floating-point operations on the dual variables), so it returns the same
assignment, ties included (``tests/vehicle/test_assignment.py`` compares the two on random,
integer and constant matrices of every shape up to 9 x 9).

References
----------
.. [1] D. F. Crouse, "On implementing 2D rectangular assignment algorithms", IEEE
   Transactions on Aerospace and Electronic Systems 52(4):1679-1696 (2016).
"""

from __future__ import annotations

import math

import numpy as np


def _augmenting_path(nc, cost, u, v, path, row4col, shortest, i, sr, sc):
    """The shortest augmenting path from row ``i``: ``(sink, min_val)`` (sink -1 if none)."""
    min_val = 0.0
    remaining = [nc - it - 1 for it in range(nc)]  # reverse order, as SciPy
    num_remaining = nc
    for j in range(nc):
        shortest[j] = math.inf
    sr[:] = [False] * len(sr)
    sc[:] = [False] * nc
    sink = -1
    while sink == -1:
        index = -1
        lowest = math.inf
        sr[i] = True
        row = cost[i]
        ui = u[i]
        for it in range(num_remaining):
            j = remaining[it]
            r = min_val + row[j] - ui - v[j]
            if r < shortest[j]:
                path[j] = i
                shortest[j] = r
            # among equal lowest costs prefer a free column (a new sink)
            if shortest[j] < lowest or (shortest[j] == lowest and row4col[j] == -1):
                lowest = shortest[j]
                index = it
        min_val = lowest
        if min_val == math.inf:  # infeasible
            return -1, min_val
        j = remaining[index]
        if row4col[j] == -1:
            sink = j
        else:
            i = row4col[j]
        sc[j] = True
        num_remaining -= 1
        remaining[index] = remaining[num_remaining]
    return sink, min_val


def linear_sum_assignment(cost_matrix, maximize: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """``(row_ind, col_ind)`` of the minimum-cost assignment of the rows of ``cost_matrix`` to
    its columns (or of the columns to the rows, if there are fewer): the result of
    ``scipy.optimize.linear_sum_assignment`` (module docstring). ``row_ind`` is sorted."""
    cost = np.asarray(cost_matrix, dtype=float)
    if cost.ndim != 2:
        raise ValueError(f"expected a matrix (2-D array), got a {cost.ndim}-D array")
    nr, nc = cost.shape
    if nr == 0 or nc == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    transpose = nc < nr
    if transpose:
        cost = cost.T
        nr, nc = nc, nr
    if maximize:
        cost = -cost
    if np.any(np.isnan(cost)) or np.any(cost == -np.inf):
        raise ValueError("matrix contains invalid numeric entries")
    rows = cost.tolist()  # Python floats: the same double arithmetic as the C++ loops
    u = [0.0] * nr
    v = [0.0] * nc
    shortest = [math.inf] * nc
    path = [-1] * nc
    col4row = [-1] * nr
    row4col = [-1] * nc
    sr = [False] * nr
    sc = [False] * nc
    for cur in range(nr):
        sink, min_val = _augmenting_path(nc, rows, u, v, path, row4col, shortest, cur, sr, sc)
        if sink < 0:
            raise ValueError("cost matrix is infeasible")
        u[cur] += min_val
        for i in range(nr):
            if sr[i] and i != cur:
                u[i] += min_val - shortest[col4row[i]]
        for j in range(nc):
            if sc[j]:
                v[j] -= min_val - shortest[j]
        j = sink
        while True:
            i = path[j]
            row4col[j] = i
            col4row[i], j = j, col4row[i]
            if i == cur:
                break
    if transpose:
        order = sorted(range(nr), key=lambda r: col4row[r])
        return (
            np.array([col4row[r] for r in order], dtype=np.int64),
            np.array(order, dtype=np.int64),
        )
    return np.arange(nr, dtype=np.int64), np.array(col4row, dtype=np.int64)
