"""The jobs a basic sweep will launch, formed from Hydra's public override parser
(validate.preflight), against Hydra's own BasicSweeper on the same overrides."""

from __future__ import annotations

import pytest
from hydra._internal.core_plugins.basic_sweeper import BasicSweeper
from hydra.core.override_parser.overrides_parser import OverridesParser
from omegaconf import OmegaConf

from validate.preflight import BASIC_SWEEPER, count_jobs, job_overrides


def config(task: list[str], params: dict | None = None, sweeper: str = BASIC_SWEEPER):
    return OmegaConf.create(
        {
            "hydra": {
                "sweeper": {"_target_": sweeper, "params": params or {}},
                "overrides": {"task": task},
            }
        }
    )


def hydra_jobs(task: list[str], params: dict | None = None) -> list[list[str]]:
    arguments = [f"{k}={v}" for k, v in (params or {}).items()] + task
    parsed = OverridesParser.create().parse_overrides(arguments)
    return [list(job) for batch in BasicSweeper.split_arguments(parsed, None) for job in batch]


@pytest.mark.parametrize(
    ("task", "params"),
    [
        (["speed_kmh=40,60,80"], None),
        (["speed_kmh=40,60", "road=iso8608", "road.seed=1,2,3"], None),
        (["+case=tno", "speed_kmh=40,60", "speed_kmh=50,70,90"], None),  # last one wins
        (["road.seed=1,2"], {"speed_kmh": "30,50"}),  # sweeper params first
        (["tracking=mlflow,off", "vehicle=tno_7dof,dump_8dof"], None),
        (["speed_kmh=60"], None),
        (["road.seed=range(1,4)", "speed_kmh=40,60"], None),
    ],
)
def test_jobs_match_hydras_basic_sweeper(task, params):
    expected = hydra_jobs(task, params)
    assert job_overrides(config(task, params)) == expected
    assert count_jobs(config(task, params)) == len(expected)


def test_other_sweepers_and_interval_sweeps_are_not_guessed():
    assert job_overrides(config(["x=1,2"], sweeper="hydra_plugins.optuna.OptunaSweeper")) is None
    assert count_jobs(config(["x=interval(0,1)"])) is None  # not a discrete sweep
    assert job_overrides(config(["x=1,2", "bad=[1,"])) is None  # Hydra reports it itself
