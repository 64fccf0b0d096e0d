"""Simply supported Euler-Bernoulli beam: the verification bridge (``model: simple_beam``).

Parameters (docs/architecture.md, File contract): ``span_m`` [m], ``EI_Nm2`` [N m^2],
``mass_per_m_kg`` [kg/m], ``damping_ratio`` [-] (the same for every mode), ``n_modes``, and
``method: sine | fe``:

* ``sine`` — the closed-form modes ``phi_n = sqrt(2/(m L)) sin(n pi x / L)``,
  ``omega_n = (n pi / L)^2 sqrt(EI / m)``.
* ``fe`` — ``n_elements`` (default ``max(20, 4 n_modes)``, even) of the 3D beam element
  of :mod:`vbisim.bridge.beam` restricted to the vertical plane (``uz``, ``ry``), lumped
  translational mass and no rotary inertia (Euler-Bernoulli), pin at x = 0, roller at L.

Optional ``bottom_fibre_m`` [m] (neutral axis to bottom fibre) enables the midspan strain
output; ``name`` labels the bridge.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np

from vbisim.bridge.beam import (
    DOF_PER_NODE,
    RY,
    UZ,
    frame_global_stiffness,
    frame_lumped_mass,
    hermite_shape,
)
from vbisim.bridge.fields import HermiteBeamField, SineBeamField
from vbisim.bridge.modal_bridge import ModalBridge
from vbisim.bridge.params import ParamReader

if TYPE_CHECKING:
    from vbisim.bridge.assembly import FEModel

# The FE path's modules (vbisim.bridge.assembly, .modal: scipy.sparse and scipy.linalg, 0.15 s
# of imports) are imported where the FE modes are computed: the sine modes need none of them.


def read_simple_beam_params(params: Mapping) -> dict:
    """Validated simple-beam parameters (SI floats) from a ``model: simple_beam`` mapping."""
    r = ParamReader(params, "bridge")
    if r.get("model") != "simple_beam":
        raise ValueError("read_simple_beam_params needs model: simple_beam")
    n_modes = r.int("n_modes", minimum=1)
    out = {
        "name": str(r.get("name", "simple_beam")),
        "span_m": r.float("span_m", minimum=0.0),
        "EI_Nm2": r.float("EI_Nm2", minimum=0.0),
        "mass_per_m_kg": r.float("mass_per_m_kg", minimum=0.0),
        "damping_ratio": r.float("damping_ratio", 0.0),
        "n_modes": n_modes,
        "method": r.get("method", "sine"),
        "n_elements": r.int("n_elements", max(20, 4 * n_modes), minimum=2),
        "bottom_fibre_m": r.get("bottom_fibre_m", None),
    }
    r.get("description", "")
    r.finish()
    if out["method"] not in ("sine", "fe"):
        raise ValueError(f"bridge.method must be sine|fe, got {out['method']!r}")
    if out["damping_ratio"] < 0:
        raise ValueError("bridge.damping_ratio must be >= 0")
    if out["method"] == "fe" and out["n_elements"] < n_modes + 2:
        raise ValueError("simple beam FE needs n_elements >= n_modes + 2")
    out["n_elements"] += out["n_elements"] % 2  # a node at midspan
    return out


def simple_beam_fe_model(span_m, EI_Nm2, mass_per_m_kg, n_elements) -> FEModel:
    """Planar FE model of the simple beam: nodes on x, only ``uz`` and ``ry`` free."""
    from vbisim.bridge.assembly import Assembler, FEModel, element_dofs

    x = np.linspace(0.0, span_m, n_elements + 1)
    nodes = np.column_stack([x, np.zeros_like(x), np.zeros_like(x)])
    conn = np.column_stack([np.arange(n_elements), np.arange(1, n_elements + 1)])
    start, end = nodes[conn[:, 0]], nodes[conn[:, 1]]
    dofs = element_dofs(conn, range(DOF_PER_NODE))
    asm = Assembler(len(nodes))
    # unit E: the bending stiffness enters as I = EI; axial/torsion/lateral are restrained
    k = frame_global_stiffness(start, end, [0, 0, 1], 1.0, 1.0, 1.0, EI_Nm2, 1.0, 1.0)
    asm.add_stiffness(dofs, k)
    asm.add_mass(dofs, frame_lumped_mass(start, end, [0, 0, 1], mass_per_m_kg, [0.0, 0.0, 0.0]))
    restrained = np.ones(asm.n_dof, dtype=bool)
    restrained[UZ::DOF_PER_NODE] = False
    restrained[RY::DOF_PER_NODE] = False
    restrained[[UZ, DOF_PER_NODE * n_elements + UZ]] = True
    return FEModel(nodes=nodes, K=asm.stiffness(), mass=asm.mass(), restrained=restrained)


def build_simple_beam(params: Mapping, params_hash: str = "") -> ModalBridge:
    """:class:`ModalBridge` of a simple beam (sine or FE modes), constant damping ratio."""
    p = read_simple_beam_params(params)
    L, EI, m, n = p["span_m"], p["EI_Nm2"], p["mass_per_m_kg"], p["n_modes"]
    c_b = p["bottom_fibre_m"]
    if p["method"] == "sine":
        order = np.arange(1, n + 1)
        k = order * np.pi / L
        omega = k**2 * np.sqrt(EI / m)
        field = SineBeamField(L, m, n)
        amp = field.amplitude
        midspan = field.values([L / 2])  # (1, n)
        curvature = amp * k**2 * np.sin(k * L / 2)  # -w_down'' = u_z'' (sagging positive)
        reactions = np.vstack([EI * amp * k**3, -EI * amp * k**3 * np.cos(order * np.pi)])
        participation = m * amp * L * (1 - np.cos(order * np.pi)) / (order * np.pi)
        half_waves = order
    else:
        from vbisim.bridge.modal import half_wave_count, solve_modes

        fe = simple_beam_fe_model(L, EI, m, p["n_elements"])
        modes = solve_modes(fe, n)
        omega, phi = modes.omega_rad_s, modes.phi
        x = fe.nodes[:, 0]
        w_down, slope_down = -phi[UZ::DOF_PER_NODE], phi[RY::DOF_PER_NODE]
        field = HermiteBeamField(x, w_down, slope_down)
        mid = p["n_elements"] // 2
        midspan = w_down[mid][None, :]
        curvature = _nodal_curvature(x, -w_down, -slope_down, mid)
        support = [UZ, DOF_PER_NODE * p["n_elements"] + UZ]
        reactions = np.asarray(fe.K[support] @ phi)
        participation = w_down.T @ fe.mass[UZ::DOF_PER_NODE]
        half_waves = np.array([half_wave_count(w_down[:, i]) for i in range(n)])
    strain = None if c_b is None else (float(c_b) * np.atleast_1d(curvature))[None, :]
    return ModalBridge(
        name=p["name"],
        model="simple_beam",
        span_m=L,
        girder_ids=("mid",),
        girder_y_m=np.array([0.0]),
        deck_y_range_m=(-np.inf, np.inf),
        omega_rad_s=omega,
        damping_ratio=np.full(n, p["damping_ratio"]),
        rayleigh_alpha_per_s=float("nan"),
        rayleigh_beta_s=float("nan"),
        mode_types=("bending",) * n,
        mode_half_waves=np.asarray(half_waves),
        field=field,
        girder_midspan=midspan,
        girder_midspan_strain=strain,
        support_ids=("start", "end"),
        support_reactions=reactions,
        participation=participation,
        params_hash=params_hash,
        info={
            "method": p["method"],
            "n_elements": p["n_elements"] if p["method"] == "fe" else 0,
            "total_mass_kg": m * L,
        },
    )


def _nodal_curvature(x, u_up, slope_up, node) -> np.ndarray:
    """``d^2 u / dx^2`` at an interior node: mean of the two adjacent Hermite elements."""
    total = 0.0
    for a, s in ((node - 1, 1.0), (node, 0.0)):
        h = x[a + 1] - x[a]
        _, _, d2H = hermite_shape(s)
        total = total + (
            d2H[0] * u_up[a] + d2H[1] * h * slope_up[a] + d2H[2] * u_up[a + 1]
            + d2H[3] * h * slope_up[a + 1]
        ) / h**2  # fmt: skip
    return 0.5 * total
