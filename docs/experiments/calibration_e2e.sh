#!/bin/bash
# Issue 12's calibration end to end in simulation (docs/results.md, "Calibration"), as a clinic
# would run it: intrinsics from rendered views of a board, the plan recorded with the rendered
# camera, extrinsics and kinematics from that dataset, then `reaching` before and after.
#   bash docs/experiments/calibration_e2e.sh [SESSION] [WORKDIR]
# SESSION defaults to docs/experiments/session-camera-scale-2pct.yaml; then
#   python3 docs/experiments/calibration_table.py WORKDIR SESSION
# prints every parameter against its true value.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
X=${EXOSERVO:-$here/build/release/apps/exoservo}
S=${1:-$here/docs/experiments/session-camera-scale-2pct.yaml}
W=${2:-$(mktemp -d)}
echo "work folder: $W"
board="--pattern chessboard:9x6:0.025"
$X calibrate render-board --config "$S" $board --views 20 --out "$W/board"
$X calibrate intrinsics "$W/board" $board --model pinhole-radtan-k3 --out "$W/camera.yaml" --quiet
$X calibrate plan --config "$S" --out "$W/plan.yaml"
$X sim --config "$S" --exercise "$W/plan.yaml" --controller ctc --intrinsics "$W/camera.yaml" \
  --record "$W/plan-data" --out "$W/plan-run" --quiet | tail -3
$X calibrate extrinsics "$W/plan-data" --kinematics --out "$W/calibration.yaml" --quiet
$X sim --config "$S" --exercise reaching --out "$W/before" --quiet | grep -E 'tool error'
$X sim --config "$S" --exercise reaching --calibration "$W/calibration.yaml" --out "$W/after" --quiet \
  | grep -E 'tool error'
