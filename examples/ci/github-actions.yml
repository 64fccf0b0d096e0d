# vbisim's acceptance gates in your own CI (GitHub Actions). Copy this file to
# .github/workflows/vbisim-acceptance.yml of a repository holding vbisim (or change the
# install step to install it from where you keep it). The job installs vbisim, runs the
# `verify` and `tno` validation cases, publishes each case's junit.xml as test results and
# its scorecard.md as the job summary, and fails when an acceptance gate fails (the case
# exits 1). examples/ci/acceptance.sh runs the same steps as a plain shell script.
name: vbisim acceptance

on:
  push:
  pull_request:

permissions:
  contents: read
  checks: write          # the test-results check of the junit step

jobs:
  acceptance:
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4

      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"   # the version CI tests the constraints with

      - name: Install vbisim
        run: python -m pip install -c constraints.txt .   # the versions CI tests

      - name: Case verify (closed-form and peer benchmarks)
        id: verify
        continue-on-error: true      # run tno and publish both; the last step fails the job
        run: python -m validate +case=verify hydra.run.dir=acceptance-results/verify

      - name: Case tno (7-DOF truck on the SCR stand-in)
        id: tno
        continue-on-error: true
        run: python -m validate +case=tno hydra.run.dir=acceptance-results/tno

      - name: Scorecards as the job summary
        if: always()
        run: cat acceptance-results/*/scorecard.md >> "$GITHUB_STEP_SUMMARY"

      - name: Test results (junit.xml)
        if: always()
        uses: mikepenz/action-junit-report@v4
        with:
          report_paths: acceptance-results/*/junit.xml
          check_name: vbisim acceptance gates

      - name: Keep the reports (report.html, scorecards, plots) and the MLflow store
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: vbisim-acceptance
          path: |
            acceptance-results/
            mlruns/

      - name: Fail on a failed gate
        if: steps.verify.outcome != 'success' || steps.tno.outcome != 'success'
        run: |
          echo "a vbisim acceptance gate failed (or a case could not run): see the summary"
          exit 1
