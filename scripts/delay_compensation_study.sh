#!/usr/bin/env bash
# The delay-compensation study: tunes the transport feedback options measured, smith and
# kalman with the same evaluation budget and seed, each judged on the tuner's held-out validation
# set (every built-in scenario and tune.validation_draws draws of the uncertainty set), then writes
# OUT/index.html comparing the runs (`dctsync report`).
#   scripts/delay_compensation_study.sh [OUT (default results/delay_compensation)] [EVALUATIONS (default 1500)]
# Expects a built tree (scripts/build.sh release). A tune that exits 1 (a held-out case lost) still
# counts: its tune.json says which; the study goes on and exits 0.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/delay_compensation}
evaluations=${2:-1500}
exe=build/release/apps/dctsync
for feedback in measured smith kalman; do
  status=0
  # Evaluation-bound, not time-bound, so that every option gets the same budget on any machine; one
  # tune each (no ensemble), as the figures of docs/studies/2026-12-22-delay-compensation.md were measured.
  "$exe" tune --out "$out/$feedback" --set controller.transport.feedback="$feedback" \
    --set tune.max_evaluations="$evaluations" --set tune.max_time_s=36000 --set tune.ensemble=1 || status=$?
  if [[ $status -gt 1 ]]; then echo "delay_compensation_study: tune of $feedback failed ($status)" >&2; exit "$status"; fi
done
"$exe" report --out "$out"
