#!/usr/bin/env bash
# Measures the field scenes (scenes/field/) at 320x180 on one render thread: a full-depth render
# (--policy full, the reference), then Sunflow's own sampler and contrast rule (-sampler bucket)
# at -contrast 0.1 and 0.05 against it, and a check that Sunflow's sampler renders each scene
# without a warning (-v 2). Prints the table of scenes/field/README.md; images and JSON summaries
# go to out/field/. Usage: scripts/field-measure.sh [SCENE.sc ...] (default: every field scene).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
OUT=out/field
mkdir -p "$OUT"
RES=(-resolution 320 180 -threads 1)
if [ $# -gt 0 ]; then scenes=("$@"); else scenes=(scenes/field/*.sc); fi
for scene in "${scenes[@]}"; do
    name="$(basename "${scene%.sc}")"
    ./lass render "$scene" "${RES[@]}" --policy full -o "$OUT/$name-full.png" --json \
        > "$OUT/$name-full.json" 2> "$OUT/$name-full.log"
    for c in 0.1 0.05; do
        ./lass render "$scene" "${RES[@]}" -sampler bucket -contrast "$c" -v 2 \
            --reference "$OUT/$name-full.png" -o "$OUT/$name-bucket-$c.png" --json \
            > "$OUT/$name-bucket-$c.json" 2> "$OUT/$name-bucket-$c.log"
    done
done
python3 - "$OUT" "${scenes[@]}" <<'PY'
import json, pathlib, sys
out = pathlib.Path(sys.argv[1])
print("| scene | full: spp, s | rule 0.1: spp, s, PSNR | rule 0.05: spp, s, PSNR | warnings (-sampler bucket -v 2) |")
print("|---|---|---|---|---|")
for scene in sys.argv[2:]:
    name = pathlib.Path(scene).stem
    def load(kind):
        return json.loads((out / f"{name}-{kind}.json").read_text())
    def cell(j, ref=True):
        s = f"{j['samples']['primarySamplesPerPixel']:.2f}, {j['wallTimeNanos'] / 1e9:.1f}"
        if ref:
            psnr = j["reference"]["error"]["psnr"]
            s += ", " + ("identical" if psnr is None or psnr == float("inf") else f"{psnr:.2f} dB")
        return s
    warnings = sum(1 for kind in ("bucket-0.1", "bucket-0.05")
                   for line in (out / f"{name}-{kind}.log").read_text().splitlines() if "WARN" in line.upper())
    print(f"| `{name}` | {cell(load('full'), False)} | {cell(load('bucket-0.1'))} | {cell(load('bucket-0.05'))} | {warnings} |")
PY
