"""A case's simulations: plan, run, and collect into a table the suite can score.

A case config (``conf/case/*.yaml``) names its speeds and roughness seeds; :func:`plan_sweep`
expands them into one resolved config per simulation (speed x seed, plus any explicit
``case.runs`` variants). :class:`SweepResults` holds every run's outputs and a DataFrame of
their summary metrics (one row per simulation), from which :mod:`validate.cases.extract`
forms the simulated value of each reference item.
"""

from __future__ import annotations

import copy
import sys
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from validate.build import Models, build_models
from validate.errors import ConfigError
from validate.presets import load_preset, options
from validate.run import RunOutput
from validate.schema import check_ranges


@dataclass
class Simulation:
    """One planned simulation of a case."""

    key: str
    cfg: dict
    labels: dict = field(default_factory=dict)
    models: Models | None = None


def _set(cfg: dict, dotted: str, value) -> None:
    node = cfg
    parts = dotted.split(".")
    for p in parts[:-1]:
        node = node.setdefault(p, {})
    node[parts[-1]] = value


def plan_sweep(cfg: Mapping) -> list[Simulation]:
    """Speeds x seeds x runs of ``case``.

    ``case.runs`` is a list of ``{name, group, presets: {group: option}, set: {dotted.key:
    value}}``: each run starts from the composed config, replaces whole config groups by the
    named presets of ``conf/`` (``presets: {vehicle: dump_8dof}``), then applies the settings
    of its ``group`` (``case.run_groups[group]``, which may carry ``presets`` too) and its own
    ``set``. Without ``runs`` there is one variant, the composed config. A run's ``labels``
    (``{vehicle: 7dof, road: scr}``) are added to each of its simulations' labels, which the
    case's items select by.

    ``case.rigid_twins: true`` pairs every simulation on a bridge with one on the rigid surface
    (bridge ``rigid``, ``scenario.run_m`` = the bridge's span, the same road realisation and
    approach): its key ends in ``-R``, the bridge run's in ``-B``, and their labels carry
    ``surface`` (bridge / rigid), ``bridge`` (the preset, or rigid) and ``span`` (the bridge
    preset of the pair). ``case.approach_s`` sets ``scenario.approach_m`` to the distance the
    vehicle covers in that time at each speed (the transient of a lightly damped vehicle decays
    in time, not in distance).
    """
    case = cfg["case"]
    speeds = list(case.get("speeds_kmh") or [cfg["speed_kmh"]])
    seeds = list(case.get("seeds") or [None])
    groups = case.get("run_groups") or {}
    variants = []
    for run in case.get("runs") or [{"name": "", "set": {}}]:
        group = run.get("group")
        if group is not None and group not in groups:
            raise ConfigError(
                f"case.runs.{run.get('name')}.group",
                group,
                f"one of case.run_groups {sorted(groups)}",
            )
        group_cfg = groups.get(group) or {}
        variants.append(
            {
                "name": run.get("name", ""),
                "labels": dict(run.get("labels") or {}),
                "presets": {**(group_cfg.get("presets") or {}), **(run.get("presets") or {})},
                "set": {
                    **{k: v for k, v in group_cfg.items() if k != "presets"},
                    **(run.get("set") or {}),
                },
            }
        )
    sims = []
    for variant in variants:
        for speed in speeds:
            for seed in seeds:
                c = copy.deepcopy({k: v for k, v in cfg.items() if k != "hydra"})
                c["speed_kmh"] = float(speed)
                for group_name, option in (variant.get("presets") or {}).items():
                    try:
                        c[group_name] = load_preset(group_name, option)
                    except ValueError as exc:
                        raise ConfigError(
                            f"case.runs.{variant['name']}.presets.{group_name}",
                            option,
                            f"one of {options(group_name)}",
                        ) from exc
                for key, value in (variant.get("set") or {}).items():
                    _set(c, key, copy.deepcopy(value))
                if seed is not None:  # after the presets, which would replace the road node
                    c["road"]["seed"] = int(seed)
                speed = c["speed_kmh"]
                if case.get("approach_s") is not None:
                    c["scenario"]["approach_m"] = float(speed) / 3.6 * float(case["approach_s"])
                name = variant.get("name") or ""
                key = "_".join(
                    x
                    for x in (name, f"v{float(speed):g}", f"s{seed}" if seed is not None else "")
                    if x
                )
                labels = {
                    "variant": name,
                    "speed_kmh": float(speed),
                    "seed": seed,
                    **variant["labels"],
                }
                pairs = [(key, c, labels)]
                bridge_model = (c.get("bridge") or {}).get("model", "rigid")
                if case.get("rigid_twins") and bridge_model != "rigid":
                    pairs = _twins(key, c, labels)
                for k, conf, lab in pairs:
                    if any(s.key == k for s in sims):
                        raise ConfigError("case.runs", name, "unique run names")
                    sims.append(Simulation(k, conf, lab))
    return sims


def _twins(key: str, cfg: dict, labels: dict) -> list[tuple[str, dict, dict]]:
    """The bridge run and its rigid-surface twin over the span's length (same road, approach
    and exit, so the same road realisation under the wheels)."""
    bridge = cfg["bridge"]
    span = bridge.get("span_m")
    if span is None:
        raise ConfigError("case.rigid_twins", True, "bridges with a span_m")
    name = bridge.get("name", bridge.get("model"))
    on_bridge = {**labels, "surface": "bridge", "bridge": name, "span": name, "run_m": span}
    twin = copy.deepcopy(cfg)
    twin["bridge"] = load_preset("bridge", "rigid")
    twin["scenario"]["run_m"] = float(span)
    on_rigid = {**labels, "surface": "rigid", "bridge": "rigid", "span": name, "run_m": span}
    return [(f"{key}-B", cfg, on_bridge), (f"{key}-R", twin, on_rigid)]


def build_all(sims: Sequence[Simulation]) -> None:
    """Check and build every simulation's models first, so bad input stops the case before
    anything runs or is tracked."""
    for sim in sims:
        check_ranges(sim.cfg)
        try:
            sim.models = build_models(sim.cfg)
        except ConfigError:
            raise
        except ValueError as exc:
            raise ConfigError("case", sim.key, "a valid simulation", str(exc)) from None


@dataclass
class SweepResults:
    """Outputs of a case's simulations, in plan order."""

    sims: list[Simulation]
    outputs: list  # RunOutput or validate.cases.runner.RunRecord (same fields)
    _table: pd.DataFrame | None = field(default=None, repr=False, compare=False)

    @property
    def table(self) -> pd.DataFrame:
        """One row per simulation: labels (variant, speed_kmh, seed) and summary metrics.

        Built once (a parametric case's items read it hundreds of times); a copy is returned,
        so a caller that changes it changes only its own."""
        if self._table is None:
            rows = []
            for sim, out in zip(self.sims, self.outputs, strict=True):
                rows.append({"key": sim.key, **sim.labels, **out.summary, "seconds": out.seconds})
            self._table = pd.DataFrame(rows)
        return self._table.copy(deep=False)

    def select(self, **labels) -> list[tuple[Simulation, RunOutput]]:
        """Simulations whose labels equal the given values (floats compared to 1e-9)."""
        picked = []
        for sim, out in zip(self.sims, self.outputs, strict=True):
            ok = True
            for k, v in labels.items():
                have = sim.labels.get(k)
                if isinstance(v, float) or isinstance(have, float):
                    ok &= have is not None and abs(float(have) - float(v)) < 1e-9
                else:
                    ok &= have == v
            if ok:
                picked.append((sim, out))
        return picked


def run_sweep(
    sims: Sequence[Simulation],
    sims_dir: Path,
    on_done=None,
    case: Mapping | None = None,
    stream=sys.stderr,
) -> SweepResults:
    """Run (or reuse) every simulation into ``sims_dir/<key>/``, in parallel and resumable
    (:mod:`validate.cases.runner`; ``case.n_jobs``, ``case.resume``, ``case.cache_dir``,
    ``case.keep_results``, ``case.executor``, ``case.dask_address``); one progress line per
    finished simulation."""
    from validate.cases.runner import run_simulations

    case = case or {}
    records = run_simulations(
        sims,
        sims_dir,
        on_done=on_done,
        n_jobs=case.get("n_jobs"),
        resume=bool(case.get("resume", True)),
        cache_dir=case.get("cache_dir"),
        keep_results=bool(case.get("keep_results", True)),
        executor=str(case.get("executor") or "local"),
        dask_address=case.get("dask_address"),
        stream=stream,
    )
    return SweepResults(list(sims), records)
