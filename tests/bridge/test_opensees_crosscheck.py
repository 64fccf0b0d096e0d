"""Cross-check against an independent FE engine: the steel preset's grillage in OpenSeesPy.

The grillage is the preset without deck elements (``deck.model: none``): girders, cross
beams and lateral bracing as beam elements, the deck's mass lumped on the girder lines.
The same nodes, members, section properties, lumped masses and supports are given to
OpenSees (``elasticBeamColumn`` with a ``Linear`` transformation, ``mass`` per node,
``fix``), whose eigen-solver then has to give the same first ten frequencies.
"""

import numpy as np
import pytest

from conftest import load_bridge_preset
from optional_engines import optional_import
from vbisim.bridge.beam import DOF_PER_NODE
from vbisim.bridge.girder import build_girder_fe
from vbisim.bridge.girder_params import read_girder_params
from vbisim.bridge.modal import solve_modes

ops = optional_import(
    "openseespy.opensees",
    reason="OpenSeesPy is not installed or cannot load (it needs Debian's libblas3 and "
    "liblapack3; .ci/run installs them)",
)


def grillage_members(model):
    """(node_i, node_j, E, G, A, Iy, Iz, J) of every beam element of the grillage."""
    spec = model.spec
    nodes = model.fe.nodes
    rows = []
    lookup = {tuple(np.round(p, 9)): k for k, p in enumerate(nodes)}

    def index(points):
        return [lookup[tuple(np.round(p, 9))] for p in points]

    gprops = model.girder_properties
    starts, ends = model.members["girder"]
    n_per = starts.shape[0] // spec.n_girders
    for e, (i, j) in enumerate(zip(index(starts), index(ends), strict=True)):
        g = e // n_per
        sec = spec.girder.section
        rows.append(
            (i, j, spec.girder.material, sec.area_m2, gprops["I_vertical_m4"][g], sec.I_lateral_m4,
             gprops["J_m4"][g])
        )  # fmt: skip
    for key in ("cross_beam", "bracing"):
        s, t = model.members[key]
        for i, j, x in zip(index(s), index(t), s[:, 0], strict=True):
            if key == "bracing":
                member = spec.bracing
            else:  # end diaphragms at the supports, cross frames elsewhere
                end = np.isclose(x, 0.0) or np.isclose(x, spec.span_m)
                member = spec.end_cross_beam if end else spec.cross_beam
            sec = member.section
            rows.append(
                (i, j, member.material, sec.area_m2, sec.I_vertical_m4, sec.I_lateral_m4, sec.J_m4)
            )
    return rows


def build_opensees_grillage(model) -> None:
    """The grillage of ``model`` as a fresh OpenSees model: its nodes with their lumped
    masses and restraints, and its beam elements (:func:`grillage_members`)."""
    ops.wipe()
    ops.model("basic", "-ndm", 3, "-ndf", 6)
    for k, (x, y, z) in enumerate(model.fe.nodes):
        ops.node(k, float(x), float(y), float(z))
        ops.mass(k, *model.fe.mass[DOF_PER_NODE * k : DOF_PER_NODE * (k + 1)].tolist())
        fix = model.fe.restrained[DOF_PER_NODE * k : DOF_PER_NODE * (k + 1)].astype(int).tolist()
        if any(fix):
            ops.fix(k, *fix)
    ops.geomTransf("Linear", 1, 0.0, 0.0, 1.0)
    for tag, (i, j, mat, A, Iy, Iz, J) in enumerate(grillage_members(model)):
        ops.element("elasticBeamColumn", tag, i, j, A, mat.E_Pa, mat.G_Pa, J, Iy, Iz, 1)


def opensees_frequencies(model, n_modes):
    build_opensees_grillage(model)
    eigenvalues = np.array(ops.eigen(n_modes))  # default solver (ARPACK, banded)
    ops.wipe()
    return np.sqrt(eigenvalues) / (2 * np.pi)


def test_grillage_matches_opensees_first_ten_frequencies():
    params = load_bridge_preset("umeda_steel_40m")
    params = {**params, "deck": {**params["deck"], "model": "none"}}
    model = build_girder_fe(read_girder_params(params))
    ours = solve_modes(model.fe, 10).freq_hz
    theirs = opensees_frequencies(model, 10)
    assert np.all(np.isfinite(theirs))
    # same discretisation in both engines, so only solver round-off separates them; the
    # issue's acceptance is 1 %
    assert ours == pytest.approx(theirs, rel=1e-2)
    assert np.max(np.abs(ours / theirs - 1)) < 1e-8  # what is achieved: ~1e-11
