#!/usr/bin/env bash
# Rebuilds models/general-context-reptree-t0.05.model (and its .json report): one model trained
# on full-depth ARFFs of every shipped scene, with the settings render --learn uses
# (training.RenderDefaults, with render.JobValues for the label and level scale: context features,
# label mean, class target, T 0.05, level scale 2, REPTree, balance weight). Each scene renders
# small (320x180, or its own size when smaller) at aa 0 2; its ARFF stays in $WORK (default
# out/general), not in git.
#
#   scripts/general-model.sh            # ARFFs kept in $WORK are reused when their scene is unchanged
#   FRESH=1 scripts/general-model.sh    # render every ARFF again
#   scripts/general-model.sh --report   # flags after it go to lass train
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
LASS="${LASS:-./lass}"
WORK="${WORK:-out/general}"
MODEL="${MODEL:-models/general-context-reptree-t0.05.model}"
mkdir -p "$WORK"

# scene and size. Left out: gumbo_part.sc and include_part.sc (include files), gumbo_view_*.sc,
# include_*.sc and turntable.java (gumbo_teapot's set again, or test scenes), scenes/hard/.
SCENES=(
    "scenes/edges.sc"
    "scenes/glass.sc"
    "scenes/textured_plane.sc"
    "scenes/spheres.java"
    "scenes/gumbo_teapot.sc 320 180"
    "scenes/interior.sc 320 180"
    "scenes/still_life.sc 320 180"
)

# The labels and learner of render --learn (training.RenderDefaults), for every scene's ARFF.
RENDER_FLAGS=(-aa 0 2 -v 0 --features context --threshold 0.05 --label mean --level-scale 2
    --classifier reptree --balance weight --max-instances 20000 --folds 2)
TRAIN_FLAGS=(--classifier reptree --balance weight)

arffs=()
for entry in "${SCENES[@]}"; do
    read -r scene width height <<<"$entry"
    name=$(basename "${scene%.*}")
    arff="$WORK/$name.arff.gz"
    size=()
    if [ -n "${width:-}" ]; then size=(-resolution "$width" "$height"); fi
    stamp="$WORK/$name.sha256"
    # The scene with everything it may include or read (the set's _part files, textures).
    hash=$(cat "$scene" scenes/*_part.sc scenes/textures/* 2>/dev/null | sha256sum | cut -d' ' -f1)
    if [ -n "${FRESH:-}" ] || [ ! -f "$arff" ] || [ "$(cat "$stamp" 2>/dev/null)" != "$hash" ]; then
        echo "general-model: $scene at ${width:-its own size}${height:+x$height}" >&2
        # The per-scene model is a by-product (the ARFF is what counts): kept small and quick.
        "$LASS" render "$scene" "${size[@]}" "${RENDER_FLAGS[@]}" --train "$WORK/$name.model" --arff "$arff" \
            >"$WORK/$name.log" 2>&1 || { cat "$WORK/$name.log" >&2; exit 1; }
        echo "$hash" >"$stamp"
    fi
    arffs+=("$arff")
done

"$LASS" train "${arffs[@]}" -o "$MODEL" "${TRAIN_FLAGS[@]}" "$@"
