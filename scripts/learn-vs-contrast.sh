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
read -r -a scenes <<< "${SCENES:-still_life:320x180 flat_room:640x360 interior:640x360 interior:1280x720 gumbo_teapot:800x450 gumbo_teapot:1920x1080}"
read -r -a anims <<< "${ANIMS:-turntable:400x225 turntable:800x450}"
refs=out/learn-vs-contrast/ref
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$refs"

median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
field() { grep "^$1:" | head -1 | sed "s|^$1: *||; s| .*||"; }
now() { date +%s.%N; }

reference() { # NAME W H EXT [ANIM]: the full-depth reference (per frame with -anim)
  local name=$1 w=$2 h=$3 ext=$4 out="$refs/$1.$2x$3"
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
    c=$(./lass render "scenes/$name.sc" -resolution "$w" "$h" -aa 0 2 -sampler bucket -contrast 0.1 --reference "$ref")
    l=$(./lass render "scenes/$name.sc" -resolution "$w" "$h" -aa 0 2 --learn "${learn_flags[@]}" --reference "$ref")
    echo "$c" | field "wall time" >> "$work/c.txt"
    echo "$l" | field "wall time" >> "$work/l.txt"
  done
  ct=$(median < "$work/c.txt"); lt=$(median < "$work/l.txt")
  cs=$(echo "$c" | field "primary samples/pixel"); ls=$(echo "$l" | field "primary samples/pixel")
  cp=$(echo "$c" | field "PSNR"); lp=$(echo "$l" | field "PSNR")
  fd=$(echo "$l" | grep "^full-depth patches:" | sed 's/.*image), \([0-9.]* s\).*/\1/')
  tm=$(echo "$l" | grep "^learning cost:" | sed 's/.* \([0-9.]* s\) training and match.*/\1/')
  bk=$(echo "$l" | grep "^buckets:" | sed 's/^[^,]*, \([0-9.]* s\).*/\1/')
  probe=$(echo "$l" | grep "^learning budget:" | sed 's/.*: //')
  match=$(echo "$l" | grep "^policy:" | grep -q "contrast rule" && echo "rule renders" || echo "model renders")
  printf "| %s | %sx%s | %.2f s, %s, %s dB | %.2f s, %s, %s dB | %.3fx | %.3fx | %+.2f dB | %s / %s / %s | %s; %s |\n" \
    "$name" "$w" "$h" "$ct" "$cs" "$cp" "$lt" "$ls" "$lp" "$(echo "$lt / $ct" | bc -l)" "$(echo "$ls / $cs" | bc -l)" \
    "$(echo "$lp - $cp" | bc -l)" "$fd" "$tm" "$bk" "$probe" "$match"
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
      --reference "$ref" > "$work/c.out"
    t1=$(now)
    ./lass render "scenes/$name.java" -resolution "$w" "$h" -aa 0 2 --learn "${learn_flags[@]}" -anim 1 8 \
      --reference "$ref" > "$work/l.out"
    t2=$(now)
    echo "$t1 - $t0" | bc -l >> "$work/c.txt"
    echo "$t2 - $t1" | bc -l >> "$work/l.txt"
  done
  ct=$(median < "$work/c.txt"); lt=$(median < "$work/l.txt")
  csum=$(grep "^primary samples/pixel:" "$work/c.out" | awk '{s += $3} END {print s}')
  lsum=$(grep "^primary samples/pixel:" "$work/l.out" | awk '{s += $3} END {print s}')
  diffs=$(paste <(grep "^PSNR:" "$work/l.out" | awk '{print $2}') <(grep "^PSNR:" "$work/c.out" | awk '{print $2}') \
    | awk '{printf "%s%+.2f", (NR > 1 ? ", " : ""), $1 - $2}')
  worst=$(echo "$diffs" | tr ',' '\n' | sort -g | head -1 | tr -d ' ')
  printf "| %sx%s | %.2f s | %.2f s | %.3fx | %.3fx | %s dB | %s |\n" "$w" "$h" "$ct" "$lt" \
    "$(echo "$lt / $ct" | bc -l)" "$(echo "$lsum / $csum" | bc -l)" "$worst" "$diffs"
done
