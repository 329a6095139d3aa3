#!/usr/bin/env bash
# The user's question: is `render --learn` (its patches, probe, training and match included) faster
# than Sunflow's contrast 0.1 at its quality? Each scene and size, and the turntable animation, the
# two renders alternated REPEATS times in fresh processes, as a user runs them; medians of the wall
# time (the render's for single frames, the whole process's for -anim). PSNR against a full-depth
# reference (aa 2 2 with Sunflow's own sampler), rendered once into out/learn-vs-contrast/ref/.
# Usage: scripts/learn-vs-contrast.sh [REPEATS] [ANIM_REPEATS] > docs/results/learn-vs-contrast.md
# SCENES and ANIMS (space-separated NAME:WxH entries) replace the default lists.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
repeats=${1:-3}
anim_repeats=${2:-$repeats}
read -r -a scenes <<< "${SCENES:-still_life:320x180 flat_room:640x360 interior:640x360 interior:1280x720 gumbo_teapot:800x450 gumbo_teapot:1920x1080 field/dof_samples:320x180}"
read -r -a anims <<< "${ANIMS:-turntable:400x225 turntable:800x450}"
refs=out/learn-vs-contrast/ref
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$refs"

median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
# Renders print their typed result (--json, one object per frame); fig JSON PATH reads one figure with jq.
command -v jq > /dev/null || { echo "learn-vs-contrast.sh needs jq (apt-get install jq)" >&2; exit 2; }
fig() { jq -r "$2" <<< "$1"; }
now() { date +%s.%N; }

reference() { # NAME W H EXT [ANIM]: the full-depth reference (per frame with -anim)
  local name=$1 w=$2 h=$3 ext=$4 out="$refs/$1.$2x$3"
  mkdir -p "$(dirname "$out")"
  if [ -n "${5:-}" ]; then
    [ -f "$out.0008.png" ] || ./lass render "scenes/$name.$ext" -resolution "$w" "$h" -aa 2 2 -sampler bucket \
      -anim 1 8 -o "$out.#.png" > /dev/null
    echo "$out.#.png"
  else
    [ -f "$out.png" ] || ./lass render "scenes/$name.$ext" -resolution "$w" "$h" -aa 2 2 -sampler bucket \
      -o "$out.png" > /dev/null
    echo "$out.png"
  fi
}

echo "# --learn against Sunflow's contrast 0.1, learning included"
echo
echo "Written by \`scripts/learn-vs-contrast.sh $repeats $anim_repeats\` on $(date -u +%Y-%m-%d), $(nproc) cores, aa 0 2;"
echo "each pair alternated in fresh processes, medians of the wall time; --learn flags: ${LEARN_FLAGS:-(defaults)}."
echo "The split of the last --learn render: its full-depth patches, training and the match, the buckets;"
echo "'probe' is what the probe decided (a patch count, or the rule at once)."
echo
echo "| scene | size | contrast 0.1: time, spp, PSNR | --learn: time, spp, PSNR | time ratio | samples ratio | PSNR diff | --learn split (patches / training+match / buckets) | probe, match |"
echo "|---|---|---|---|---|---|---|---|---|"
read -r -a learn_flags <<< "${LEARN_FLAGS:-}"
for entry in "${scenes[@]}"; do
  name=${entry%%:*}; size=${entry#*:}; w=${size%x*}; h=${size#*x}
  ref=$(reference "$name" "$w" "$h" sc)
  : > "$work/c.txt"; : > "$work/l.txt"
  for ((i = 0; i < repeats; i++)); do
    c=$(./lass render "scenes/$name.sc" -resolution "$w" "$h" -aa 0 2 -sampler bucket -contrast 0.1 --reference "$ref" \
      --json)
    l=$(./lass render "scenes/$name.sc" -resolution "$w" "$h" -aa 0 2 --learn "${learn_flags[@]}" --reference "$ref" \
      --json)
    fig "$c" '.wallTimeNanos / 1e9' >> "$work/c.txt"
    fig "$l" '.wallTimeNanos / 1e9' >> "$work/l.txt"
  done
  ct=$(median < "$work/c.txt"); lt=$(median < "$work/l.txt")
  cs=$(fig "$c" '.samples.primarySamplesPerPixel * 1000 | round / 1000')
  ls=$(fig "$l" '.samples.primarySamplesPerPixel * 1000 | round / 1000')
  # An exact render (no error against the reference) has no finite PSNR: JSON null, shown as inf.
  cp=$(fig "$c" '.reference.error.psnr // "inf" | if . == "inf" then . else . * 100 | round / 100 end')
  lp=$(fig "$l" '.reference.error.psnr // "inf" | if . == "inf" then . else . * 100 | round / 100 end')
  if [ "$cp" = inf ] || [ "$lp" = inf ]; then
    [ "$cp" = "$lp" ] && pd="+0.00 dB (both exact)" || pd="$lp against $cp dB"
  else
    pd=$(printf "%+.2f dB" "$(echo "$lp - $cp" | bc -l)")
  fi
  fd=$(fig "$l" '.lass.learning.patches.seconds // 0 | "\(. * 100 | round / 100) s"')
  tm=$(fig "$l" '.lass.learning.cost.learnSeconds // 0 | "\(. * 100 | round / 100) s"')
  bk=$(fig "$l" '.lass.learning.buckets.seconds // 0 | "\(. * 100 | round / 100) s"')
  probe=$(fig "$l" '.lass.learning | if .outcome == "RULE_BY_PROBE" then "learning would not pay: the rule at once"
    else "\(.patches.count) patches" end')
  match=$(fig "$l" 'if .lass.learning.outcome == "LEARNED" then "model renders" else "rule renders" end')
  printf "| %s | %sx%s | %.2f s, %s, %s dB | %.2f s, %s, %s dB | %.3fx | %.3fx | %s | %s / %s / %s | %s; %s |\n" \
    "$name" "$w" "$h" "$ct" "$cs" "$cp" "$lt" "$ls" "$lp" "$(echo "$lt / $ct" | bc -l)" "$(echo "$ls / $cs" | bc -l)" \
    "$pd" "$fd" "$tm" "$bk" "$probe" "$match"
done

echo
echo "## -anim 1 8 (scenes/turntable.java): whole runs, every frame's PSNR"
echo
echo "| size | contrast 0.1: run time | --learn: run time | time ratio | samples ratio (all frames) | worst frame: PSNR diff | PSNR diff per frame |"
echo "|---|---|---|---|---|---|---|"
for entry in "${anims[@]}"; do
  name=${entry%%:*}; size=${entry#*:}; w=${size%x*}; h=${size#*x}
  ref=$(reference "$name" "$w" "$h" java anim)
  : > "$work/c.txt"; : > "$work/l.txt"
  for ((i = 0; i < anim_repeats; i++)); do
    t0=$(now)
    ./lass render "scenes/$name.java" -resolution "$w" "$h" -aa 0 2 -sampler bucket -contrast 0.1 -anim 1 8 \
      --reference "$ref" --json > "$work/c.out"
    t1=$(now)
    ./lass render "scenes/$name.java" -resolution "$w" "$h" -aa 0 2 --learn "${learn_flags[@]}" -anim 1 8 \
      --reference "$ref" --json > "$work/l.out"
    t2=$(now)
    echo "$t1 - $t0" | bc -l >> "$work/c.txt"
    echo "$t2 - $t1" | bc -l >> "$work/l.txt"
  done
  ct=$(median < "$work/c.txt"); lt=$(median < "$work/l.txt")
  csum=$(jq -s 'map(.samples.primarySamplesPerPixel) | add' "$work/c.out")
  lsum=$(jq -s 'map(.samples.primarySamplesPerPixel) | add' "$work/l.out")
  diffs=$(paste <(jq '.reference.error.psnr' "$work/l.out") <(jq '.reference.error.psnr' "$work/c.out") \
    | awk '{printf "%s%+.2f", (NR > 1 ? ", " : ""), $1 - $2}')
  worst=$(echo "$diffs" | tr ',' '\n' | sort -g | head -1 | tr -d ' ')
  printf "| %sx%s | %.2f s | %.2f s | %.3fx | %.3fx | %s dB | %s |\n" "$w" "$h" "$ct" "$lt" \
    "$(echo "$lt / $ct" | bc -l)" "$(echo "$lsum / $csum" | bc -l)" "$worst" "$diffs"
done
