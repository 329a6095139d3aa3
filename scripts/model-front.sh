#!/usr/bin/env bash
# How good is the model `render --learn` trains, apart from the cutoff its match picks? Renders the
# scene with --learn (extra flags after the size) and saves its model, then renders that model alone
# (--adaptive, every pixel adaptive) at each cutoff of CUTS, and Sunflow's contrast 0.1; prints each
# render's samples per pixel and PSNR against the full-depth reference, and the model's samples at
# the rule's PSNR, interpolated between the two cutoffs that bracket it (samples and PSNR are exact,
# so one render each). The reference is learn-vs-contrast.sh's (rendered here when missing).
# Usage: scripts/model-front.sh SCENE W H [--learn flags...]   e.g. scripts/model-front.sh gumbo_teapot 800 450 --classifier rf
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
[ $# -ge 3 ] || { echo "usage: scripts/model-front.sh SCENE W H [--learn flags...]" >&2; exit 2; }
command -v jq > /dev/null || { echo "model-front.sh needs jq (apt-get install jq)" >&2; exit 2; }
name=$1 w=$2 h=$3; shift 3
read -r -a cuts <<< "${CUTS:-0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8}"
refs=out/learn-vs-contrast/ref
ref=$refs/$name.${w}x$h.png
mkdir -p "$refs"
[ -f "$ref" ] || ./lass render "scenes/$name.sc" -resolution "$w" "$h" -aa 2 2 -sampler bucket -o "$ref" > /dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
figures() { jq -r '"\(.samples.primarySamplesPerPixel) \(.reference.error.psnr)"'; }

rule=$(./lass render "scenes/$name.sc" -resolution "$w" "$h" -aa 0 2 -sampler bucket -contrast 0.1 --reference "$ref" \
  --json | figures)
learn=$(./lass render "scenes/$name.sc" -resolution "$w" "$h" -aa 0 2 --learn "$@" --save-model "$work/m.model" \
  --reference "$ref" --json)
echo "# $name ${w}x$h, --learn $*"
echo "contrast 0.1: $rule (samples per pixel, PSNR)"
echo "--learn: $(figures <<< "$learn"), $(jq -r '.lass.learning.outcome' <<< "$learn")"
[ -f "$work/m.model" ] || { echo "no model saved (the learning stopped before training)"; exit 0; }
: > "$work/front.txt"
for c in "${cuts[@]}"; do
  f=$(./lass render "scenes/$name.sc" -resolution "$w" "$h" -aa 0 2 --adaptive "$work/m.model" --cutoff "$c" \
    --reference "$ref" --json | figures)
  echo "cutoff $c: $f"
  echo "$f" >> "$work/front.txt"
done
read -r rs rp <<< "$rule"
# The front's samples at the rule's PSNR: linear between the two points that bracket it.
awk -v rs="$rs" -v rp="$rp" '
  { s[NR] = $1; p[NR] = $2 }
  END {
    for (i = 1; i < NR; i++) {
      if ((p[i] - rp) * (p[i + 1] - rp) <= 0 && p[i] != p[i + 1]) {
        at = s[i] + (rp - p[i]) / (p[i + 1] - p[i]) * (s[i + 1] - s[i])
        printf "at the rule'\''s %.2f dB: %.3f samples per pixel, %.3fx the rule'\''s\n", rp, at, at / rs
        exit
      }
    }
    printf "the cutoffs do not bracket the rule'\''s %.2f dB\n", rp
  }' "$work/front.txt"
