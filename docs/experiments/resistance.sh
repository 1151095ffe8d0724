#!/usr/bin/env bash
# Where the resistance thresholds come from (docs/safety.md, "Resistance"; ResistanceLimits::
# threshold): the largest |ρ| each joint holds for the check's sustain time (0.15 s) in normal
# sessions, with the check itself switched off. Every shipped joint exercise under pid, ctc and smc
# and the Cartesian exercises under adaptive-tde (ideal camera), and the calibration plan of the
# 2 % session (the fastest, widest motion shipped) under ctc, subjects s1, s2 and s3; then the
# spastic subject s1-spastic with and without its catch (the plant's spasticity off: hypertonia
# only). Prints the largest sustained |ρ| per joint and the run it came from. Needs python3-numpy.
set -euo pipefail
# The analysis at the end needs numpy: find out now, not after the runs.
${PYTHON:-python3} -c 'import numpy' 2>/dev/null ||
  { echo "resistance.sh: ${PYTHON:-python3} has no numpy (apt-get install python3-numpy; PYTHON=/usr/bin/python3)" >&2; exit 2; }
exo=${EXO:-build/release/apps/exoservo}
out=${1:-runs/resistance}
mkdir -p "$out"
off='/^  resistance_nm:/d; s/^supervisor:/supervisor:\n  resistance_nm: [1000, 1000, 1000, 1000, 1000, 1000, 1000]/'
sed "$off" config/sim/default.yaml > "$out/session.yaml"
sed "s/^  spasticity: true/  spasticity: false/" "$out/session.yaml" > "$out/no-catch.yaml"
sed "$off" docs/experiments/session-camera-scale-2pct.yaml > "$out/plan-session.yaml"
sed "s/^  spasticity: true/  spasticity: false/" "$out/plan-session.yaml" > "$out/plan-no-catch.yaml"
"$exo" calibrate plan --config "$out/plan-session.yaml" --out "$out/plan.yaml" > /dev/null
run() {  # group config exercise controller subject [camera]
  "$exo" sim --quiet --config "$out/$2.yaml" --exercise "$3" --controller "$4" --subject "$5" ${6:+--camera "$6"} \
      --out "$out/$1/$(basename "$3" .yaml)_${4}_$5" > /dev/null
  rm -f "$out/$1/$(basename "$3" .yaml)_${4}_$5/report.html"
}
for e in elbow-flexion-fast elbow-flexion-slow elbow-forearm forearm-pronation-supination shoulder-horizontal-flexion \
         shoulder-rotation shoulder-vertical-flexion wrist-deviation wrist-flexion-extension; do
  for c in pid ctc smc; do
    for s in s1 s2 s3; do run normal session "$e" "$c" "$s"; done
    run spastic session "$e" "$c" s1-spastic
    run hypertonia no-catch "$e" "$c" s1-spastic
  done
done
for e in reaching hand-to-mouth reach-to-shelf; do
  for s in s1 s2 s3; do run normal session "$e" adaptive-tde "$s" ideal; done
done
for s in s1 s2 s3; do run normal plan-session "$out/plan.yaml" ctc "$s" ideal; done
run spastic plan-session "$out/plan.yaml" ctc s1-spastic ideal
run hypertonia plan-no-catch "$out/plan.yaml" ctc s1-spastic ideal
${PYTHON:-python3} - "$out" <<'PY'
import glob, sys
import numpy as np
from numpy.lib.stride_tricks import sliding_window_view
SUSTAIN, SETTLE = 0.15, 0.27  # ResistanceLimits::sustain_time; the filters' settling (5 T)
def sustained(path):
    f = open(path); head = f.readline().strip().split(",")
    cols = [head.index("t_s"), head.index("safety")] + [head.index("resistance%d_nm" % j) for j in range(1, 8)]
    d = np.loadtxt(f, delimiter=",", usecols=cols, ndmin=2)
    t, r = d[:, 0], np.abs(d[:, 2:])
    n = int(round(SUSTAIN / (t[1] - t[0])))
    low = sliding_window_view(r, n + 1, axis=0).min(axis=2)  # the least |ρ| over each window
    ok = (d[n:, 1] == 0) & (t[n:] - t[0] >= SETTLE + SUSTAIN)  # supervisor running, filters settled
    return np.where(ok[:, None], low, 0.0).max(axis=0)
for group in ("normal", "hypertonia", "spastic"):
    runs = sorted(glob.glob("%s/%s/*" % (sys.argv[1], group)))
    peaks = np.array([sustained(d + "/log.csv") for d in runs])
    print("%s (%d runs): largest |rho| held for %.2f s, N·m" % (group, len(runs), SUSTAIN))
    for j in range(7):
        k = int(peaks[:, j].argmax())
        print("  joint %d: %5.2f  (%s)" % (j + 1, peaks[k, j], runs[k].split("/")[-1]))
PY
