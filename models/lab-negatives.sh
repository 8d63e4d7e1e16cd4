#!/usr/bin/env bash
# Gathers, as symbolic links in one folder, the indoor photos of ../shared/data's laser-camera
# calibration sets: labs, corridors and workshops with red tools, signs and boards and no fire
# extinguisher. They are background images for `train-detector --negatives`: the campus corridors
# alone ran out of windows the cascade still took for an extinguisher (docs/benchmarks.md).
# No photo is copied into the repo.
#   models/lab-negatives.sh SHARED_DATA_DIR OUT_DIR
set -euo pipefail
data=${1:?usage: models/lab-negatives.sh SHARED_DATA_DIR OUT_DIR}
out=${2:?usage: models/lab-negatives.sh SHARED_DATA_DIR OUT_DIR}
images="$(cd "$data/images" && pwd)"
rm -rf "$out"
mkdir -p "$out"
count=0
for pattern in lasercam-kazmierczak-hokuyo/data/RGB*.png thermal-stereo-checkerboard-vimslab/rgb_13020556_resized/*.png \
               lasercam-acfr-turtlebot-2dlidar/examples/images/*.png lasercam-lcct-3dlaser/sample_data/*.jpg; do
  for image in $images/$pattern; do
    [ -f "$image" ] || { echo "lab-negatives.sh: nothing matches $images/$pattern" >&2; exit 1; }
    ln -s "$image" "$out/$(basename "$(dirname "$image")")_$(basename "$image")"
    count=$((count + 1))
  done
done
echo "$out: $count background images"
