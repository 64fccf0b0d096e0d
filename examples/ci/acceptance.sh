#!/usr/bin/env bash
# vbisim's acceptance gates in your own CI, as a plain shell script (the same steps as
# github-actions.yml beside it). Run it from a clone of vbisim:
#
#     bash examples/ci/acceptance.sh                        # install, run verify and tno
#     bash examples/ci/acceptance.sh case.gates.min_total=0.99   # extra overrides for every case
#
# Steps: install vbisim into a virtual environment (skipped when $PYTHON names an interpreter
# that already has it), run each case of $VBISIM_CASES with `python -m validate +case=NAME`,
# collect each case's junit.xml (test results) and scorecard.md (appended to
# $GITHUB_STEP_SUMMARY when that is set), and exit non-zero when any case does: 1 when an
# acceptance gate failed, 2 on bad input, 3 on an internal error. Every case runs even when an
# earlier one fails, so that all results are published.
#
# Environment: PYTHON (an interpreter with vbisim installed; default: install into
# $VENV, default .venv-acceptance), VBISIM_CASES (default "verify tno"), VBISIM_RESULTS
# (where results go, default acceptance-results/), VBISIM_SPEC (what pip installs, default
# the clone: ".").
set -uo pipefail
cd "$(dirname "$0")/../.."

CASES=${VBISIM_CASES:-verify tno}
RESULTS=${VBISIM_RESULTS:-acceptance-results}

if [ -z "${PYTHON:-}" ]; then
    VENV=${VENV:-.venv-acceptance}
    python3 -m venv "$VENV" && "$VENV/bin/pip" install -q -c constraints.txt "${VBISIM_SPEC:-.}" || {
        echo "acceptance: installing vbisim failed" >&2
        exit 3
    }
    PYTHON="$VENV/bin/python"
fi

mkdir -p "$RESULTS"
status=0
for case in $CASES; do
    out="$RESULTS/$case"
    echo "acceptance: +case=$case -> $out" >&2
    "$PYTHON" -m validate "+case=$case" "hydra.run.dir=$out" "$@"
    rc=$?
    if [ -f "$out/junit.xml" ]; then
        cp "$out/junit.xml" "$RESULTS/junit-$case.xml"
    fi
    if [ -n "${GITHUB_STEP_SUMMARY:-}" ] && [ -f "$out/scorecard.md" ]; then
        cat "$out/scorecard.md" >> "$GITHUB_STEP_SUMMARY"
    fi
    if [ "$rc" -ne 0 ]; then
        echo "acceptance: case $case exited $rc ($([ "$rc" -eq 1 ] && echo 'a gate failed' || echo 'error'))" >&2
        [ "$status" -eq 0 ] && status=$rc
    fi
done
echo "acceptance: $([ "$status" -eq 0 ] && echo PASS || echo "FAIL (exit $status)"); results in $RESULTS" >&2
exit "$status"
