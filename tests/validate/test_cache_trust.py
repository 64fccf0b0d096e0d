"""The simulation cache cannot lie (issue 25): its entries are data, verified before reuse;
an entry that does not verify is computed again (never reused, never an error); two
invocations sharing one cache both succeed with the same results."""

from __future__ import annotations

import json
import os
import pickle
import subprocess
import sys

import pytest
from config_helpers import SMALL, composed

from validate.cases import cache as cache_module
from validate.cases.sweep import build_all, plan_sweep, run_sweep

#: two simulations of the runner tests' small case
TWO = (*SMALL[:-2], "+case.speeds_kmh=[40,60]", "+case.seeds=[1]")


@pytest.fixture
def cached(tmp_path):
    """Two simulations run once into a cache: ``(sims, case, first sweep, entries)``."""
    sims = plan_sweep(composed(*TWO))
    build_all(sims)
    case = {"n_jobs": 1, "cache_dir": str(tmp_path / "cache"), "keep_results": True}
    first = run_sweep(sims, tmp_path / "first", case=case)
    entries = [o.run_dir.resolve() for o in first.outputs]
    return sims, case, first, entries


def _edit_number(entry):
    summary = json.loads((entry / "summary.json").read_text())
    key = next(k for k in summary if k.startswith("rms_kN."))
    summary[key] = summary[key] * 1.5 + 1.0
    (entry / "summary.json").write_text(json.dumps(summary))


def _truncate(entry):
    (entry / "timeseries.parquet").write_bytes(b"")


def _garbage(entry):
    (entry / "result.json").write_bytes(os.urandom(64))


def _no_manifest(entry):
    (entry / cache_module.MANIFEST).unlink()


def _extra_file(entry):
    (entry / "result.pkl").write_bytes(pickle.dumps({"x": 1}))


def _other_key(entry):
    manifest = json.loads((entry / cache_module.MANIFEST).read_text())
    manifest["key"] = "0" * 24
    (entry / cache_module.MANIFEST).write_text(json.dumps(manifest))


def _forged_manifest(entry):
    """A number edited and the manifest's digest updated to match: the entry verifies, as
    any data would; what the cache guards against is corruption and stale entries."""
    _edit_number(entry)
    manifest = json.loads((entry / cache_module.MANIFEST).read_text())
    manifest["files"]["summary.json"] = cache_module._sha256(entry / "summary.json")
    (entry / cache_module.MANIFEST).write_text(json.dumps(manifest))


@pytest.mark.parametrize(
    "tamper", [_edit_number, _truncate, _garbage, _no_manifest, _extra_file, _other_key]
)
def test_a_tampered_entry_is_named_and_computed_again(cached, tmp_path, capsys, tamper):
    sims, case, first, entries = cached
    capsys.readouterr()
    tamper(entries[0])
    again = run_sweep(sims, tmp_path / "again", case=case)
    err = capsys.readouterr().err
    assert f"cache entry {entries[0]} is not used" in err
    assert [o.reused for o in again.outputs] == [False, True]
    for a, b in zip(first.outputs, again.outputs, strict=True):
        assert json.dumps(a.summary, sort_keys=True) == json.dumps(b.summary, sort_keys=True)
    assert cache_module.read_entry(entries[0], again.outputs[0].key, True) is not None
    assert not (entries[0] / "result.pkl").exists()  # a stranger's file is not kept
    leftovers = [
        p.name for p in entries[0].parent.iterdir() if ".tmp-" in p.name or ".old-" in p.name
    ]
    assert leftovers == []


def test_a_consistent_forgery_is_data_not_code(cached, tmp_path):
    """The manifest proves integrity, not authorship: a forged but consistent entry is reused
    as the number it holds; reading it can still execute nothing (no pickle is ever read)."""
    sims, case, _, entries = cached
    _forged_manifest(entries[0])
    again = run_sweep(sims, tmp_path / "again", case=case)
    assert again.outputs[0].reused


def test_entries_hold_data_only_and_load_without_pickle(cached, monkeypatch):
    sims, case, first, entries = cached
    allowed = {".json", ".yaml", ".parquet"}
    for entry in entries:
        for path in entry.rglob("*"):
            if path.is_file():
                assert path.suffix in allowed, path
                assert not path.read_bytes().startswith(b"\x80"), path  # pickle's magic

    def refuse(*args, **kwargs):
        raise AssertionError("pickle used")

    monkeypatch.setattr(pickle, "load", refuse)
    monkeypatch.setattr(pickle, "loads", refuse)
    fresh = run_sweep(sims, entries[0].parent.parent / "reread", case=case)
    assert fresh.outputs[0].result.wheel_load_N.shape == first.outputs[0].result.wheel_load_N.shape


def test_the_key_follows_the_solver_not_the_reports(monkeypatch, tmp_path):
    """An edit to a report module leaves every key as it was; an edit to vbisim changes it."""
    import shutil

    src = tmp_path / "src"
    for name in ("vbisim", "validate"):
        shutil.copytree(
            os.path.join(os.path.dirname(cache_module.__file__), "..", "..", name),
            src / name,
            ignore=shutil.ignore_patterns("__pycache__"),
        )
    copy = src / "validate" / "cases" / "cache.py"
    run = [sys.executable, "-c", "from validate.cases.cache import code_hash; print(code_hash())"]
    env = {**os.environ, "PYTHONPATH": str(src)}

    def key() -> str:
        return subprocess.run(run, env=env, capture_output=True, text=True, check=True).stdout

    assert copy.is_file()
    before = key()
    (src / "validate" / "html_report.py").write_text("# edited\n", encoding="utf-8")
    (src / "validate" / "scoring" / "items.py").write_text("# edited\n", encoding="utf-8")
    assert key() == before
    kernel = src / "vbisim" / "solve" / "newmark.py"
    kernel.write_text(kernel.read_text() + "\n# edited\n")
    assert key() != before


def test_a_road_file_counts_by_its_contents(tmp_path):
    """An edited road profile is a new simulation, though its path is the same."""
    road = tmp_path / "road.csv"
    road.write_text("x_m,left_m,right_m\n0,0,0\n100,0.001,0.001\n")
    cfg = composed("road=file", f"road.path={road}", "tracking=off")
    before = cache_module.simulation_hash(cfg)
    assert cache_module.simulation_hash(cfg) == before
    road.write_text("x_m,left_m,right_m\n0,0,0\n100,0.002,0.001\n")
    assert cache_module.simulation_hash(cfg) != before


def test_two_invocations_sharing_one_cache_both_succeed(tmp_path):
    """Two terminals (or CI jobs) start the same case into one new cache: both exit 0, and
    their scorecards are the same."""
    env = {**os.environ, "VBISIM_ROOT": str(tmp_path)}
    env.pop("HYDRA_FULL_ERROR", None)

    def start(name: str) -> subprocess.Popen:
        return subprocess.Popen(
            [
                sys.executable, "-m", "validate", "+case=tno", "case.seeds=[1,2]",
                "tracking=off", "output.plots=false", "case.plots=false",
                f"case.cache_dir={tmp_path / 'cache'}", f"hydra.run.dir={tmp_path / name}",
            ],
            cwd=tmp_path, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
        )  # fmt: skip

    procs = [start("a"), start("b")]
    errors = [p.communicate(timeout=300)[1] for p in procs]
    assert [p.returncode for p in procs] == [0, 0], errors
    a, b = ((tmp_path / n / "scorecard.csv").read_text() for n in "ab")
    assert a == b
