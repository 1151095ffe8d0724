#!/usr/bin/env bash
# adaptive-jacobian's gains K_p (N/m) and K_s (N·m·s/rad) swept around the shipped ones on
# reaching, subjects s1, s2, s3, rendered camera (docs/results.md, Seed 001): each pair's
# tracking-phase error, camera and base frame, its torque above 10 Hz, and whether the supervisor
# stopped any subject. Usage, from the repository root (about 3 minutes on two cores):
#   bash docs/experiments/adaptive_jacobian_sweep.sh OUT_DIR [--config SESSION_FILE] [--seed N]
# OUT_DIR must not exist. Plain Python 3 for the table.
set -euo pipefail
out=${1:?usage: adaptive_jacobian_sweep.sh OUT_DIR [--config SESSION_FILE] [--seed N]}
shift
[ -e "$out" ] && { echo "adaptive_jacobian_sweep.sh: $out exists" >&2; exit 2; }
mkdir -p "$out/controllers"
shipped=config/controllers/adaptive-jacobian.yaml
files=()
for kp in 1000 2000 3000 4000; do
  for ks in 10 20 30; do
    f="$out/controllers/aj-kp$kp-ks$ks.yaml"
    sed -e "s/^  kp: [0-9.]* /  kp: $kp /" -e "s/^  ks: [0-9.]* /  ks: $ks /" -e "s/^name: .*/name: aj-kp$kp-ks$ks/" \
      "$shipped" > "$f"
    grep -q "^  kp: $kp " "$f" && grep -q "^  ks: $ks " "$f" || { echo "adaptive_jacobian_sweep.sh: $f not written" >&2; exit 1; }
    files+=("$f")
  done
done
list=$(IFS=,; echo "${files[*]}")
build/release/apps/exoservo compare --exercises reaching --controllers "$list" --subjects s1,s2,s3 --quiet \
  --out "$out/runs" "$@" >/dev/null
"${PYTHON:-python3}" - "$out/runs/comparison.json" <<'PY'
import json, sys
runs = json.load(open(sys.argv[1]))["runs"]
by = {}
for r in runs:
    by.setdefault(r["controller"], []).append(r)
print("| K_p N/m | K_s N·m·s/rad | error mm (s1/s2/s3) | base frame mm | τ > 10 Hz N·m | stopped |")
print("|---:|---:|---|---|---|---|")
for name, rs in by.items():
    kp, ks = name.split("-")[1][2:], name.split("-")[2][2:]
    rs.sort(key=lambda r: r["subject"])
    f = lambda key, scale=1.0: "/".join("%.2f" % (r[key] * scale) for r in rs)
    print("| %s | %s | %s | %s | %s | %s |" % (kp, ks, f("cartesian_tracking_rms_error_m", 1e3),
          f("base_frame_tracking_rms_error_m", 1e3), f("torque_high_frequency_rms_nm"),
          ",".join(r["subject"] for r in rs if r["stopped"]) or "none"))
PY
