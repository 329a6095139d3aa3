#!/usr/bin/env bash
# Runs the speed-against-error bench on the four bench scenes, one after the other (so their wall
# times are not disturbed by each other), and copies each report into docs/results/<scene>/.
# Run from the lass folder on a quiet machine; takes about an hour on 2 cores.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bench() {
    local scene="$1" w="$2" h="$3"
    local name="${scene%.*}"
    ./lass bench "scenes/$scene" -resolution "$w" "$h" --repeats 3 --out "out/bench/$name"
    publish "$name"
}
publish() {
    local name="$1"
    mkdir -p "docs/results/$name"
    rm -rf "docs/results/$name/heatmaps"
    cp -r "out/bench/$name/README.md" "out/bench/$name/results.csv" "out/bench/$name/speed-vs-error.png" \
        "out/bench/$name/heatmaps" "docs/results/$name/"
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
