#!/usr/bin/env bash
# Runs the speed-against-error bench on the four bench scenes and a field scene with depth of field
# and 4 rays per sample (scenes/field/dof_samples.sc), one after the other (so their wall
# times are not disturbed by each other), and copies each report into docs/results/<scene>/.
# Run from the lass folder on a quiet machine; takes about an hour on 2 cores.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
BENCH_FLAGS=(--repeats 3)
# What each bench report folder holds that is copied into docs/results/<scene>/.
PUBLISHED=(README.md results.csv speed-vs-error.png heatmaps)
bench() {
    local scene="$1" w="$2" h="$3"
    local name="${scene%.*}"
    ./lass bench "scenes/$scene" -resolution "$w" "$h" "${BENCH_FLAGS[@]}" --out "out/bench/$name"
    publish "$name"
}
publish() {
    local name="$1" files=() file
    for file in "${PUBLISHED[@]}"; do files+=("out/bench/$name/$file"); done
    mkdir -p "docs/results/$name"
    rm -rf "docs/results/$name/heatmaps"
    cp -r "${files[@]}" "docs/results/$name/"
}
if [ "${1:-}" = "--publish" ]; then
    shift
    for name in "$@"; do publish "$name"; done
    exit 0
fi
bench still_life.sc 320 180
bench interior.sc 640 360
bench gumbo_teapot.sc 800 450
bench flat_room.sc 640 360
bench field/dof_samples.sc 320 180
