"""A composed config as plain Python, interpolations resolved (the app's one "make plain"
helper: :func:`to_plain`; :func:`plain_value` for one top-level key, so that a caller can name
the key whose interpolation does not resolve), and the project's root and commit."""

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


def plain_value(cfg: Mapping, key: str) -> Any:
    """The value of top-level ``key`` of ``cfg`` as plain Python, interpolations resolved
    (raises what OmegaConf raises for one that does not resolve)."""
    if isinstance(cfg, DictConfig):
        node = cfg[key]
        if isinstance(node, DictConfig | ListConfig):
            return OmegaConf.to_container(node, resolve=True, throw_on_missing=False)
        return node
    return plain_copy(cfg[key])


def to_plain(cfg: Any, drop: tuple[str, ...] = ("hydra",)) -> Any:
    """``cfg`` (an OmegaConf node, a mapping, a list or a scalar) as plain Python: mappings as
    ``dict`` with ``str`` keys, sequences as ``list``, interpolations resolved, a missing value
    (``???``) the string ``"???"``; top-level keys in ``drop`` left out (Hydra's own node, which
    is no part of the simulation's config and may not resolve outside a run).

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
    """A copy of ``value``'s containers as plain Python (as :func:`to_plain`), the immutable
    leaves shared: ``copy.deepcopy`` of a resolved config at a fraction of its cost."""
    if isinstance(value, DictConfig | ListConfig):
        return OmegaConf.to_container(value, resolve=True, throw_on_missing=False)
    if isinstance(value, Mapping):
        return {str(k): plain_copy(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [plain_copy(v) for v in value]
    return value


ROOT_ENV = "VBISIM_ROOT"


def project_root() -> Path:
    """The project root [directory]: where the default ``mlruns/`` store lives.

    ``$VBISIM_ROOT`` if set; else the nearest ancestor of the working directory holding a
    ``pyproject.toml`` whose ``[project] name`` is ``vbisim``; else the working directory.
    """
    if os.environ.get(ROOT_ENV):
        return Path(os.environ[ROOT_ENV]).expanduser().resolve()
    cwd = Path.cwd().resolve()
    for folder in (cwd, *cwd.parents):
        with contextlib.suppress(OSError, tomllib.TOMLDecodeError):  # no such file: go up
            project = tomllib.loads((folder / "pyproject.toml").read_text()).get("project", {})
            if project.get("name") == "vbisim":
                return folder
    return cwd


@lru_cache(maxsize=1)
def git_commit() -> str:
    """The commit of the code that runs (the provenance of the app's runs), or "unknown"."""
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
