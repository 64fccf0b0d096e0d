"""The parallel, resumable case runner (validate.cases.runner; issue 8 "Parallel, resumable
case runner", issue 10 "Cases resume")."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from config_helpers import SMALL, composed

from validate.cases import cache as cache_module
from validate.cases import runner
from validate.cases.sweep import build_all, plan_sweep, run_sweep


@pytest.fixture
def small_sims():
    sims = plan_sweep(composed(*SMALL))
    build_all(sims)
    return sims


def test_hash_depends_on_what_is_simulated_only():
    base = composed(*SMALL)
    key = runner.simulation_hash(base)
    assert key == runner.simulation_hash(composed(*SMALL))  # deterministic
    other = composed(*SMALL[:-1], "+case.seeds=[7]", "tracking.uri=sqlite:////tmp/x.db")
    other_case = {k: v for k, v in other.items()}
    assert runner.simulation_hash(other_case) == key  # case and tracking do not count
    faster = composed(*SMALL, "speed_kmh=61")
    assert runner.simulation_hash(faster) != key
    seeded = composed(*SMALL, "road.seed=3")
    assert runner.simulation_hash(seeded) != key


def test_seeds_survive_run_presets():
    """A run's presets replace whole groups: the case's seed is applied after them."""
    cfg = composed(
        *SMALL,
        "+case.runs=[{name: a, presets: {road: scr}}]",
    )
    sims = plan_sweep(cfg)
    assert sorted({s.cfg["road"]["seed"] for s in sims}) == [1, 2]
    assert len({runner.simulation_hash(s.cfg) for s in sims}) == len(sims)


def test_rigid_twins_pair_each_bridge_run(tmp_path):
    cfg = composed(
        "vehicle=quarter_car",
        "bridge=simple_beam",
        "road=iso8608",
        "tracking=off",
        "+case.name=pairs",
        "+case.speeds_kmh=[40]",
        "+case.seeds=[1]",
        "+case.rigid_twins=true",
    )
    sims = plan_sweep(cfg)
    assert [s.key for s in sims] == ["v40_s1-B", "v40_s1-R"]
    bridge_run, rigid_run = sims
    assert rigid_run.cfg["bridge"]["model"] == "rigid"
    assert rigid_run.cfg["scenario"]["run_m"] == bridge_run.cfg["bridge"]["span_m"]
    assert rigid_run.cfg["road"] == bridge_run.cfg["road"]
    assert rigid_run.labels["span"] == bridge_run.labels["span"] == "simple_beam"
    assert (bridge_run.labels["surface"], rigid_run.labels["surface"]) == ("bridge", "rigid")


@pytest.mark.parametrize("n_jobs", [1, 2])
def test_second_run_reuses_everything_and_gives_the_same_summaries(tmp_path, small_sims, n_jobs):
    cache = tmp_path / "cache"
    case = {"n_jobs": n_jobs, "cache_dir": str(cache), "keep_results": True}
    seen = []
    first = run_sweep(
        small_sims, tmp_path / "a", case=case, on_done=lambda s, o: seen.append(s.key)
    )
    assert sorted(seen) == sorted(s.key for s in small_sims)
    assert not any(o.reused for o in first.outputs)
    second = run_sweep(small_sims, tmp_path / "b", case=case)
    assert all(o.reused for o in second.outputs)
    for a, b in zip(first.outputs, second.outputs, strict=True):
        assert json.dumps(a.summary, sort_keys=True) == json.dumps(b.summary, sort_keys=True)
        assert (a.result.wheel_load_N == b.result.wheel_load_N).all()
    # the case's own folders link to the entries and hold the contract files
    run_dir = tmp_path / "b" / small_sims[0].key
    assert (run_dir / "summary.json").is_file() and (run_dir / "timeseries.parquet").is_file()
    # in plan order, whatever the completion order
    assert [o.run_dir.name for o in second.outputs] == [s.key for s in small_sims]


def test_incomplete_entries_are_recomputed(tmp_path, small_sims, capsys):
    cache = tmp_path / "cache"
    case = {"n_jobs": 1, "cache_dir": str(cache)}
    run_sweep(small_sims[:2], tmp_path / "a", case=case)
    entries = sorted(p for p in cache.iterdir() if not p.name.startswith("."))
    # a power loss mid-write: an entry without its record, and a stray scratch folder
    (entries[0] / cache_module.RECORD).unlink()
    (cache / f".{entries[1].name}.tmp-999").mkdir()
    again = run_sweep(small_sims[:2], tmp_path / "b", case=case)
    reused = {o.run_dir.name: o.reused for o in again.outputs}
    assert sorted(reused.values()) == [False, True]
    assert f"cache entry {entries[0]} is not used" in capsys.readouterr().err


def test_resume_off_recomputes(tmp_path, small_sims):
    case = {"n_jobs": 1, "cache_dir": str(tmp_path / "cache")}
    run_sweep(small_sims[:1], tmp_path / "a", case=case)
    again = run_sweep(small_sims[:1], tmp_path / "b", case={**case, "resume": False})
    assert not again.outputs[0].reused


def test_summary_only_records_say_why_there_is_no_result(tmp_path, small_sims):
    case = {"n_jobs": 1, "cache_dir": str(tmp_path / "cache"), "keep_results": False}
    out = run_sweep(small_sims[:1], tmp_path / "a", case=case).outputs[0]
    with pytest.raises(RuntimeError, match="keep_results"):
        out.result  # noqa: B018


def test_n_jobs_resolution():
    cores = runner.available_cores()
    assert runner.resolve_n_jobs(None) == cores == runner.resolve_n_jobs(0)
    assert runner.resolve_n_jobs(1) == 1
    assert runner.resolve_n_jobs(-1) == cores


def test_progress_lines_count_and_estimate():
    lines = []

    class Sink:
        def write(self, text):
            lines.append(text)

        def flush(self):
            pass

    progress = runner.Progress(total=4, reused=2, stream=Sink())
    progress.report("a", 0.5)
    text = "".join(lines)
    assert text.startswith("[3/4] a done in 0.50 s") and "ETA" in text and "2 reused" in text


@pytest.mark.slow
def test_interrupted_case_resumes_with_the_same_scorecard(tmp_path):
    """Ctrl-C half way through +case=tno, then the same command again: the finished
    simulations are reused and the scorecard equals an uninterrupted run's."""
    env = {**os.environ, "VBISIM_ROOT": str(tmp_path)}
    env.pop("HYDRA_FULL_ERROR", None)

    def cmd(out):
        return [
            sys.executable,
            "-m",
            "validate",
            "+case=tno",
            "tracking=off",
            "case.n_jobs=2",
            f"hydra.run.dir={out}",
        ]

    proc = subprocess.Popen(
        cmd(tmp_path / "first"), cwd=tmp_path, env=env, stderr=subprocess.PIPE, text=True
    )
    done = 0
    deadline = time.monotonic() + 600
    while done < 6 and time.monotonic() < deadline:
        line = proc.stderr.readline()
        if not line:
            break
        done += " done in " in line
    proc.send_signal(signal.SIGINT)
    proc.communicate(timeout=120)
    assert proc.returncode != 0
    again = subprocess.run(
        cmd(tmp_path / "second"), cwd=tmp_path, env=env, capture_output=True, text=True, timeout=900
    )
    assert again.returncode == 0, again.stderr[-3000:]
    reused = int(again.stderr.split(" reused from ")[0].rsplit(":", 1)[1])
    assert reused >= 6
    fresh = subprocess.run(
        [*cmd(tmp_path / "third")[:-1], "case.resume=false", f"hydra.run.dir={tmp_path / 'third'}"],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert fresh.returncode == 0
    for name in ("scorecard.csv", "sweep_summary.csv"):
        a = (tmp_path / "second" / name).read_text()
        b = (tmp_path / "third" / name).read_text()
        if name == "sweep_summary.csv":  # wall-clock seconds differ; everything else may not
            import pandas as pd

            fa = pd.read_csv(tmp_path / "second" / name).drop(columns="seconds")
            fb = pd.read_csv(tmp_path / "third" / name).drop(columns="seconds")
            pd.testing.assert_frame_equal(fa, fb)
        else:
            assert a == b
    assert Path(tmp_path / "second" / "scorecard.txt").is_file()


def test_dask_executor_gives_the_same_summaries(tmp_path, small_sims):
    """case.executor=dask on a local distributed cluster: the same entries as the local runner."""
    distributed = pytest.importorskip("distributed")
    local = run_sweep(
        small_sims, tmp_path / "local", case={"n_jobs": 1, "cache_dir": str(tmp_path / "a")}
    )
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        remote = run_sweep(
            small_sims,
            tmp_path / "dask",
            case={
                "executor": "dask",
                "dask_address": cluster.scheduler_address,
                "cache_dir": str(tmp_path / "b"),
            },
        )
    assert not any(o.reused for o in remote.outputs)
    for a, b in zip(local.outputs, remote.outputs, strict=True):
        assert json.dumps(a.summary, sort_keys=True) == json.dumps(b.summary, sort_keys=True)


@pytest.mark.slow  # run by .ci/run after the default suite
def test_a_case_through_dask_gives_the_default_scorecard(tmp_path):
    """+case=tno with case.executor=dask on a local cluster: the scorecard of the default
    runner, byte for byte (issue 10, "Scale out")."""
    distributed = pytest.importorskip("distributed")
    env = {**os.environ, "VBISIM_ROOT": str(tmp_path)}
    env.pop("HYDRA_FULL_ERROR", None)
    base = [sys.executable, "-m", "validate", "+case=tno", "case.seeds=[1,2]", "tracking=off"]
    default = subprocess.run(
        [*base, f"hydra.run.dir={tmp_path / 'local'}", f"case.cache_dir={tmp_path / 'c1'}"],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert default.returncode == 0, default.stderr[-3000:]
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        dask = subprocess.run(
            [
                *base,
                "case.executor=dask",
                f"case.dask_address={cluster.scheduler_address}",
                f"case.cache_dir={tmp_path / 'c2'}",
                f"hydra.run.dir={tmp_path / 'dask'}",
            ],
            cwd=tmp_path,
            env=env,
            capture_output=True,
            text=True,
            timeout=600,
        )
    assert dask.returncode == 0, dask.stderr[-3000:]
    assert "on dask tcp://" in dask.stderr
    for name in ("scorecard.csv", "scorecard.txt"):
        a = (tmp_path / "local" / name).read_text().splitlines()[3:]
        b = (tmp_path / "dask" / name).read_text().splitlines()[3:]
        assert a == b, name


def test_a_reused_simulation_is_checked_but_not_built_again(tmp_path):
    """build_all checks every cell's ranges but builds only the cells still to run; a reused
    cell's models are built on first use, and its child-run tags come from its record."""
    from validate.errors import ConfigError

    cfg = composed(*SMALL)
    sims = plan_sweep(cfg)
    case = {"n_jobs": 1, "cache_dir": str(tmp_path / "cache")}
    first = run_sweep(sims[:2], tmp_path / "a", case=case)  # models built in the worker
    plan = runner.plan_case(sims, case)
    done = [r is not None for r in plan.records]
    assert done[:2] == [True, True] and not any(done[2:])
    again = plan_sweep(cfg)
    build_all(again, done=done)
    assert [s._models is not None for s in again[:2]] == [False, False]  # reused: not built
    assert again[2]._models is not None  # the first cell still to run is built
    second = run_sweep(again, tmp_path / "b", case=case, plan=plan)
    assert [o.tags for o in second.outputs[:2]] == [o.tags for o in first.outputs]
    assert "dt_s" in second.outputs[0].tags  # the time-step advice's tags, kept in record.json
    assert second.outputs[0].models.vehicle is not None  # built on first use
    bad = plan_sweep(cfg)
    bad[0].cfg["scenario"]["approach_m"] = -1.0  # the first config (its case node) is checked
    with pytest.raises(ConfigError, match="scenario.approach_m"):
        build_all(bad, done=[True] * len(bad))


def test_build_all_builds_once_per_cell_and_checks_every_seed(monkeypatch):
    """The seeds of one cell differ only in the road realisation: the models are built for
    one of them (the others build theirs on first use), but every seed's ranges are checked,
    and every other difference (here the speed) is built."""
    from validate.cases import sweep as sweep_module
    from validate.errors import ConfigError

    sims = plan_sweep(composed(*SMALL))  # 3 speeds x 2 seeds
    built = []
    real = sweep_module.build_models
    monkeypatch.setattr(sweep_module, "build_models", lambda c: built.append(c) or real(c))
    build_all(sims)
    assert sorted((c["speed_kmh"], c["road"]["seed"]) for c in built) == [
        (40.0, 1),
        (60.0, 1),
        (80.0, 1),
    ]
    assert sims[1].models.road is not None  # built on first use
    bad = plan_sweep(composed(*SMALL))
    bad[1].cfg["road"]["seed"] = -3  # a seed the first of its cell does not share
    with pytest.raises(ConfigError, match="road.seed"):
        build_all(bad)


def test_the_case_key_follows_the_config_and_not_the_tracking_store():
    cfg = composed(*SMALL)
    assert runner.case_key(cfg) == runner.case_key({**cfg, "tracking": {"uri": "elsewhere"}})
    assert runner.case_key(cfg) != runner.case_key({**cfg, "speed_kmh": 61.0})


def test_each_variant_is_spread_over_the_whole_run():
    """The run order interleaves the variants (each in its own order), so that every half of
    the run holds half of each variant, whichever the plan lists last."""
    groups = ["7"] * 60 + ["8"] * 30 + ["reading"] * 10
    order = runner.interleaved(list(range(100)), groups)
    assert sorted(order) == list(range(100))
    first_half = order[:50]
    assert sum(1 for i in first_half if groups[i] == "7") == 30
    assert sum(1 for i in first_half if groups[i] == "8") == 15
    assert sum(1 for i in first_half if groups[i] == "reading") == 5
    for g in ("7", "8", "reading"):  # each variant keeps its own order
        mine = [i for i in order if groups[i] == g]
        assert mine == sorted(mine)
