#!/bin/bash
# The figures a change that keeps the arithmetic must keep to the bit (issue 29's constraint):
# docs/results.md's Seed 000 and Seed 001 tables, `sim` on its defaults, the fault matrix, the
# shipped sample's replay both ways, and the calibration end to end. Run it with the binary
# before a change and after it, then compare the two folders:
#   EXOSERVO=/path/to/old/exoservo bash docs/experiments/behaviour_check.sh runs/before
#   bash docs/experiments/behaviour_check.sh runs/after
#   python3 docs/experiments/same_metrics.py runs/before runs/after
#   diff runs/before/calibration.yaml runs/after/calibration.yaml
# About 6 minutes on two cores.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
X=${EXOSERVO:-$here/build/release/apps/exoservo}
W=${1:?usage: behaviour_check.sh OUT_DIR}
mkdir -p "$W"
$X sim --out "$W/sim" --quiet > /dev/null
$X compare --exercises elbow-flexion-slow,elbow-flexion-fast,elbow-forearm \
  --controllers smc,ctc,pid --subjects s1 --out "$W/seed000" > /dev/null 2>&1
$X compare --exercises reaching --controllers adaptive-tde,adaptive-tde-norec,adaptive-jacobian \
  --subjects s1,s2,s3 --out "$W/seed001" > /dev/null 2>&1
$X faults --out "$W/faults" > /dev/null 2>&1
sample="$here/datasets/samples/reach-short"
$X replay "$sample" --out "$W/replay-tracker" --quiet > /dev/null
$X replay "$sample" --recorded-measurements --out "$W/replay-estimators" --quiet > /dev/null
# The calibration: its solved file, whose every number a change must keep.
c="$W/calibration-work"
EXOSERVO="$X" bash "$here/docs/experiments/calibration_e2e.sh" "$here/docs/experiments/session-camera-scale-2pct.yaml" \
  "$c" > /dev/null
cp "$c/calibration.yaml" "$W/calibration.yaml"
mkdir -p "$W/calibration-after" && cp "$c/after/metrics.json" "$W/calibration-after/metrics.json"
rm -rf "$c"
# The fault matrix's table holds every case's figures; its folders hold the sessions' metrics.
echo "behaviour_check: $W"
