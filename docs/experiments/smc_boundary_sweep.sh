#!/usr/bin/env bash
# SMC's boundary layer Φ swept as Φ = K/r for r = 25 … 1600 on the two elbow exercises, subject s1,
# beside CTC (docs/results.md, "SMC's boundary layer"). Usage, from the repository root:
#   bash docs/experiments/smc_boundary_sweep.sh OUT_DIR [--config SESSION_FILE]
# OUT_DIR must not exist; the controller files are written into it, the runs below it (compare).
set -euo pipefail
out=${1:?usage: smc_boundary_sweep.sh OUT_DIR [--config SESSION_FILE]}
shift
[ -e "$out" ] && { echo "smc_boundary_sweep.sh: $out exists" >&2; exit 2; }
mkdir -p "$out/controllers"
k="350, 300, 330, 550, 2200, 3000, 3700"   # config/controllers/smc.yaml
files=ctc
for r in 25 50 100 200 400 800 1600; do
  phi=$(awk -v r="$r" -v k="$k" 'BEGIN { n = split(k, a, ", "); s = ""; for (i = 1; i <= n; i++) s = s (i > 1 ? ", " : "") a[i] / r; print s }')
  cat > "$out/controllers/smc-r$r.yaml" <<YAML
controller: smc
description: sliding mode, seed 000 gains, boundary layer K/$r
gains:
  lambda: [15, 15, 15, 15, 15, 10, 10]
  k: [$k]
  phi: [$phi]
YAML
  files="$files,$out/controllers/smc-r$r.yaml"
done
build/release/apps/exoservo compare --exercises elbow-flexion-slow,elbow-flexion-fast --controllers "$files" \
  --subjects s1 --out "$out/runs" "$@"
