#!/usr/bin/env bash
# Trains the shipped models: J48 and NaiveBayes, extended features, T = 0.1 and 0.02, aa 0 2,
# for every shipped scene, into models/ (each with its JSON report). Run from the lass folder.
# --select keeps what models/README.md describes: J48's pruning chosen by cross-validation (the
# shipped models were trained that way; render --train's default is now the fixed -C 0.25 -M 25).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
FLAGS=(-aa 0 2 -filter gaussian -v 0 --features extended --folds 5 --max-instances 150000 --select)
train() {
    local scene="$1" name="$2" w="$3" h="$4" t c
    for t in 0.1 0.02; do
        for c in j48 nb; do
            ./lass render "scenes/$scene" -resolution "$w" "$h" "${FLAGS[@]}" \
                --train "models/$name-$c-t$t.model" --classifier "$c" --threshold "$t"
        done
    done
}
train gumbo_teapot.sc gumbo_teapot 400 225
train edges.sc edges 160 120
train textured_plane.sc textured_plane 160 120
train glass.sc glass 160 120
train spheres.java spheres 160 120
train still_life.sc still_life 400 225
train flat_room.sc flat_room 400 225
