"""A config as MLflow params, metrics as flat numbers, and the project's tag texts.

MLflow's limits (``mlflow.utils.validation``) apply: a param value at most 6000 characters, a
tag value 8000, a key 250 (:mod:`validate.keys`); longer values are cut with a
``...[truncated]`` mark.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from typing import Any

from validate.config_tools import to_plain
from validate.keys import MAX_KEY_LENGTH, mlflow_key

#: MLflow's limits (``mlflow.utils.validation``): a param value, a tag value and a key.
MAX_PARAM_VALUE_LENGTH = 6000
MAX_TAG_VALUE_LENGTH = 8000

_TRUNCATION_MARK = "...[truncated]"


def _scalar_text(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    return str(value)


def _value_text(value: Any) -> str:
    if isinstance(value, list | tuple):
        if not value:
            return "[]"
        if any(isinstance(v, Mapping | list | tuple) for v in value):
            return json.dumps(value, default=str, separators=(", ", ": "))
        return ", ".join(_scalar_text(v) for v in value)
    return _scalar_text(value)


def _truncate(text: str, limit: int) -> str:
    return text if len(text) <= limit else text[: limit - len(_TRUNCATION_MARK)] + _TRUNCATION_MARK


def flatten(cfg: Mapping) -> dict[str, str]:
    """A (resolved) config as MLflow params: dotted keys to text values.

    Nested mappings give dotted keys (``vehicle.mass_kg.body``); a list of scalars is joined
    with ", " (``64.96, 75.68, 82.73``), a list holding mappings or lists becomes compact
    JSON, an empty list "[]", an empty mapping "{}"; None is "null", booleans "true"/"false".
    Keys are sanitised (:func:`mlflow_key`); values are cut to MLflow's 6000-character limit
    with a ``...[truncated]`` mark. A key ``hydra`` at the top level is left out. Already flat
    input passes through unchanged, so ``flatten(flatten(c)) == flatten(c)``.
    """
    out: dict[str, str] = {}

    def walk(node: Any, prefix: str) -> None:
        if isinstance(node, Mapping):
            if not node and prefix:
                put(prefix, "{}")
            for key, value in node.items():
                if not prefix and key == "hydra":
                    continue
                walk(value, f"{prefix}.{key}" if prefix else str(key))
            return
        put(prefix, _value_text(node))

    def put(key: str, text: str) -> None:
        key = mlflow_key(key)
        unique, n = key, 1
        while unique in out:
            n += 1
            unique = f"{key[: MAX_KEY_LENGTH - 8]}_{n}"
        out[unique] = _truncate(text, MAX_PARAM_VALUE_LENGTH)

    walk(to_plain(cfg, drop=()), "")
    return out


def _flat_numbers(metrics: Mapping | None) -> dict[str, Any]:
    out: dict[str, Any] = {}

    def walk(node: Mapping, prefix: str) -> None:
        for key, value in node.items():
            name = f"{prefix}.{key}" if prefix else str(key)
            if isinstance(value, Mapping):
                walk(value, name)
            else:
                out[mlflow_key(name)] = value

    walk(to_plain(metrics, drop=()) or {}, "")
    return out


def standard_tags(
    case: str | None = None, suite: str | None = None, gate: bool | str | None = None
) -> dict[str, str]:
    """The project's run tags: ``case``, ``suite`` and ``gate`` ("pass"/"fail"), when given."""
    tags: dict[str, str] = {}
    if case:
        tags["case"] = str(case)
    if suite:
        tags["suite"] = str(suite)
    if gate is not None:
        tags["gate"] = _gate_text(gate)
    return tags


def _gate_text(gate: bool | str) -> str:
    if isinstance(gate, bool):
        return "pass" if gate else "fail"
    text = str(gate).strip().lower()
    if text not in ("pass", "fail"):
        raise ValueError(f"gate must be pass/fail or a bool, got {gate!r}")
    return text
