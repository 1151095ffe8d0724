#!/usr/bin/env bash
# Where the encoder-plausibility thresholds come from (docs/safety.md, SupervisorLimits::
# stall_reference): how far a joint's reference moves while its encoder reading stays the same,
# in normal sessions, with the check itself switched off (90°). Every shipped joint exercise under
# pid, ctc and smc, subjects s1 and s1-spastic, and the calibration plan of the 2 % session.
# Prints the largest lag per joint. log.csv keeps every 4th tick: the figures may miss up to 2 ms
# of reference motion (< 0.05° at these speeds).
set -euo pipefail
exo=${EXO:-build/release/apps/exoservo}
out=${1:-runs/stall-lag}
mkdir -p "$out"
sed "s/^supervisor:/supervisor:\n  stall_reference_deg: [90, 90, 90, 90, 90, 90, 90]/" config/sim/default.yaml > "$out/session.yaml"
sed "s/^supervisor:/supervisor:\n  stall_reference_deg: [90, 90, 90, 90, 90, 90, 90]/" \
    docs/experiments/session-camera-scale-2pct.yaml > "$out/plan-session.yaml"
for e in elbow-flexion-fast elbow-flexion-slow elbow-forearm forearm-pronation-supination shoulder-horizontal-flexion \
         shoulder-rotation shoulder-vertical-flexion wrist-deviation wrist-flexion-extension; do
  for c in pid ctc smc; do
    for s in s1 s1-spastic; do
      "$exo" sim --quiet --config "$out/session.yaml" --exercise "$e" --controller "$c" --subject "$s" \
          --out "$out/r_${e}_${c}_$s" > /dev/null
    done
  done
done
"$exo" calibrate plan --config "$out/plan-session.yaml" --out "$out/plan.yaml" > /dev/null
"$exo" sim --quiet --config "$out/plan-session.yaml" --exercise "$out/plan.yaml" --controller ctc --camera ideal \
    --out "$out/r_plan" > /dev/null
python3 - "$out" <<'PY'
import csv, glob, math, sys
worst = [(0.0, "")] * 7
for d in sorted(glob.glob(sys.argv[1] + "/r_*")):
    rows = list(csv.DictReader(open(d + "/log.csv")))
    for j in range(7):
        last, ref0, lag = None, 0.0, 0.0
        for r in rows:
            if r["phase"] != "2" or r["safety"] != "0":  # exercising, supervisor running
                last = None
                continue
            q, ref = r["q%d_rad" % (j + 1)], float(r["q_ref%d_rad" % (j + 1)])
            if q != last:
                last, ref0 = q, ref
            else:
                lag = max(lag, abs(ref - ref0))
        if lag > worst[j][0]:
            worst[j] = (lag, d.split("/")[-1])
for j, (lag, run) in enumerate(worst):
    print("joint %d: %.2f deg  (%s)" % (j + 1, math.degrees(lag), run))
PY
