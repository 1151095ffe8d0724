#!/usr/bin/env bash
# Records datasets/samples/reach-short again (datasets/samples/README.md), from the repository's
# root. The session and the camera are written here from the shipped files, so the sample always
# differs from `exoservo sim`'s defaults by exactly what the README lists.
set -euo pipefail
exo=${EXO:-build/release/apps/exoservo}
recipe=datasets/samples/recipe
{
  echo "# The sample's simulated Kinect v1 (written by record.sh from config/vision/simulated-kinect.yaml):"
  echo "# no sensor noise and a plain background, so that its PNGs compress to a few kB (noise makes"
  echo "# each 160 kB) and the sample stays under 5 MB. Everything else is the shipped camera's."
  sed '/^#/d; s/^  background_contrast: .*/  background_contrast: 0/; s/^  noise_std: .*/  noise_std: 0.0/' \
      config/vision/simulated-kinect.yaml
} > "$recipe/sample-camera.yaml"
{
  echo "# The sample's session (written by record.sh from config/sim/default.yaml): the settle times"
  echo "# shortened (loop.settle_s 0.1, cartesian.settle_s 0.3) and the camera of sample-camera.yaml."
  sed '1,3d; s/^  settle_s: 1.0 .*/  settle_s: 0.1          # simulated after the reference ends (default 1.0)/;
       s|^  simulated: simulated-kinect .*|  simulated: datasets/samples/recipe/sample-camera.yaml  # default: simulated-kinect|;
       /^cartesian:/,$ s/^  settle_s: 1.0/  settle_s: 0.3/' config/sim/default.yaml
} > "$recipe/session.yaml"
for k in 'settle_s: 0.1 ' 'settle_s: 0.3' 'sample-camera.yaml'; do
  grep -q -- "$k" "$recipe/session.yaml" || { echo "record.sh: '$k' not set in $recipe/session.yaml" >&2; exit 1; }
done
rm -rf datasets/samples/reach-short
"$exo" sim --config "$recipe/session.yaml" --exercise "$recipe/reach-short.yaml" --out "$(mktemp -d)" \
    --record datasets/samples/reach-short
du -sh datasets/samples/reach-short
