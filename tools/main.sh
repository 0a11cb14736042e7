#!/usr/bin/env bash
# The main job: build (release, exact arithmetic) and compute the contact space
# of the embedded default task (examples/block_corner.yaml) at a few
# orientations, with pictures, into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)"
mkdir -p out
for phi in -30 -15 0 15 30; do
  build/release/apps/fineplan slice default "$phi" --json "out/slice_${phi}.json" --svg "out/slice_${phi}.svg"
done
build/release/apps/fineplan classify default 50 25 0
echo "fineplan: slices and pictures in out/ (open out/slice_0.svg)"
