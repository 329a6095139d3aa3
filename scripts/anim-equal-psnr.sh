#!/usr/bin/env bash
# An animation's lass renders on Sunflow's own front, frame by frame and for the whole run: Sunflow's
# rule swept over -contrast (CONTRASTS) over all frames, and each lass variant (VARIANTS, one
# "label|launcher|flags" a line) over the same frames, alternated REPEATS times in fresh processes,
# medians of each frame's wall time (learning included). Per frame, the rule's samples and time are
# interpolated at lass's PSNR (log-linear between the two swept contrasts that bracket it, as
# scripts/equal-psnr.sh). For the whole run: the sum of those per-frame figures ("equal per-frame
# PSNR"), and the rule at the one -contrast that brings every frame to TARGET dB (interpolated on
# the sweep's worst frame, log-linear), what a Sunflow user has to pick for a whole animation.
# PSNR against Sunflow's aa 2 2 of each frame, rendered once.
# Usage: SCENE=turntable.java SIZE=400x225 FRAMES="1 8" TARGET=45 \
#        VARIANTS=$'quality|./lass|--quality 45\nlearn|./lass|--learn' scripts/anim-equal-psnr.sh [REPEATS]
# RULE_FROM=DIR takes the rule's sweep from an earlier run's WORK=DIR (same repeats) instead of rendering it
# again: its samples and PSNR are exact, its times were measured then.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
# shellcheck source=scripts/front.sh
. scripts/front.sh
repeats=${1:-3}
scene=${SCENE:-turntable.java}
size=${SIZE:-400x225}; w=${size%x*}; h=${size#*x}
read -r first last <<< "${FRAMES:-1 8}"
target=${TARGET:-45}
read -r -a contrasts <<< "${CONTRASTS:-0.2 0.14 0.1 0.07 0.05 0.035 0.025}"
variants=${VARIANTS:-$'quality|./lass|--quality 45\nlearn|./lass|--learn'}
command -v jq > /dev/null || { echo "anim-equal-psnr.sh needs jq (apt-get install jq)" >&2; exit 2; }
refs=out/anim-psnr/ref
mkdir -p "$refs"
ref="$refs/${scene%.*}.${w}x$h.#.png"
work=${WORK:-$(mktemp -d)}
mkdir -p "$work"
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
for ((f = first; f <= last; f++)); do
  [ -f "$refs/${scene%.*}.${w}x$h.$(printf %04d "$f").png" ] || {
    ./lass render "scenes/$scene" -anim "$first" "$last" -resolution "$w" "$h" -aa 2 2 -sampler bucket -o "$ref" \
      > /dev/null 2>&1; break; }
done
# One line a frame: frame, PSNR, samples per pixel, wall seconds, full-depth patch samples per pixel.
frames() {
  jq -r '[.frame.frame, (.reference.error.psnr // 200), .samples.primarySamplesPerPixel, .wallTimeNanos / 1e9,
    ((.lass.learning.patches.samplesPerPixel // 0) * (.lass.learning.patches.imageShare // 0))] | @tsv' "$1"
}
mapfile -t labels < <(variant_labels "$variants")
for ((i = 0; i < repeats; i++)); do
  for c in "${contrasts[@]}"; do
    if [ -n "${RULE_FROM:-}" ]; then
      cp "$RULE_FROM/rule.$c.$i" "$work/rule.$c.$i"
      continue
    fi
    ./lass render "scenes/$scene" -anim "$first" "$last" -resolution "$w" "$h" -aa 0 2 -sampler bucket -contrast "$c" \
      --reference "$ref" --json 2> /dev/null > "$work/rule.$c.json"
    frames "$work/rule.$c.json" > "$work/rule.$c.$i"
  done
  while IFS='|' read -r label bin flags; do
    [ -n "$label" ] || continue
    read -r -a f <<< "$flags"
    "$bin" render "scenes/$scene" -anim "$first" "$last" -resolution "$w" "$h" -aa 0 2 "${f[@]}" --reference "$ref" \
      --json 2> "$work/$label.err" > "$work/$label.json"
    frames "$work/$label.json" > "$work/$label.$i"
  done <<< "$variants"
done
# Medians of the time per frame over the repeats (PSNR and samples are the same every time).
medians() {
  local name=$1
  for ((f = first; f <= last; f++)); do
    t=$(for ((i = 0; i < repeats; i++)); do awk -v f="$f" '$1 == f {print $4}' "$work/$name.$i"; done | median)
    awk -v f="$f" -v t="$t" 'BEGIN {OFS = "\t"} $1 == f {print $1, $2, $3, t, $5}' "$work/$name.0"
  done
}
: > "$work/front"
for c in "${contrasts[@]}"; do
  medians "rule.$c" | awk -v c="$c" 'BEGIN {OFS = "\t"} {print c, $0}' >> "$work/front"
done
echo "# ${scene%.*} -anim $first $last at ${w}x$h on Sunflow's rule's front"
echo
echo "Written by \`scripts/anim-equal-psnr.sh $repeats\` on $(date -u +%Y-%m-%d), $(nproc) cores, aa 0 2; the rule at"
echo "-contrast ${contrasts[*]}; every run alternated in fresh processes, medians of each frame's wall time; the"
echo "rule's samples and time interpolated (log-linear in PSNR) at each frame's PSNR. Full-depth patches: the samples"
echo "per image pixel the frame's full-depth patches traced."
echo
echo "The rule's sweep, the whole run (worst frame's PSNR, samples per pixel and seconds summed over the frames):"
echo
echo "| contrast | worst frame | best frame | spp (sum of frames) | seconds (sum) |"
echo "|---|---|---|---|---|"
awk -F'\t' '{ c = $1; if (!(c in lo) || $3 < lo[c]) lo[c] = $3; if (!(c in hi) || $3 > hi[c]) hi[c] = $3;
  s[c] += $4; t[c] += $5; if (!(c in seen)) { seen[c] = 1; order[++n] = c } }
  END { for (k = 1; k <= n; k++) { c = order[k]; printf "| %s | %.2f dB | %.2f dB | %.3f | %.2f |\n", c, lo[c], hi[c], s[c], t[c] } }' \
  "$work/front"
# The rule at the contrast whose worst frame meets the target: log-linear in the worst PSNR between swept contrasts.
at_target=$(awk -F'\t' -v p="$target" '{ c = $1; if (!(c in lo) || $3 < lo[c]) lo[c] = $3; s[c] += $4; t[c] += $5;
  if (!(c in seen)) { seen[c] = 1; order[++n] = c } }
  END { for (k = 1; k < n; k++) { a = order[k]; b = order[k + 1];
      if (lo[a] <= p && p <= lo[b]) { f = lo[b] > lo[a] ? (p - lo[a]) / (lo[b] - lo[a]) : 0;
        printf "%.4f %.4f %s-%s\n", exp(log(s[a]) + f * (log(s[b]) - log(s[a]))), exp(log(t[a]) + f * (log(t[b]) - log(t[a]))), a, b; exit } }
    print "none" }' "$work/front")
echo
if [ "$at_target" = none ]; then
  echo "No two swept contrasts bracket a worst frame of $target dB."
else
  read -r target_spp target_time target_bracket <<< "$at_target"
  printf "The rule with every frame at %s dB (worst frame interpolated between -contrast %s): %.3f spp summed, %.2f s.\n" \
    "$target" "$target_bracket" "$target_spp" "$target_time"
fi
for label in "${labels[@]}"; do
  echo
  echo "## $label: $(grep "^$label|" <<< "$variants" | cut -d'|' -f2-)"
  echo
  echo "| frame | PSNR | spp | full-depth patches, spp | seconds | rule at that PSNR: spp, s (bracket) | samples ratio | time ratio |"
  echo "|---|---|---|---|---|---|---|---|"
  medians "$label" > "$work/$label.median"
  while IFS=$'\t' read -r f p s t fd; do
    at=$(awk -F'\t' -v f="$f" -v p="$p" '$2 == f' "$work/front" | sort -t$'\t' -k3 -g | awk -F'\t' -v p="$p" '
      { ps[NR] = $3; ss[NR] = $4; ts[NR] = $5; cs[NR] = $1 }
      END { for (i = 1; i < NR; i++) if (ps[i] <= p && p <= ps[i + 1]) {
          q = ps[i + 1] > ps[i] ? (p - ps[i]) / (ps[i + 1] - ps[i]) : 0
          printf "%.4f %.4f %s-%s\n", exp(log(ss[i]) + q * (log(ss[i + 1]) - log(ss[i]))),
            exp(log(ts[i]) + q * (log(ts[i + 1]) - log(ts[i]))), cs[i], cs[i + 1]; exit }
        print "none" }')
    if [ "$at" = none ]; then
      printf "| %s | %.2f dB | %.3f | %.3f | %.2f | outside the sweep | | |\n" "$f" "$p" "$s" "$fd" "$t"
      echo "$f none" >> "$work/$label.rule"
    else
      read -r rs rt bracket <<< "$at"
      printf "| %s | %.2f dB | %.3f | %.3f | %.2f | %.3f, %.2f (%s) | %.3fx | %.3fx |\n" "$f" "$p" "$s" "$fd" "$t" "$rs" "$rt" \
        "$bracket" "$(echo "$s / $rs" | bc -l)" "$(echo "$t / $rt" | bc -l)"
      echo "$f $rs $rt" >> "$work/$label.rule"
    fi
  done < "$work/$label.median"
  awk -F'\t' -v p="$target" '{ s += $3; t += $4; fd += $5; if (n++ == 0 || $2 < lo) lo = $2; if ($2 > hi) hi = $2;
      d = $2 - p; if (d < 0) d = -d; if (d > off) off = d }
    END { printf "\nWhole run: %.3f spp summed (%.3f of them full-depth patches), %.2f s; frames %.2f to %.2f dB, at most %.2f dB from %s.\n",
      s, fd, t, lo, hi, off, p }' "$work/$label.median"
  awk '$2 == "none" { bad = 1 } $2 != "none" { s += $2; t += $3 } END { if (bad) print "Some frame is outside the sweep: no sum at equal per-frame PSNR.";
      else printf "The rule at each frame'"'"'s PSNR: %.3f spp summed, %.2f s.\n", s, t }' "$work/$label.rule" > "$work/$label.sum"
  cat "$work/$label.sum"
  read -r ls lt <<< "$(awk -F'\t' '{ s += $3; t += $4 } END { print s, t }' "$work/$label.median")"
  if ! grep -q "outside" "$work/$label.sum"; then
    read -r rs rt <<< "$(awk '{ s += $2; t += $3 } END { print s, t }' "$work/$label.rule")"
    printf "Ratios at equal per-frame PSNR: samples %.3fx, time %.3fx.\n" "$(echo "$ls / $rs" | bc -l)" "$(echo "$lt / $rt" | bc -l)"
  fi
  if [ "$at_target" != none ]; then
    printf "Ratios to the rule with every frame at %s dB: samples %.3fx, time %.3fx.\n" "$target" \
      "$(echo "$ls / $target_spp" | bc -l)" "$(echo "$lt / $target_time" | bc -l)"
  fi
done
