"""The assembled truck matrices equal Eqs. (5)-(15) of Kawatani & Kim (2001), term by term.

The reference matrices are built here straight from the printed equations, without the
library's parts/points machinery: each spring force ``v`` is the printed elongation of
Eqs. (13)-(15) (with its ``(-1)^s``, ``(-1)^u``, ``(-1)^m`` signs), and each row of M, K, C
is read off the printed equation of motion (5)-(12) as the coefficient with which ``v``
enters it. Agreement therefore checks kinematics, equation signs and inertias together.

Eq. (12) prints its sum over m = 1..3; only the tandem's tyres m = 2, 3 belong to the
windup equation (the front tyre is on another part), as the library documents.
"""

import numpy as np
import pytest

from vbisim.units import G
from vbisim.vehicle import build_vehicle

ORDER = ["Z11", "tx11", "ty11", "Z12", "tx12", "Z22", "tx22", "ty22"]
SUSP_ID = {(1, 1): "FL", (1, 2): "FR", (2, 1): "RL", (2, 2): "RR"}


def tyre_ids(tandem):
    if tandem:
        return {
            (1, 1): "FL",
            (1, 2): "FR",
            (2, 1): "RFL",
            (2, 2): "RFR",
            (3, 1): "RRL",
            (3, 2): "RRR",
        }
    return {(1, 1): "FL", (1, 2): "FR", (2, 1): "RL", (2, 2): "RR"}


def paper_matrices(p, tandem):
    g = p["geometry_m"]
    lx = {1: g["lambda_x1"], 2: g["lambda_x2"]}
    lx3, ly1, ly2, ly3 = g["lambda_x3"], g["lambda_y1"], g["lambda_y2"], g["lambda_y3"]
    n = 8 if tandem else 7
    idx = {name: i for i, name in enumerate(ORDER[:n])}

    def vec(**coef):
        e = np.zeros(n)
        for name, c in coef.items():
            if name in idx:
                e[idx[name]] += c
        return e

    ly_axle = {1: ly2, 2: ly3}  # lambda_y(s+1)
    # Eq. (13): suspension s (1 front, 2 rear), side u (1 left, 2 right).
    e_susp = {
        (s, u): vec(Z11=1.0, ty11=-((-1) ** s) * lx[s], tx11=-((-1) ** u) * ly1)
        - vec(**{f"Z{s}2": 1.0})
        + vec(**{f"tx{s}2": ((-1) ** u) * ly_axle[s]})
        for s in (1, 2)
        for u in (1, 2)
    }
    # Eq. (14): front tyre; Eq. (15): rear tyres m = 2 (3), windup term only with a tandem.
    e_tyre = {(1, u): vec(Z12=1.0, tx12=-((-1) ** u) * ly2) for u in (1, 2)}
    rear_m = (2, 3) if tandem else (2,)
    for m in rear_m:
        for u in (1, 2):
            e_tyre[(m, u)] = vec(Z22=1.0, ty22=((-1) ** m) * lx3, tx22=-((-1) ** u) * ly3)

    # Coefficient with which each spring force enters each equation (5)-(12).
    rows = {name: {} for name in ORDER[:n]}
    for s in (1, 2):
        for u in (1, 2):
            rows["Z11"][("s", s, u)] = 1.0  # Eq. (5)
            rows["tx11"][("s", s, u)] = -((-1) ** u) * ly1  # Eq. (8)
            rows["ty11"][("s", s, u)] = -((-1) ** s) * lx[s]  # Eq. (11)
    for u in (1, 2):
        rows["Z12"][("s", 1, u)] = -1.0  # Eq. (6)
        rows["Z12"][("t", 1, u)] = 1.0
        rows["tx12"][("s", 1, u)] = ((-1) ** u) * ly2  # Eq. (9)
        rows["tx12"][("t", 1, u)] = -((-1) ** u) * ly2
        rows["Z22"][("s", 2, u)] = -1.0  # Eq. (7)
        rows["tx22"][("s", 2, u)] = ((-1) ** u) * ly3  # Eq. (10)
        for m in rear_m:
            rows["Z22"][("t", m, u)] = 1.0
            rows["tx22"][("t", m, u)] = -((-1) ** u) * ly3
            if tandem:
                rows["ty22"][("t", m, u)] = ((-1) ** m) * lx3  # Eq. (12)

    ks, cs = p["suspension_stiffness_N_m"], p["suspension_damping_Ns_m"]
    kt, ct = p["tyre_stiffness_N_m"], p["tyre_damping_Ns_m"]
    tid = tyre_ids(tandem)

    def spring(key):
        kind, a, u = key
        if kind == "s":
            name = SUSP_ID[(a, u)]
            return e_susp[(a, u)], ks[name], cs[name]
        name = tid[(a, u)]
        return e_tyre[(a, u)], kt[name], ct[name]

    K = np.zeros((n, n))
    C = np.zeros((n, n))
    Bk = np.zeros((n, len(tid)))
    wheel_order = list(tid.values())
    for i, name in enumerate(ORDER[:n]):
        for key, coef in rows[name].items():
            e, k, c = spring(key)
            K[i] += coef * k * e
            C[i] += coef * c * e
            if key[0] == "t":  # -k Z0 inside v moves to the right-hand side
                Bk[i, wheel_order.index(tid[key[1:]])] += coef * k

    m11 = p["mass_kg"]["body"]
    m12 = p["mass_kg"]["front_axle"]
    m22 = p["mass_kg"]["rear_axle"]
    masses = [m11, m11 * ly1**2, m11 * lx[1] * lx[2], m12, m12 * ly2**2, m22, m22 * ly3**2]
    if tandem:
        masses.append(m22 * lx3**2)
    return np.diag(masses), K, C, Bk, wheel_order


@pytest.mark.parametrize("preset", ["tno_params", "dump_params"])
def test_assembled_matrices_equal_eqs_5_to_15(preset, request):
    params = request.getfixturevalue(preset)
    tandem = params["rear_axle"] == "tandem"
    M_ref, K_ref, C_ref, Bk_ref, wheels = paper_matrices(params, tandem)
    v = build_vehicle(params)
    assert (
        list(v.dof_names)
        == [
            "bounce",
            "roll",
            "pitch",
            "front_hop",
            "front_tramp",
            "rear_hop",
            "rear_tramp",
            "rear_windup",
        ][: v.n_dof]
    )
    assert list(v.wheel_ids) == wheels
    # Term by term; exact up to floating-point rounding of sums of ~1e6 N/m terms.
    np.testing.assert_allclose(v.M, M_ref, rtol=1e-13, atol=0)
    np.testing.assert_allclose(v.K, K_ref, rtol=1e-12, atol=1e-6)
    np.testing.assert_allclose(v.C, C_ref, rtol=1e-12, atol=1e-9)
    Bk, _ = v.input_matrices()
    np.testing.assert_allclose(Bk, Bk_ref, rtol=1e-12, atol=1e-6)
    # The printed equations are Lagrangian, so they must come out symmetric.
    np.testing.assert_allclose(K_ref, K_ref.T, rtol=1e-12, atol=1e-6)


@pytest.mark.parametrize(
    "preset, per_front, per_rear, total_kN",
    [
        ("tno_params", 0.5, 0.5, 161.96),
        ("dump_params", 0.5, 0.25, 200.6),
    ],
)
def test_static_wheel_loads_eqs_18_19(preset, per_front, per_rear, total_kN, request):
    p = request.getfixturevalue(preset)
    v = build_vehicle(p)
    g = p["geometry_m"]
    lam_x = g["lambda_x1"] + g["lambda_x2"]
    m11, m12, m22 = (p["mass_kg"][k] for k in ("body", "front_axle", "rear_axle"))
    front = 0.5 * (1 - g["lambda_x1"] / lam_x) * m11 * G + 0.5 * m12 * G  # Eq. (18)
    rear = per_rear * ((1 - g["lambda_x2"] / lam_x) * m11 * G + m22 * G)  # Eq. (19)
    for wid, P in zip(v.wheel_ids, v.static_load_N, strict=True):
        expected = front if wid.startswith("F") else rear
        assert P == pytest.approx(expected, rel=1e-12), wid
    # Totals quoted to the printed precision (0.01 kN / 0.1 kN).
    assert v.static_load_N.sum() / 1e3 == pytest.approx(
        total_kN, abs=0.006 if total_kN < 200 else 0.05
    )
    assert v.gross_weight_N == pytest.approx(v.static_load_N.sum(), rel=1e-12)


def test_paper_gross_weights_differ_from_table2(tno_params, dump_params):
    """The text's 161.8 kN / 190.8 kN are not what Table 2's masses weigh: report, never fudge."""
    w7 = build_vehicle(tno_params).gross_weight_N / 1e3
    w8 = build_vehicle(dump_params).gross_weight_N / 1e3
    # the assembled trucks weigh Table 2's masses (m11 + m12 + m22, printed digits) times g
    assert w7 == pytest.approx((14790 + 650 + 1070) * G / 1e3, rel=1e-12)  # 161.96 kN
    assert w8 == pytest.approx((18500 + 500 + 1450) * G / 1e3, rel=1e-12)  # 200.61 kN
    # 7-DOF: the text's 161.8 kN is the same truck with g = 9.8 m/s^2 (rounding only)
    w7_g98 = build_vehicle({**tno_params, "g": 9.8}).gross_weight_N / 1e3
    assert w7_g98 == pytest.approx(161.8, abs=0.005)
    # 8-DOF: 190.8 kN would need g = 9.33 m/s^2: no rounding of g explains it, so the text
    # and Table 2 disagree (reported in the catalogue, not fudged)
    g_needed = 190.8 / (w8 / G)
    assert g_needed < 9.78  # below g anywhere on Earth's surface
