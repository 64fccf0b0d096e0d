"""A composed config as plain Python: the one "make plain" helper of the app.

Hydra hands the app an OmegaConf ``DictConfig``; the checks, the models, the run directory's
``config_resolved.yaml`` and the MLflow params all want plain ``dict`` / ``list`` / scalars
with every interpolation resolved. :func:`to_plain` does that conversion and
:func:`plain_value` converts one top-level key (so that a caller can name the key whose
interpolation does not resolve, as :func:`validate.schema.check_config` does).
"""

from __future__ import annotations

import contextlib
import os
import subprocess
import tomllib
from collections.abc import Mapping
from functools import lru_cache
from pathlib import Path
from typing import Any

from omegaconf import DictConfig, ListConfig, OmegaConf

#: Top-level keys left out by default: Hydra's own node (run directories, launcher, job
#: settings), which is not part of the simulation's config and may not resolve outside a run.
DROP = ("hydra",)


def plain_value(cfg: Mapping, key: str) -> Any:
    """The value of top-level ``key`` of ``cfg`` as plain Python, interpolations resolved.

    Raises what OmegaConf raises for an interpolation that does not resolve.
    """
    if isinstance(cfg, DictConfig):
        node = cfg._get_node(key)
        if isinstance(node, DictConfig | ListConfig):
            return OmegaConf.to_container(node, resolve=True, throw_on_missing=False)
        return cfg[key]
    return plain_copy(cfg[key])


def to_plain(cfg: Any, drop: tuple[str, ...] = DROP) -> Any:
    """``cfg`` (an OmegaConf node, a mapping, a list or a scalar) as plain Python.

    Mappings become ``dict`` with ``str`` keys, sequences ``list``; interpolations are
    resolved; a missing value (``???``) stays the string ``"???"``. Top-level keys in
    ``drop`` (default: ``hydra``) are left out.

    Examples
    --------
    >>> from omegaconf import OmegaConf
    >>> cfg = OmegaConf.create({"speed_kmh": 60, "label": "${speed_kmh} km/h", "hydra": {}})
    >>> to_plain(cfg)
    {'speed_kmh': 60, 'label': '60 km/h'}
    """
    if isinstance(cfg, Mapping):
        return {str(k): plain_value(cfg, k) for k in cfg.keys() if k not in drop}
    if isinstance(cfg, ListConfig):
        return OmegaConf.to_container(cfg, resolve=True, throw_on_missing=False)
    return plain_copy(cfg)


def plain_copy(value: Any) -> Any:
    """A copy of ``value``'s containers as plain Python (mappings as ``dict`` with ``str``
    keys, sequences as ``list``, OmegaConf nodes resolved); the leaves (numbers, strings) are
    shared, being immutable. For a resolved config as plain containers this is what
    ``copy.deepcopy`` gives, at a fraction of its cost."""
    if isinstance(value, DictConfig | ListConfig):
        return OmegaConf.to_container(value, resolve=True, throw_on_missing=False)
    if isinstance(value, Mapping):
        return {str(k): plain_copy(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [plain_copy(v) for v in value]
    return value


PROJECT_NAME, ROOT_ENV = "vbisim", "VBISIM_ROOT"


def project_root() -> Path:
    """The project root [directory]: where the default ``mlruns/`` store lives.

    ``$VBISIM_ROOT`` if set; else the nearest ancestor of the working directory holding a
    ``pyproject.toml`` whose ``[project] name`` is ``vbisim``; else the working directory.
    """
    env = os.environ.get(ROOT_ENV)
    if env:
        return Path(env).expanduser().resolve()
    cwd = Path.cwd().resolve()
    for folder in (cwd, *cwd.parents):
        pyproject = folder / "pyproject.toml"
        if pyproject.is_file():
            with contextlib.suppress(OSError, tomllib.TOMLDecodeError):
                if tomllib.loads(pyproject.read_text()).get("project", {}).get("name") == (
                    PROJECT_NAME
                ):
                    return folder
    return cwd


@lru_cache(maxsize=1)
def git_commit() -> str:
    """The commit of the code that runs (``git rev-parse HEAD`` beside this package), or
    "unknown": the provenance the app's runs carry."""
    try:
        done = subprocess.run(
            ["git", "rev-parse", "HEAD"],
            cwd=Path(__file__).resolve().parent,
            capture_output=True,
            text=True,
            timeout=10,
        )
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return done.stdout.strip() if done.returncode == 0 and done.stdout.strip() else "unknown"
