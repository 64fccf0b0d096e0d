"""The paper's case labels (Section 4 nomenclature: ``7SSFR-R``, ``8 UMRRL-B``, ``7 US-I``)."""

from __future__ import annotations

import re
from typing import Any

_LABEL = re.compile(
    r"^(?P<vehicle>[78])\s*(?P<road>[SU])(?P<span>[SM])"
    r"(?P<wheel>RFL|RFR|RRL|RRR|FL|FR|RL|RR)?\s*-\s*(?P<surface>[RBEI])$"
)
_SPAN_BRIDGE = {"S": "pc_18m", "M": "umeda_steel_40m"}
_SPAN_RUN_M = {"S": 18.8, "M": 40.4}


def parse_case_label(label: str) -> dict[str, Any]:
    """Conditions named by one of the paper's case codes (Section 4 nomenclature).

    ``7SSFR-R``: 7 DOF, SCR, short-span length as running distance, front-right wheel, rigid
    surface; ``8 UMRRL-B``: 8 DOF, UER, medium span, rear tandem's rear-left wheel, on the
    bridge; ``8 SM-E`` / ``7 US-I``: girder results (external / internal girder).

    Returns ``vehicle``, ``road``, ``bridge`` (``rigid`` for ``-R``), ``run_m`` [m] (the span
    length used as running distance), and ``wheel`` or ``girder_class``.
    The paper expands ``RRL`` as "Rear axle's Rear Right wheel"; the letters (and the FL/FR/RL/
    RR pattern) say rear-rear-left, which is what this returns (docs/architecture.md,
    Conventions: wheel ids).
    """
    match = _LABEL.match(label.strip().upper())
    if match is None:
        raise ValueError(f"not a case label of the paper: {label!r}")
    parts = match.groupdict()
    vehicle = "tno_7dof" if parts["vehicle"] == "7" else "dump_8dof"
    wheel = parts["wheel"]
    if wheel is not None:
        valid = (
            ("FL", "FR", "RL", "RR")
            if vehicle == "tno_7dof"
            else ("FL", "FR", "RFL", "RFR", "RRL", "RRR")
        )
        if wheel not in valid:
            raise ValueError(f"{label!r}: wheel {wheel} does not exist on {vehicle}")
    surface = parts["surface"]
    result: dict[str, Any] = {
        "vehicle": vehicle,
        "road": "scr" if parts["road"] == "S" else "uer",
        "bridge": "rigid" if surface == "R" else _SPAN_BRIDGE[parts["span"]],
        "run_m": _SPAN_RUN_M[parts["span"]],
    }
    if surface in ("R", "B"):
        if wheel is None:
            raise ValueError(f"{label!r}: a -R/-B label names a wheel")
        result["wheel"] = wheel
    else:
        if wheel is not None:
            raise ValueError(f"{label!r}: a girder label (-E/-I) names no wheel")
        result["girder_class"] = "external" if surface == "E" else "internal"
    return result
