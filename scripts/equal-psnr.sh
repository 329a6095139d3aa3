#!/usr/bin/env bash
# lass's render on Sunflow's own front, at equal PSNR: for each scene, Sunflow's rule swept over
# -contrast (CONTRASTS) and one lass render (LASS_FLAGS, e.g. "--learn" or "--quality 45"), all
# alternated REPEATS times in fresh processes, medians of the render's wall time (learning
# included). The rule's time and samples are interpolated at lass's PSNR, log-linearly between the
# two swept contrasts that bracket it (PSNR is already a logarithm of the error: log-log); a PSNR
# outside the sweep is said, not extrapolated; dominated contrasts (more samples for less PSNR) are left
# out of the bracket, as the bench's Pareto front leaves them out. PSNR against Sunflow's aa 2 2, rendered once.
# Usage: SCENES="still_life:320x180 field/dof_samples:320x180" LASS_FLAGS="--learn" \
#        scripts/equal-psnr.sh [REPEATS] > docs/results/equal-psnr-learn.md
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
# shellcheck source=scripts/front.sh
. scripts/front.sh
repeats=${1:-3}
read -r -a scenes <<< "${SCENES:-still_life:320x180 gumbo_teapot:800x450 field/dof_samples:320x180}"
read -r -a contrasts <<< "${CONTRASTS:-0.4 0.2 0.1 0.05 0.025 0.0125}"
read -r -a lass_flags <<< "${LASS_FLAGS:---learn}"
refs=out/equal-psnr/ref
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
command -v jq > /dev/null || { echo "equal-psnr.sh needs jq (apt-get install jq)" >&2; exit 2; }
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }

echo "# lass (${lass_flags[*]}) at equal PSNR on Sunflow's rule's front"
echo
echo "Written by \`LASS_FLAGS=\"${lass_flags[*]}\" scripts/equal-psnr.sh $repeats\` on $(date -u +%Y-%m-%d), $(nproc) cores, aa 0 2;"
echo "the rule at -contrast ${contrasts[*]}; every render alternated in fresh processes, medians of the wall time;"
echo "the rule's time and samples interpolated (log-linear in PSNR) at lass's PSNR."
echo
echo "| scene | size | lass: time, spp, PSNR | rule at that PSNR: time, spp (bracket) | time ratio | samples ratio | rule's sweep: contrast time spp PSNR |"
echo "|---|---|---|---|---|---|---|"
for entry in "${scenes[@]}"; do
  name=${entry%%:*}; size=${entry#*:}; w=${size%x*}; h=${size#*x}
  ref="$refs/$name.${w}x$h.png"
  mkdir -p "$(dirname "$ref")"
  [ -f "$ref" ] || ./lass render "scenes/$name.sc" -resolution "$w" "$h" -aa 2 2 -sampler bucket -o "$ref" > /dev/null
  for c in "${contrasts[@]}" lass; do : > "$work/t.$c"; done
  for ((i = 0; i < repeats; i++)); do
    for c in "${contrasts[@]}"; do
      ./lass render "scenes/$name.sc" -resolution "$w" "$h" -aa 0 2 -sampler bucket -contrast "$c" --reference "$ref" \
        --json > "$work/r.$c"
      jq '.wallTimeNanos / 1e9' "$work/r.$c" >> "$work/t.$c"
    done
    ./lass render "scenes/$name.sc" -resolution "$w" "$h" -aa 0 2 "${lass_flags[@]}" --reference "$ref" --json \
      > "$work/r.lass"
    jq '.wallTimeNanos / 1e9' "$work/r.lass" >> "$work/t.lass"
  done
  # One line a render: PSNR, median time, samples per pixel (the rule's by contrast, lass's last).
  : > "$work/front"
  sweep=""
  for c in "${contrasts[@]}"; do
    p=$(jq '.reference.error.psnr // 200' "$work/r.$c")
    s=$(jq '.samples.primarySamplesPerPixel' "$work/r.$c")
    t=$(median < "$work/t.$c")
    echo "$p $t $s $c" >> "$work/front"
    sweep+=$(printf "%s %.2f s %.2f %.2f dB; " "$c" "$t" "$s" "$p")
  done
  lp=$(jq '.reference.error.psnr // 200' "$work/r.lass")
  ls=$(jq '.samples.primarySamplesPerPixel' "$work/r.lass")
  lt=$(median < "$work/t.lass")
  at=$(front_at "$work/front" "$lp")
  if [ "$at" = none ]; then
    printf "| %s | %sx%s | %.2f s, %.3f, %.2f dB | outside the sweep | | | %s |\n" "$name" "$w" "$h" "$lt" "$ls" "$lp" "$sweep"
  else
    read -r rt rs bracket <<< "$at"
    printf "| %s | %sx%s | %.2f s, %.3f, %.2f dB | %.2f s, %.3f (%s) | %.3fx | %.3fx | %s |\n" "$name" "$w" "$h" "$lt" "$ls" \
      "$lp" "$rt" "$rs" "$bracket" "$(echo "$lt / $rt" | bc -l)" "$(echo "$ls / $rs" | bc -l)" "$sweep"
  fi
done
