"""Parameterised generator of simply supported multi-girder bridges (paper Section 2).

Geometry (x along the span from the entrance, y positive to the LEFT with y = 0 on the deck
centreline, z up; girders ``G1..Gn`` numbered from the left):

* **Girders** — 3D beam elements (6 DOF per node) on the girder lines, at the level of the
  deck mid-plane. Composite action is represented by an **equivalent section**: each girder
  carries the bending stiffness of its composite (girder + tributary slab) transformed
  section, minus the slab strip's own bending stiffness about its mid-plane, which the plate
  elements already provide; so plate + girder reproduce the composite section without
  counting the slab twice (``docs/bridge.md`` gives the reasoning against eccentric links).
* **Deck** — MITC4 plate elements (bending, Eq. 3's Lagrange shape functions) on a
  structured grid whose lines include every girder line; optionally (default) a bilinear
  membrane as well, so the deck is stiff in its plane, as a concrete slab is.
* **Cross beams** — beam elements along y between the outer girders at the supports (end
  diaphragms) and at intermediate stations that split the span into equal panels.
* **Lateral bracing** — beam elements on the diagonals of each panel between adjacent
  girders (``diagonal``: alternating, Warren-like; ``x``: both diagonals). Placed at the
  deck-level node plane of this model, they add in-plane stiffness. A *bottom* lateral
  bracing also closes the cross-section into a pseudo-box with the deck; with
  ``closes_cell: true`` that cell's Bredt torsion constant (see
  :func:`~vbisim.bridge.sections.pseudo_box_torsion_constant`) is shared among the girders.
* **Supports** — one bearing under each girder at each end: the fixed end restrains
  ``ux, uy, uz``, the free end ``uy, uz``. Rotations are free; the end cross beams and the
  deck keep the girders from twisting.
* **Mass** — lumped: slab, pavement (over its width), barriers (line masses on the deck
  edges), girders (with an allowance for stiffeners/splices and the haunch concrete),
  cross beams and bracing. Rotational inertias: the plate's ``rho t^3 / 12`` per area, the
  beams' own section inertias ``rho I`` per length; the torsional inertia of the cross
  section as a whole comes from the distributed translational masses of the deck grid.

The calibration factors ``calibration.girder_bending_scale`` (on each girder's composite
``EI``) and ``calibration.torsion_scale`` (on each girder's torsion constant) and
``calibration.deck_stiffness_scale`` (on the deck modulus) default to 1; see
:mod:`vbisim.bridge.calibrate`.

This module assembles the FE model (:func:`build_girder_fe`); the parameters are read by
:mod:`vbisim.bridge.girder_params` (:func:`read_girder_params`) and the modes classified by
:mod:`vbisim.bridge.girder_modes` (:func:`classify_modes`); both names are importable from
here as well.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from vbisim.bridge import sections
from vbisim.bridge.assembly import Assembler, FEModel, element_dofs
from vbisim.bridge.beam import (
    DOF_PER_NODE,
    RX,
    RY,
    UX,
    UY,
    UZ,
    frame_global_stiffness,
    frame_lumped_mass,
    hermite_shape,
)
from vbisim.bridge.girder_modes import LOCAL_MODE_THRESHOLD, MODE_TYPES, classify_modes
from vbisim.bridge.girder_params import GirderBridgeSpec, MemberSpec, read_girder_params
from vbisim.bridge.plate import mitc4_plate_stiffness, q4_membrane_stiffness, quad_node_areas

__all__ = [
    "LOCAL_MODE_THRESHOLD",
    "MODE_TYPES",
    "GirderBridgeFE",
    "GirderBridgeSpec",
    "MemberSpec",
    "build_girder_fe",
    "classify_modes",
    "read_girder_params",
]

VERTICAL = np.array([0.0, 0.0, 1.0])


@dataclass(frozen=True, eq=False)
class GirderBridgeFE:
    """The assembled FE model of a girder bridge and the bookkeeping the modal layer needs.

    Attributes
    ----------
    spec : GirderBridgeSpec
    fe : FEModel
    x_nodes, y_nodes : ndarray
        Deck grid lines [m]; node ``(i, j)`` has index ``i * len(y_nodes) + j``.
    girder_columns : ndarray of int
        Grid column ``j`` of ``G1..Gn`` (G1 is the leftmost, largest y).
    midspan_row : int
        Grid row at ``x = span / 2``.
    support_dofs : ndarray of int
        Vertical (``uz``) DOFs of the bearings, ordered ``G1..Gn`` at the start, then at the end.
    support_ids : tuple of str
    girder_bottom_fibre_m : ndarray
        Composite neutral axis to girder bottom fibre [m], per girder.
    members : dict
        ``{"girder"|"cross_beam"|"bracing": (start, end)}`` coordinates [m] for plots.
    mass_breakdown_kg : dict
        Total mass of each component [kg].
    girder_properties : dict
        Beam properties actually used per girder (``I_vertical_m4``, ``J_m4``, ...).
    """

    spec: GirderBridgeSpec
    fe: FEModel
    x_nodes: np.ndarray
    y_nodes: np.ndarray
    girder_columns: np.ndarray
    midspan_row: int
    support_dofs: np.ndarray
    support_ids: tuple[str, ...]
    girder_bottom_fibre_m: np.ndarray
    members: dict = field(default_factory=dict)
    mass_breakdown_kg: dict = field(default_factory=dict)
    girder_properties: dict = field(default_factory=dict)

    @property
    def girder_ids(self) -> tuple[str, ...]:
        return tuple(f"G{k + 1}" for k in range(self.girder_columns.size))

    @property
    def girder_y_m(self) -> np.ndarray:
        return self.y_nodes[self.girder_columns]

    def node(self, i, j):
        """Node index of grid point ``(i, j)``."""
        return np.asarray(i) * self.y_nodes.size + np.asarray(j)

    def deck_grid(self, values_per_node: np.ndarray) -> np.ndarray:
        """Reshape a per-node array (n_nodes, ...) to the grid (nx+1, ny+1, ...)."""
        n_grid = self.x_nodes.size * self.y_nodes.size
        return values_per_node[:n_grid].reshape(
            self.x_nodes.size, self.y_nodes.size, *values_per_node.shape[1:]
        )

    def downward_deck_field(self, phi: np.ndarray) -> np.ndarray:
        """Downward deck deflection of modes (n_dof, k) on the grid (nx+1, ny+1, k) [m]."""
        nodes = np.arange(self.x_nodes.size * self.y_nodes.size)
        return -self.deck_grid(phi[DOF_PER_NODE * nodes + UZ])

    def girder_midspan_deflection(self, phi: np.ndarray) -> np.ndarray:
        """Downward midspan deflection (n_girders, k) of each girder for modes (n_dof, k)."""
        dofs = DOF_PER_NODE * self.node(self.midspan_row, self.girder_columns) + UZ
        return -phi[dofs]

    def girder_midspan_curvature(self, phi: np.ndarray) -> np.ndarray:
        """Curvature ``d^2 u_z / dx^2`` [1/m] at each girder's midspan node for ``phi``.

        Cubic Hermite field of the two girder elements meeting at the midspan node; the
        element-end curvatures of the left and right element are averaged (they differ by
        the jump in shear force, i.e. by the load applied at that node). Positive = sagging.
        """
        i, h = self.midspan_row, np.diff(self.x_nodes)
        out = []
        for side, s in ((-1, 1.0), (0, 0.0)):
            a, b = i + side, i + side + 1
            L = h[a]
            n1, n2 = self.node(a, self.girder_columns), self.node(b, self.girder_columns)
            w1, w2 = phi[DOF_PER_NODE * n1 + UZ], phi[DOF_PER_NODE * n2 + UZ]
            t1, t2 = -phi[DOF_PER_NODE * n1 + RY], -phi[DOF_PER_NODE * n2 + RY]
            _, _, d2H = hermite_shape(s)
            out.append((d2H[0] * w1 + d2H[1] * L * t1 + d2H[2] * w2 + d2H[3] * L * t2) / L**2)
        return 0.5 * (out[0] + out[1])

    def support_reactions(self, phi: np.ndarray) -> np.ndarray:
        """Upward bearing reactions (n_supports, k) [N] per unit modal coordinate (``K phi``)."""
        return np.asarray(self.fe.K[self.support_dofs] @ phi)


def _grid_lines(spec: GirderBridgeSpec):
    """x lines, y lines (ascending), girder columns (G1..Gn), cross-beam rows, rows per panel.

    The span is split into ``round(span / panel_length)`` equal panels (cross-beam and
    bracing stations lie on grid rows) of equal elements no longer than
    ``element_length_m``, with an even total so that a grid row lies at midspan.
    """
    L = spec.span_m
    n_panels = max(1, int(round(L / spec.panel_length_m)))
    per_panel = int(np.ceil(L / n_panels / spec.element_length_m - 1e-9))
    if (n_panels * per_panel) % 2:
        per_panel += 1  # a node at midspan
    x = np.linspace(0.0, L, n_panels * per_panel + 1)
    y_girders = ((spec.n_girders - 1) / 2 - np.arange(spec.n_girders)) * spec.spacing_m
    ascending = y_girders[::-1]
    pieces = []
    with_plate = spec.deck_model == "plate"
    if with_plate and spec.overhang_m > 0:
        pieces.append(
            np.linspace(-spec.deck_width_m / 2, ascending[0], spec.divisions_overhang + 1)
        )
    for a, b in zip(ascending[:-1], ascending[1:], strict=True):
        pieces.append(np.linspace(a, b, (spec.divisions_per_bay if with_plate else 1) + 1))
    pieces.append(ascending)
    if with_plate and spec.overhang_m > 0:
        pieces.append(
            np.linspace(ascending[-1], spec.deck_width_m / 2, spec.divisions_overhang + 1)
        )
    y = np.unique(np.round(np.concatenate(pieces), 12))
    columns = np.array([int(np.argmin(np.abs(y - yg))) for yg in y_girders])
    rows = []
    if spec.cross_beam is not None:
        stations = range(
            0 if spec.cross_beams_at_supports else 1,
            n_panels + (1 if spec.cross_beams_at_supports else 0),
        )
        rows = [
            p * per_panel for p in stations if (p in (0, n_panels)) or spec.cross_beams_intermediate
        ]
    return x, y, columns, rows, per_panel


def _tributary_widths(spec: GirderBridgeSpec) -> np.ndarray:
    """Slab width acting with each girder G1..Gn [m] (half bays, plus overhangs outside)."""
    n, s, o = spec.n_girders, spec.spacing_m, spec.overhang_m
    if n == 1:
        return np.array([2 * o])
    widths = np.full(n, s)
    widths[[0, -1]] = s / 2 + o
    return widths


def _beam_group(asm, nodes, conn, member: MemberSpec, props: dict, mass_per_m):
    """Stiffness and lumped mass of beam elements ``conn`` (ne, 2) with per-element props."""
    start, end = nodes[conn[:, 0]], nodes[conn[:, 1]]
    dofs = element_dofs(conn, range(DOF_PER_NODE))
    mat = member.material
    k = frame_global_stiffness(
        start, end, VERTICAL, mat.E_Pa, mat.G_Pa, props["A"], props["Iy"], props["Iz"], props["J"]
    )
    asm.add_stiffness(dofs, k)
    sec, rho = member.section, mat.density_kg_m3 * (1 + member.extra_mass_fraction)
    rotary = rho * np.array(
        [sec.I_vertical_m4 + sec.I_lateral_m4, sec.I_vertical_m4, sec.I_lateral_m4]
    )
    asm.add_mass(dofs, frame_lumped_mass(start, end, VERTICAL, mass_per_m, rotary))
    return float(np.sum(np.linalg.norm(end - start, axis=1) * mass_per_m))


def build_girder_fe(spec: GirderBridgeSpec) -> GirderBridgeFE:
    """Assemble the FE model of a girder bridge described by ``spec``."""
    x, y, columns, cross_rows, per_panel = _grid_lines(spec)
    nx, ny = x.size - 1, y.size - 1
    X, Y = np.meshgrid(x, y, indexing="ij")
    nodes = np.column_stack([X.ravel(), Y.ravel(), np.zeros(X.size)])
    asm = Assembler(len(nodes))

    def node(i, j):
        return np.asarray(i) * (ny + 1) + np.asarray(j)

    breakdown = {}
    # ---- deck: plate (+ membrane) stiffness, slab and pavement mass on the grid ------------
    I, J = (a.ravel() for a in np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij"))
    quads = np.column_stack([node(I, J), node(I + 1, J), node(I + 1, J + 1), node(I, J + 1)])
    xy = nodes[quads][:, :, :2]
    deck = spec.deck_material
    t = spec.deck_thickness_m
    E_deck = deck.E_Pa * spec.deck_stiffness_scale
    if spec.deck_model == "plate":
        plate_dofs = element_dofs(quads, [UZ, RX, RY])
        asm.add_stiffness(plate_dofs, mitc4_plate_stiffness(xy, E_deck, deck.poisson, t))
        if spec.deck_membrane:
            asm.add_stiffness(
                element_dofs(quads, [UX, UY]), q4_membrane_stiffness(xy, E_deck, deck.poisson, t)
            )
    areas = quad_node_areas(xy)  # (ne, 4)
    y_lo, y_hi = y[J], y[J + 1]
    half = spec.pavement_width_m / 2
    covered = np.clip(np.minimum(y_hi, half) - np.maximum(y_lo, -half), 0.0, None) / (y_hi - y_lo)
    slab_areal = deck.density_kg_m3 * t
    pav_areal = spec.pavement_density_kg_m3 * spec.pavement_thickness_m * covered
    node_mass = np.zeros(len(nodes))
    np.add.at(node_mass, quads.ravel(), ((slab_areal + pav_areal)[:, None] * areas).ravel())
    breakdown["deck_slab"] = slab_areal * spec.span_m * (y[-1] - y[0])
    breakdown["pavement"] = float(np.sum(pav_areal[:, None] * areas))
    rot = np.zeros(len(nodes))
    np.add.at(rot, quads.ravel(), (deck.density_kg_m3 * t**3 / 12 * areas).ravel())
    # barriers: line masses on the deck edges (on the outer girders if there is no overhang grid)
    dx_trib = np.diff(x, prepend=x[0], append=x[-1])
    dx_trib = 0.5 * (dx_trib[:-1] + dx_trib[1:])
    for j in (0, ny):
        np.add.at(node_mass, node(np.arange(nx + 1), j), spec.barrier_mass_per_m_kg * dx_trib)
    breakdown["barriers"] = 2 * spec.barrier_mass_per_m_kg * spec.span_m
    if spec.deck_model == "none":
        _lump_overhangs(spec, x, y, node, node_mass, dx_trib, breakdown)
    for comp in (UX, UY, UZ):
        asm.add_mass(DOF_PER_NODE * np.arange(len(nodes)) + comp, node_mass)
    for comp in (RX, RY):
        asm.add_mass(DOF_PER_NODE * np.arange(len(nodes)) + comp, rot)

    # ---- girders: equivalent composite section ---------------------------------------------
    gsec = spec.girder.section
    gmat = spec.girder.material
    n_ratio = gmat.E_Pa / deck.E_Pa
    widths = _tributary_widths(spec)
    composites = [sections.composite_section(gsec, b, t, spec.haunch_m, n_ratio) for b in widths]
    plate_share = (
        np.array([c.slab_own_I_m4 for c in composites]) if spec.deck_model == "plate" else 0.0
    )
    plate_share = plate_share * spec.deck_stiffness_scale
    I_vertical = spec.girder_bending_scale * np.array([c.I_m4 for c in composites]) - plate_share
    if np.any(I_vertical <= 0):
        raise ValueError("girder bending stiffness scale leaves no girder stiffness")
    J_cell = _closed_cell_torsion(spec, gsec, n_ratio) if spec.bracing_closes_cell else 0.0
    J_girder = spec.torsion_scale * (gsec.J_m4 + J_cell / spec.n_girders)
    girder_rows = np.arange(nx)
    gconn = np.concatenate(
        [np.column_stack([node(girder_rows, j), node(girder_rows + 1, j)]) for j in columns]
    )
    per_girder = np.repeat(np.arange(spec.n_girders), nx)
    rho_g = gmat.density_kg_m3 * (1 + spec.girder.extra_mass_fraction)
    haunch_mass = deck.density_kg_m3 * spec.haunch_m * _top_width(spec.girder.section_spec)
    girder_mass_per_m = rho_g * gsec.area_m2 + haunch_mass
    breakdown["girders"] = _beam_group(
        asm, nodes, gconn, spec.girder,
        {"A": gsec.area_m2, "Iy": I_vertical[per_girder], "Iz": gsec.I_lateral_m4, "J": J_girder},
        girder_mass_per_m,
    )  # fmt: skip

    # ---- cross beams ------------------------------------------------------------------------
    members = {"girder": (nodes[gconn[:, 0]], nodes[gconn[:, 1]])}
    lo, hi = min(columns), max(columns)
    if spec.cross_beam is not None and cross_rows:
        seg = np.arange(lo, hi)
        breakdown["cross_beams"] = 0.0
        all_conn = []
        for member, rows in (
            (spec.end_cross_beam, [i for i in cross_rows if i in (0, nx)]),
            (spec.cross_beam, [i for i in cross_rows if i not in (0, nx)]),
        ):
            if rows:
                cconn = np.concatenate(
                    [np.column_stack([node(i, seg), node(i, seg + 1)]) for i in rows]
                )
                breakdown["cross_beams"] += _member_group(asm, nodes, cconn, member)
                all_conn.append(cconn)
        cconn = np.concatenate(all_conn)
        members["cross_beam"] = (nodes[cconn[:, 0]], nodes[cconn[:, 1]])
    # ---- lateral bracing --------------------------------------------------------------------
    if spec.bracing is not None:
        bconn = _bracing_connectivity(spec, columns, nx, per_panel, node)
        breakdown["bracing"] = _member_group(asm, nodes, bconn, spec.bracing)
        members["bracing"] = (nodes[bconn[:, 0]], nodes[bconn[:, 1]])

    # ---- supports ---------------------------------------------------------------------------
    restrained = np.zeros(asm.n_dof, dtype=bool)
    fixed_row = 0 if spec.fixed_end == "start" else nx
    support_dofs, support_ids = [], []
    for row, end in ((0, "start"), (nx, "end")):
        for k, j in enumerate(columns):
            n = int(node(row, j))
            comps = (UX, UY, UZ) if row == fixed_row else (UY, UZ)
            restrained[[DOF_PER_NODE * n + c for c in comps]] = True
            support_dofs.append(DOF_PER_NODE * n + UZ)
            support_ids.append(f"G{k + 1}_{end}")

    fe = FEModel(nodes=nodes, K=asm.stiffness(), mass=asm.mass(), restrained=restrained)
    breakdown["total"] = float(sum(v for v in breakdown.values()))
    return GirderBridgeFE(
        spec=spec,
        fe=fe,
        x_nodes=x,
        y_nodes=y,
        girder_columns=np.asarray(columns),
        midspan_row=nx // 2,
        support_dofs=np.asarray(support_dofs),
        support_ids=tuple(support_ids),
        girder_bottom_fibre_m=np.array([c.bottom_fibre_m for c in composites]),
        members=members,
        mass_breakdown_kg={k: float(v) for k, v in breakdown.items()},
        girder_properties={
            "composite_I_m4": np.array([c.I_m4 for c in composites]),
            "I_vertical_m4": I_vertical,
            "J_m4": np.full(spec.n_girders, J_girder),
            "closed_cell_J_m4": J_cell,
            "tributary_width_m": widths,
            "mass_per_m_kg": girder_mass_per_m,
        },
    )


def _member_group(asm, nodes, conn, member: MemberSpec) -> float:
    sec = member.section
    props = {"A": sec.area_m2, "Iy": sec.I_vertical_m4, "Iz": sec.I_lateral_m4, "J": sec.J_m4}
    mass_per_m = member.material.density_kg_m3 * sec.area_m2 * (1 + member.extra_mass_fraction)
    return _beam_group(asm, nodes, conn, member, props, mass_per_m)


def _top_width(section_spec: dict) -> float:
    """Width of the girder top, the base of the haunch [m] (0 if the section has none)."""
    for key in ("top_flange_width_m", "width_m"):
        if key in section_spec:
            return float(section_spec[key])
    return 0.0


def _closed_cell_torsion(spec: GirderBridgeSpec, gsec, n_ratio) -> float:
    """Torsion constant [m^4, girder material] of the deck / outer webs / bottom-bracing cell."""
    web = spec.girder.section_spec.get("web_thickness_m")
    if web is None:
        raise ValueError("bracing.closes_cell needs a girder section with web_thickness_m")
    bottom = spec.girder.section_spec.get("bottom_flange_thickness_m", 0.0)
    height = spec.deck_thickness_m / 2 + spec.haunch_m + gsec.depth_m - bottom / 2
    bmat, gmat = spec.bracing.material, spec.girder.material
    panel = spec.span_m / max(1, int(round(spec.span_m / spec.panel_length_m)))
    # equivalent thickness in girder material: G_girder t* = shear stiffness of the bracing
    t_eq = sections.bracing_equivalent_thickness(
        panel, spec.spacing_m, spec.bracing.section.area_m2, bmat.E_Pa / gmat.G_Pa,
        diagonals_per_panel=2 if spec.bracing_pattern == "x" else 1,
    )  # fmt: skip
    deck_shear_ratio = spec.deck_material.G_Pa / gmat.G_Pa
    return sections.pseudo_box_torsion_constant(
        (spec.n_girders - 1) * spec.spacing_m, height, spec.deck_thickness_m, deck_shear_ratio,
        float(web), t_eq,
    )  # fmt: skip


def _bracing_connectivity(spec, columns, nx, per_panel, node) -> np.ndarray:
    """Node pairs of the lateral bracing diagonals, panel by panel and bay by bay."""
    ordered = sorted(columns)  # ascending y
    bays = list(zip(ordered[:-1], ordered[1:], strict=True))
    if spec.bracing_bays == "outer" and len(bays) > 2:
        bays = [bays[0], bays[-1]]
    pairs = []
    for p in range(nx // per_panel):
        a, b = p * per_panel, (p + 1) * per_panel
        for j1, j2 in bays:
            if spec.bracing_pattern == "x" or p % 2 == 0:
                pairs.append((node(a, j1), node(b, j2)))
            if spec.bracing_pattern == "x" or p % 2 == 1:
                pairs.append((node(a, j2), node(b, j1)))
    return np.array(pairs, dtype=np.int64)


def _lump_overhangs(spec, x, y, node, node_mass, dx_trib, breakdown) -> None:
    """Without deck elements the grid stops at the outer girders: put the overhang slab and
    pavement on them (the barrier masses are already on the outer grid lines)."""
    o = spec.overhang_m
    if o <= 0:
        return
    half = spec.pavement_width_m / 2
    outer = spec.deck_width_m / 2 - o
    pav_width = max(0.0, half - outer)
    per_m = spec.deck_material.density_kg_m3 * spec.deck_thickness_m * o
    per_m += spec.pavement_density_kg_m3 * spec.pavement_thickness_m * min(o, pav_width)
    for j in (0, y.size - 1):
        np.add.at(node_mass, node(np.arange(x.size), j), per_m * dx_trib)
    breakdown["deck_slab"] += (
        2 * spec.deck_material.density_kg_m3 * spec.deck_thickness_m * o * spec.span_m
    )
    breakdown["pavement"] += (
        2
        * spec.pavement_density_kg_m3
        * spec.pavement_thickness_m
        * min(o, pav_width)
        * spec.span_m
    )
