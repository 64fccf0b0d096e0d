"""The MLflow UI in a real browser (issue 12 must-show 1): ``+case=tno`` into a scratch store,
``mlflow server`` on 127.0.0.1, headless Chromium with a fresh profile on

- the experiment's runs page (the README's link ``#/experiments/<id>/runs``): the case's
  parent run is listed;
- the parent run's page: its name and ``score.total`` are shown;
- the parent run's ``report.html`` in MLflow's artifact viewer: the report renders inside
  the UI's sandboxed iframe, and the total score logged on the run, the summary, the gates
  and the embedded plots are in that iframe's rendered DOM, with nothing to scroll sideways;
  the URL the viewer fetches (``/get-artifact``) serves the file the case wrote, and in a
  1,400 px window that file has no horizontal overflow either.

The browser is driven over the DevTools protocol on a pipe (``browser_cdp.py``): each check
waits for what it looks for instead of guessing a load time.

Screenshots go to ``$VBISIM_SCREENSHOT_DIR`` (default: the test's tmp dir); ``.ci/run`` keeps
them as CI artifacts. Needs Debian's ``chromium`` (``.ci/run`` installs it as root); without it
the test skips and says so.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import urllib.error
import urllib.parse
import urllib.request
from pathlib import Path

import pytest
from browser_cdp import Chromium

from mlflow_server import serve

SRC = Path(__file__).resolve().parents[2] / "src"
BROWSERS = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")

pytestmark = pytest.mark.slow

#: The page's widths: scrollable, visible (without the vertical scroll bar), the window's and
#: the item table's [CSS px].
WIDTHS = (
    "({scroll: document.documentElement.scrollWidth, client: document.documentElement"
    ".clientWidth, window: window.innerWidth, table: (document.querySelector("
    "'table.scorecard') || {}).scrollWidth})"
)


def _browser() -> str:
    for name in BROWSERS:
        path = shutil.which(name)
        if path:
            return path
    pytest.skip(
        "no chromium binary on PATH (apt-get install chromium; .ci/run installs it as root)"
    )


class Browser:
    """A fresh headless Chromium (new profile) per page: nothing is remembered between loads."""

    def __init__(self, binary: str, work: Path, shots: Path):
        self.binary, self.work, self.shots = binary, work, shots
        self.loads = 0

    def open(self, url: str) -> Chromium:
        self.loads += 1
        chrome = Chromium(self.binary, self.work / f"profile{self.loads}")
        chrome.goto(url)
        return chrome


@pytest.fixture(scope="module")
def served_case(tmp_path_factory):
    """``+case=tno`` into a scratch project, then ``mlflow server`` on its store."""
    binary = _browser()
    root = tmp_path_factory.mktemp("ui")
    # this checkout's code, whatever the working directory (a relative PYTHONPATH would not do)
    path = os.pathsep.join(p for p in (str(SRC), os.environ.get("PYTHONPATH", "")) if p)
    env = {**os.environ, "VBISIM_ROOT": str(root), "PYTHONPATH": path}
    env.pop("HYDRA_FULL_ERROR", None)
    proc = subprocess.run(
        [sys.executable, "-m", "validate", "+case=tno", f"hydra.run.dir={root / 'out'}"],
        cwd=root,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    from mlflow import MlflowClient

    db = root / "mlruns" / "mlflow.db"
    client = MlflowClient(f"sqlite:///{db}")
    experiment = client.get_experiment_by_name("tno")
    runs = client.search_runs([experiment.experiment_id])
    (parent,) = [r for r in runs if "mlflow.parentRunId" not in r.data.tags]
    assert "report.html" in {a.path for a in client.list_artifacts(parent.info.run_id)}

    artifacts, log = root / "mlruns" / "artifacts", root / "server.log"
    with serve(f"sqlite:///{db}", artifacts, log, env, timeout=120.0) as base:
        shots = Path(os.environ.get("VBISIM_SCREENSHOT_DIR") or root / "screenshots")
        shots.mkdir(parents=True, exist_ok=True)
        yield {
            "base": base,
            "experiment_id": experiment.experiment_id,
            "parent": parent,
            "n_runs": len(runs),
            "browser": Browser(binary, root, shots),
            "shots": shots,
            "out": root / "out",
            "root": root,
        }


def test_runs_page_lists_the_case_in_a_fresh_profile(served_case):
    base, exp, parent = served_case["base"], served_case["experiment_id"], served_case["parent"]
    with served_case["browser"].open(f"{base}/#/experiments/{exp}/runs") as page:
        page.wait_for(f"document.body.innerText.includes({json.dumps(parent.info.run_name)})")
        # the count under the table: the parent and its children
        count = page.wait_for("(document.body.innerText.match(/(\\d+)\\s*matching runs/) || [])[1]")
        page.screenshot(served_case["shots"] / "tno_experiment_runs.png")
    assert int(count) == served_case["n_runs"]


def test_parent_run_page_shows_the_total_score(served_case):
    base, exp, parent = served_case["base"], served_case["experiment_id"], served_case["parent"]
    with served_case["browser"].open(
        f"{base}/#/experiments/{exp}/runs/{parent.info.run_id}"
    ) as page:
        page.wait_for(f"document.body.innerText.includes({json.dumps(parent.info.run_name)})")
        page.wait_for("document.body.innerText.includes('score.total')")
        text = page.evaluate("document.body.innerText")
        page.screenshot(served_case["shots"] / "tno_parent_run.png")
    total = parent.data.metrics["score.total"]
    assert f"{total:.4f}"[:-1] in text  # the UI prints more digits than four


def test_report_renders_in_the_artifact_viewer(served_case):
    base, exp, parent = served_case["base"], served_case["experiment_id"], served_case["parent"]
    url = f"{base}/#/experiments/{exp}/runs/{parent.info.run_id}/artifactPath/report.html"
    with served_case["browser"].open(url) as page:
        page.wait_for("document.querySelector('iframe.mlflow-html-iframe') !== null")
        # inside the viewer's sandboxed iframe: the report, rendered, with its plots decoded
        frame = page.child_frame_context
        shown = page.wait_for(
            "(document.getElementById('score-total') || {}).textContent", 60, frame
        )
        page.wait_for(
            "[...document.images].length > 2 && [...document.images].every(i => i.complete"
            " && i.naturalWidth > 0)",
            60,
            frame,
        )
        text = page.evaluate("document.body.innerText", frame())
        widths = page.evaluate(WIDTHS, frame())
        page.screenshot(served_case["shots"] / "tno_report_in_mlflow_ui.png")
    total = parent.data.metrics["score.total"]
    assert shown == f"{total:.3f}"
    # in the 1,400 px window the viewer's frame is narrower still: nothing scrolls sideways
    assert widths["scroll"] <= widths["client"], widths
    assert "Agreement with the paper, part by part" in text
    verdict = "PASS" if parent.data.tags.get("gate") == "pass" else "FAIL"
    assert f"gates: {verdict}" in text
    for gate in ("min_total", "hard.S2.7dof.n_dof", "no_invalid"):
        assert gate in text
    assert "Scorecard" in text and "S3.7dof.gross_weight_kN" in text


def test_report_reads_without_horizontal_scrolling_at_1400_px(served_case):
    """The report on its own (the file the case wrote, which the viewer's URL serves: the
    next test) in a 1,400 px wide window: the summary and the item table fit its width."""
    report = (served_case["out"] / "report.html").as_uri()
    with served_case["browser"].open(report) as page:
        page.wait_for("document.getElementById('score-total') !== null")
        page.wait_for("[...document.images].every(i => i.complete && i.naturalWidth > 0)")
        widths = page.evaluate(WIDTHS)
        page.screenshot(served_case["shots"] / "tno_report_1400px.png")
    assert widths["window"] == 1400
    assert widths["scroll"] <= widths["client"], widths
    assert widths["table"] <= widths["client"], widths


def test_viewer_url_serves_the_case_report(served_case):
    base, parent = served_case["base"], served_case["parent"]
    query = urllib.parse.urlencode({"path": "report.html", "run_uuid": parent.info.run_id})
    with urllib.request.urlopen(f"{base}/get-artifact?{query}", timeout=30) as response:
        assert response.headers.get_content_type() == "text/html"
        page = response.read()
    assert page == (served_case["out"] / "report.html").read_bytes()
