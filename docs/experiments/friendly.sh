#!/usr/bin/env bash
# The friendlier plant the figures before issue 14's item 7 were measured on: the shipped session
# (config/sim/default.yaml) with the encoder zero offsets, the DH twist errors, the cuff, the
# compliant drives, the joint observer (its figures were measured with the drive's filtered
# difference) and the camera's latency jitter and stamp noise off. Written from the shipped files, so it cannot drift
# from them. Usage: docs/experiments/friendly.sh DIR (from the repository's root), then
# `exoservo sim --config DIR/session-friendly.yaml ...`.
set -euo pipefail
out=${1:?usage: friendly.sh DIR}
mkdir -p "$out"
out=$(cd "$out" && pwd)  # the session file names its camera file by an absolute path
sed 's/^  latency_jitter_s: .*/  latency_jitter_s: 0/; s/^  timestamp_noise_s: .*/  timestamp_noise_s: 0/' \
    config/vision/simulated-kinect.yaml > "$out/simulated-kinect-steady.yaml"
sed "s/^    zero_offset_deg: [0-9.]*/    zero_offset_deg: 0/; s/^  dh_twist_error_deg: [0-9.]*/  dh_twist_error_deg: 0/;
     s/^  observer_bandwidth_hz: [0-9.]*/  observer_bandwidth_hz: 0/;
     /^  cuff:/,/^    enabled:/s/^    enabled: true/    enabled: false/;
     /^  transmission:/,/^    enabled:/s/^    enabled: true /    enabled: false/;
     s|^  simulated: simulated-kinect|  simulated: $out/simulated-kinect-steady.yaml|" \
    config/sim/default.yaml > "$out/session-friendly.yaml"
for k in 'zero_offset_deg: 0 ' 'dh_twist_error_deg: 0 ' 'observer_bandwidth_hz: 0' 'enabled: false' "simulated: $out"; do
  grep -q -- "$k" "$out/session-friendly.yaml" || { echo "friendly.sh: '$k' not set in $out/session-friendly.yaml" >&2; exit 1; }
done
[ "$(grep -c -- '^    enabled: false' "$out/session-friendly.yaml")" -ge 3 ] ||  # the disturbance, the cuff, the drives
  { echo "friendly.sh: the cuff or the drives not switched off in $out/session-friendly.yaml" >&2; exit 1; }
echo "$out/session-friendly.yaml"
