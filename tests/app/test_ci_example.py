"""The users' CI example (issue 12 must-show 4): examples/ci/acceptance.sh passes, publishes
junit.xml and scorecard.md, and exits non-zero when a gate is raised above the achieved
score; github-actions.yml runs the same cases and publishes the same files."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parents[2]
SCRIPT = Path("examples") / "ci" / "acceptance.sh"


def _acceptance(
    clone: Path, tmp: Path, *overrides: str, cases: str | None = None, root: Path | None = None
):
    """Run the shell form with this interpreter (vbisim importable from ``clone``/src);
    ``root`` holds the store and the runner's cache (default under ``tmp``)."""
    summary = tmp / "summary.md"
    env = {
        **os.environ,
        "PYTHON": sys.executable,
        "PYTHONPATH": str(clone / "src"),
        "VBISIM_ROOT": str(root or tmp / "project"),
        "VBISIM_RESULTS": str(tmp / "results"),
        "GITHUB_STEP_SUMMARY": str(summary),
    }
    if cases is not None:
        env["VBISIM_CASES"] = cases
    else:
        env.pop("VBISIM_CASES", None)
    proc = subprocess.run(
        ["bash", str(clone / SCRIPT), *overrides],
        env=env,
        capture_output=True,
        text=True,
        timeout=900,
    )
    return proc, tmp / "results", summary


def _achieved_total(results: Path, case: str) -> float:
    text = (results / case / "scorecard.txt").read_text()
    return float(re.search(r"total score ([0-9.]+)", text).group(1))


def _junit_failures(path: Path) -> list[str]:
    suite = ET.parse(path).getroot().find("testsuite")
    return [c.get("name") for c in suite.findall("testcase") if c.find("failure") is not None]


def test_shell_form_passes_then_fails_on_a_raised_gate(tmp_path):
    """The cheapest case (tno on one seed, no tracking; the second run reuses the first's
    simulations): as shipped it passes; with min_total raised above the total it achieved,
    the script exits 1 and junit.xml names the failed gate."""
    fast = ("case.seeds=[1]", "tracking=off")
    root = tmp_path / "project"
    ok, results, summary = _acceptance(REPO, tmp_path / "a", *fast, cases="tno", root=root)
    assert ok.returncode == 0, ok.stderr[-3000:]
    assert "acceptance: PASS" in ok.stderr
    assert (results / "junit-tno.xml").is_file() and (results / "tno" / "report.html").is_file()
    assert _junit_failures(results / "junit-tno.xml") == []
    assert "## vbisim validation: case tno" in summary.read_text()

    raised = _achieved_total(results, "tno") + 0.05
    bad, results, summary = _acceptance(
        REPO, tmp_path / "b", *fast, f"case.gates.min_total={raised:.3f}", cases="tno", root=root
    )
    assert bad.returncode == 1, bad.stderr[-3000:]
    assert "a gate failed" in bad.stderr and "FAIL (exit 1)" in bad.stderr
    assert _junit_failures(results / "junit-tno.xml") == ["min_total"]
    assert "[FAILED] min_total" in summary.read_text()


@pytest.mark.slow
def test_shell_form_on_a_fresh_clone(tmp_path):
    """Both cases of the example, from a fresh clone of the committed tree."""
    if shutil.which("git") is None or not (REPO / ".git").exists():
        pytest.skip("needs git and a git checkout to clone")
    clone = tmp_path / "clone"
    subprocess.run(["git", "clone", "-q", str(REPO), str(clone)], check=True, timeout=120)
    ok, results, summary = _acceptance(clone, tmp_path / "a")
    assert ok.returncode == 0, ok.stderr[-3000:]
    for case in ("verify", "tno"):
        assert (results / f"junit-{case}.xml").is_file(), case
        assert f"case {case}" in summary.read_text()
    raised = _achieved_total(results, "verify") + 0.01
    bad, results, _ = _acceptance(
        clone, tmp_path / "b", f"case.gates.min_total={raised:.3f}", cases="verify"
    )
    assert bad.returncode == 1, bad.stderr[-3000:]
    assert "min_total" in _junit_failures(results / "junit-verify.xml")


def test_github_workflow_runs_the_cases_and_publishes_their_files():
    flow = yaml.safe_load((REPO / "examples" / "ci" / "github-actions.yml").read_text())
    steps = flow["jobs"]["acceptance"]["steps"]
    runs = "\n".join(s.get("run", "") for s in steps)
    assert "pip install" in runs
    for case in ("verify", "tno"):
        assert f"+case={case}" in runs
    assert "scorecard.md" in runs and "$GITHUB_STEP_SUMMARY" in runs
    junit = [s for s in steps if "junit" in s.get("uses", "")]
    assert junit and "junit.xml" in junit[0]["with"]["report_paths"]
    # the case steps go on after a failed gate so that everything is published; the job
    # still fails: a last step checks their outcomes
    cases = [s for s in steps if "+case=" in s.get("run", "")]
    assert all(s.get("continue-on-error") for s in cases)
    last = steps[-1]
    assert all(f"steps.{s['id']}.outcome" in last["if"] for s in cases)
    assert "exit 1" in last["run"]
