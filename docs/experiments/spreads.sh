#!/usr/bin/env bash
# The spreads over seeds 1–8 that the regression tests hold their figures to (mean ± SD, printed
# per figure): seed 000's elbow errors (tests/apps/seed000_regression_test.cpp), seed 001's
# reaching figures on the rendered camera (tests/apps/seed001_regression_test.cpp), the recursive
# estimator's ratios on s2 with the ideal camera and the pose task's orientation error
# (tests/sim/cartesian_session_test.cpp). Re-run it when the loop or the plant changes on purpose.
# Usage, from the repository root, after a release build (about 3 minutes on two cores):
#   PYTHON=/usr/bin/python3 bash docs/experiments/spreads.sh OUT_DIR [--config SESSION_FILE]
# OUT_DIR must not exist. numpy is not needed; python3 is (analysis only).
set -euo pipefail
out=${1:?usage: spreads.sh OUT_DIR [--config SESSION_FILE]}
shift
[ -e "$out" ] && { echo "spreads.sh: $out exists" >&2; exit 2; }
exo=build/release/apps/exoservo
mkdir -p "$out"
for n in 1 2 3 4 5 6 7 8; do
  echo "seed $n" >&2
  $exo compare --exercises elbow-flexion-slow,elbow-forearm --controllers smc,ctc,pid --subjects s1 --seed "$n" \
    --quiet --out "$out/seed000-$n" "$@" >/dev/null
  $exo compare --exercises reaching --controllers adaptive-tde,adaptive-tde-norec --subjects s1 --seed "$n" \
    --quiet --out "$out/seed001-$n" "$@" >/dev/null
  $exo compare --exercises reaching --controllers adaptive-tde,adaptive-tde-norec --subjects s2 --camera ideal \
    --seed "$n" --quiet --out "$out/recursive-$n" "$@" >/dev/null
  $exo sim --exercise reach-to-shelf --subject s1 --camera ideal --seed "$n" --quiet --out "$out/shelf-$n" "$@" >/dev/null
done
"${PYTHON:-python3}" - "$out" <<'PY'
import json, statistics, sys
out = sys.argv[1]
seeds = range(1, 9)
def runs(kind, n):
    return {r["exercise"] + "/" + r["controller"]: r for r in json.load(open(f"{out}/{kind}-{n}/comparison.json"))["runs"]}
def show(name, values):
    print(f"{name:58s} {statistics.mean(values):8.4f} ± {statistics.stdev(values):.4f}  "
          f"[{min(values):.4f}, {max(values):.4f}]")
for key in ["elbow-flexion-slow/smc", "elbow-flexion-slow/ctc", "elbow-flexion-slow/pid",
            "elbow-forearm/smc", "elbow-forearm/ctc", "elbow-forearm/pid"]:
    r = [runs("seed000", n)[key] for n in seeds]
    show(key + " measured max deg", [x["worst_moving_measured_max_abs_error_deg"] for x in r])
    show(key + " true max deg", [x["worst_moving_max_abs_error_deg"] for x in r])
    print(f"{'':58s} worst joint {sorted({x['worst_moving_joint'] for x in r})}, "
          f"measured {sorted({x['worst_moving_measured_joint'] for x in r})}, "
          f"stopped {sum(x['stopped'] for x in r)}")
e = {k: [runs("seed000", n)[k]["worst_moving_measured_max_abs_error_deg"] for n in seeds] for k in runs("seed000", 1)}
for a, b in [("elbow-flexion-slow/ctc", "elbow-flexion-slow/smc"), ("elbow-flexion-slow/smc", "elbow-flexion-slow/pid"),
             ("elbow-forearm/pid", "elbow-forearm/ctc"), ("elbow-forearm/ctc", "elbow-forearm/smc")]:
    print(f"{a} < {b}: on {sum(x < y for x, y in zip(e[a], e[b]))} of 8 draws (measured)")
for kind in ["seed001", "recursive"]:
    tde = [runs(kind, n)["reaching/adaptive-tde"] for n in seeds]
    norec = [runs(kind, n)["reaching/adaptive-tde-norec"] for n in seeds]
    print(f"{kind}: stopped {sum(x['stopped'] for x in tde + norec)}")
    show(kind + " adaptive-tde mm", [1e3 * x["cartesian_tracking_rms_error_m"] for x in tde])
    show(kind + " adaptive-tde-norec mm", [1e3 * x["cartesian_tracking_rms_error_m"] for x in norec])
    show(kind + " adaptive-tde base-frame mm", [1e3 * x["base_frame_tracking_rms_error_m"] for x in tde])
    show(kind + " adaptive-tde τ above 10 Hz N·m", [x["torque_high_frequency_rms_nm"] for x in tde])
    show(kind + " adaptive-tde chattering N·m/tick", [x["chattering"] for x in tde])
    show(kind + " norec / adaptive-tde, error",
         [b["cartesian_tracking_rms_error_m"] / a["cartesian_tracking_rms_error_m"] for a, b in zip(tde, norec)])
    show(kind + " adaptive-tde / norec, error (all phases)",
         [a["cartesian_rms_error_m"] / b["cartesian_rms_error_m"] for a, b in zip(tde, norec)])
    show(kind + " adaptive-tde / norec, τ above 10 Hz",
         [a["torque_high_frequency_rms_nm"] / b["torque_high_frequency_rms_nm"] for a, b in zip(tde, norec)])
    show(kind + " adaptive-tde / norec, chattering", [a["chattering"] / b["chattering"] for a, b in zip(tde, norec)])
shelf = [json.load(open(f"{out}/shelf-{n}/metrics.json"))["cartesian"] for n in seeds]
show("reach-to-shelf orientation RMS deg (calibration error 1.5°)", [x["rms_orientation_error_deg"] for x in shelf])
PY
