"""Temporary stand-in for the app's output module (replaced by the layering change)."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np


def model_tags(models) -> dict[str, str]:
    tags = {}
    bridge = getattr(models, "bridge", None)
    if bridge is not None and hasattr(bridge, "mode_type_tags"):
        tags.update(bridge.mode_type_tags())
    advice = getattr(models, "time_step", None)
    if advice is not None:
        tags.update(advice.tags())
    return tags


def save_result(result, directory) -> list[Path]:
    directory = Path(directory)
    arrays, scalars = {}, {}
    for f in dataclasses.fields(result):
        value = getattr(result, f.name)
        if isinstance(value, np.ndarray):
            arrays[f.name] = value
        else:
            scalars[f.name] = list(value) if isinstance(value, tuple) else value
    np.savez(directory / "result.parquet", **arrays)
    (directory / "result.parquet.npz").rename(directory / "result.parquet")
    (directory / "result.json").write_text(json.dumps(scalars, default=str))
    return [directory / "result.parquet", directory / "result.json"]


def load_result(directory):
    from vbisim.result import SimulationResult

    directory = Path(directory)
    scalars = json.loads((directory / "result.json").read_text())
    with np.load(directory / "result.parquet", allow_pickle=False) as data:
        arrays = {k: data[k] for k in data.files}
    for k, v in scalars.items():
        if isinstance(v, list):
            scalars[k] = tuple(v)
    return SimulationResult(**arrays, **scalars)
