"""A coarse time step is advice, never a refusal (issue 10, "The time-step check becomes
advice"): the short-span bridge with a 2 ms step runs, warns in one line naming the
under-resolved modes, and records the step and the warning on the run."""

import json

from app_helpers import run_validate, store_runs


def test_coarse_step_on_the_short_span_warns_and_runs(project):
    run_dir = project / "run"
    proc = run_validate(
        project,
        "bridge=pc_18m",
        "speed_kmh=60",
        "solver.dt_s=0.002",
        "output.plots=false",
        f"hydra.run.dir={run_dir}",
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    out = proc.stdout + proc.stderr
    warnings = [line for line in out.splitlines() if line.startswith("warning: ")]
    assert len(warnings) == 1, out
    assert "bridge mode" in warnings[0] and "static midspan response" in warnings[0]
    summary = json.loads((run_dir / "summary.json").read_text())
    assert summary["dt_s"] == 0.002
    (run,) = store_runs(project)
    assert run.info.status == "FINISHED"
    assert run.data.tags["dt_s"] == "0.002" and run.data.tags["dt_auto"] == "false"
    assert run.data.tags["dt_warning"] in warnings[0]
