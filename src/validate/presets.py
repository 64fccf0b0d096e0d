"""The published parameter sets of ``conf/`` as plain data, for notebooks and scripts:
``load_preset("vehicle", "tno_7dof")`` is ready for ``vbisim.vehicle.build_vehicle`` (and the
bridge and road builders)."""

from __future__ import annotations

from pathlib import Path

import yaml

#: libyaml's C loader (several times faster on the catalogue), the pure-Python one without it.
_YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

CONF = Path(__file__).resolve().parent / "conf"


def options(group: str) -> list[str]:
    """The options of a config group (``vehicle``, ``bridge``, ``road`` ...)."""
    return sorted(p.stem for p in (CONF / group).glob("*.yaml"))


def load_preset(group: str, name: str) -> dict:
    """``conf/<group>/<name>.yaml`` as a plain dict, its ``defaults`` entry dropped."""
    path = CONF / group / f"{name}.yaml"
    if not path.is_file():
        raise ValueError(f"no {group} preset {name!r}; available: {options(group)}")
    data = yaml.load(path.read_text(), Loader=_YAML_LOADER)
    data.pop("defaults", None)
    return data
