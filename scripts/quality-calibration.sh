#!/usr/bin/env bash
# Does `render --quality DB` land on the PSNR it is asked for, and what would Sunflow's rule have
# cost at the PSNR it reached? For each scene and target: the --quality render (learning, probes and
# all), its PSNR against a full-depth reference (aa 2 2 with Sunflow's own sampler, rendered once
# into out/learn-vs-contrast/ref/) and whether it said the target was met; then Sunflow's contrast
# rule swept over thresholds, and its samples and time at the achieved PSNR, interpolated between
# the two thresholds around it (a sweep the user could not run without the reference).
# Usage: scripts/quality-calibration.sh > docs/results/quality.md (CSV beside it in out/quality/).
# SCENES (space-separated NAME.EXT:WxH) and TARGETS replace the default lists; SWEEP_FROM=CSV takes
# the rule's sweep from an earlier run's sweep.csv instead of rendering it again (its samples and PSNR
# are exact, so only its times are that run's).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
read -r -a scenes <<< "${SCENES:-gumbo_teapot.sc:800x450 still_life.sc:320x180 interior.sc:640x360 flat_room.sc:640x360 gumbo_view_high.sc:400x225 gumbo_view_side.sc:400x225 include_textured.sc:400x225}"
read -r -a targets <<< "${TARGETS:-40 45 50}"
read -r -a contrasts <<< "${CONTRASTS:-0.8 0.4 0.2 0.1 0.05 0.025 0.0125 0.00625 0.003125}"
refs=out/learn-vs-contrast/ref
csv_dir=out/quality
mkdir -p "$refs" "$csv_dir"
csv=$csv_dir/quality.csv
sweep_csv=$csv_dir/sweep.csv

# Renders print their typed result (--json); fig JSON PATH reads one figure with jq.
command -v jq > /dev/null || { echo "quality-calibration.sh needs jq (apt-get install jq)" >&2; exit 2; }
fig() { jq -r "$2" <<< "$1"; }
psnr='.reference.error.psnr * 100 | round / 100'
spp='.samples.primarySamplesPerPixel * 1000 | round / 1000'
seconds='.wallTimeNanos / 1e6 | round / 1000'

sweep_from=
if [ -n "${SWEEP_FROM:-}" ]; then
  sweep_from=$(mktemp)
  trap 'rm -f "$sweep_from"' EXIT
  cp "$SWEEP_FROM" "$sweep_from"
fi
echo "scene,size,target,psnr,estimate,lower,upper,met,spp,seconds" > "$csv"
echo "scene,size,contrast,psnr,spp,seconds" > "$sweep_csv"
echo "# --quality: asked for a PSNR, what it reached and what Sunflow's rule would have cost there"
echo
echo "Written by \`scripts/quality-calibration.sh\` on $(date -u +%Y-%m-%d), $(nproc) cores, aa 0 2, one run each"
echo "(samples and PSNR are exact; times are single runs). PSNR against the full-depth render (peak 1)."
echo "'estimate' is what the render said of its own PSNR, with its 90% interval; 'met' is its claim that"
echo "the target holds with 90% confidence. The rule's figures are interpolated in log samples and log"
echo "time between the two swept thresholds whose PSNRs bracket the one --quality reached."
echo
echo "| scene | size | target | reached | estimate (90%) | said met | --quality spp, time | rule at that PSNR: contrast, spp, time | time ratio |"
echo "|---|---|---|---|---|---|---|---|---|"
for entry in "${scenes[@]}"; do
  file=${entry%%:*}; name=${file%.*}; size=${entry#*:}; w=${size%x*}; h=${size#*x}
  ref=$refs/$name.${w}x$h.png
  mkdir -p "$(dirname "$ref")"
  [ -f "$ref" ] || ./lass render "scenes/$file" -resolution "$w" "$h" -aa 2 2 -sampler bucket -o "$ref" > /dev/null
  sweep=()
  if [ -n "$sweep_from" ]; then
    while IFS=, read -r sn ss c p s t; do
      if [ "$sn" = "$name" ] && [ "$ss" = "$size" ]; then
        echo "$name,$size,$c,$p,$s,$t" >> "$sweep_csv"
        sweep+=("$c $p $s $t")
      fi
    done < "$sweep_from"
    [ ${#sweep[@]} -gt 0 ] || { echo "quality-calibration.sh: no sweep of $name at $size in $SWEEP_FROM" >&2; exit 2; }
  fi
  for c in "${contrasts[@]}"; do
    [ -z "$sweep_from" ] || break
    out=$(./lass render "scenes/$file" -resolution "$w" "$h" -aa 0 2 -sampler bucket -contrast "$c" --reference "$ref" \
      --json)
    p=$(fig "$out" "$psnr"); s=$(fig "$out" "$spp"); t=$(fig "$out" "$seconds")
    echo "$name,$size,$c,$p,$s,$t" >> "$sweep_csv"
    sweep+=("$c $p $s $t")
  done
  for target in "${targets[@]}"; do
    out=$(./lass render "scenes/$file" -resolution "$w" "$h" -aa 0 2 --quality "$target" --reference "$ref" --json)
    p=$(fig "$out" "$psnr"); s=$(fig "$out" "$spp"); t=$(fig "$out" "$seconds")
    e=$(fig "$out" '.lass.learning.quality.estimate * 100 | round / 100')
    lo=$(fig "$out" '.lass.learning.quality.lower * 100 | round / 100')
    hi=$(fig "$out" '.lass.learning.quality.upper * 100 | round / 100')
    met=$(fig "$out" '.lass.learning.quality | if .met then "yes" elif .estimate >= .target then "by" else "no" end')
    echo "$name,$size,$target,$p,$e,$lo,$hi,$met,$s,$t" >> "$csv"
    rule=$(printf '%s\n' "${sweep[@]}" | awk -v want="$p" '
      { c[NR] = $1; p[NR] = $2; s[NR] = $3; t[NR] = $4 }
      END {
        for (i = 1; i < NR; i++) {
          if ((p[i] <= want && want <= p[i + 1]) || (p[i] >= want && want >= p[i + 1])) {
            f = (p[i + 1] == p[i]) ? 0 : (want - p[i]) / (p[i + 1] - p[i])
            printf "%.4g, %.3f, %.3f s", exp(log(c[i]) + f * (log(c[i + 1]) - log(c[i]))),
              exp(log(s[i]) + f * (log(s[i + 1]) - log(s[i]))), exp(log(t[i]) + f * (log(t[i + 1]) - log(t[i])))
            exit
          }
        }
        printf "outside the sweep (%.2f to %.2f dB)", p[1], p[NR]
      }')
    ratio=$(echo "$rule" | awk -v t="$t" -F', ' 'NF == 3 { sub(/ s$/, "", $3); printf "%.3fx", t / $3 }')
    echo "| $name | $size | $target | $p | $e ($lo to $hi) | $met | $s, $t s | $rule | ${ratio:--} |"
  done
done
if [ -f target/classpath.txt ]; then
  java -cp "$(cat target/classpath.txt)" scripts/QualityPlot.java "$csv_dir" docs/results/images/quality.png
  echo
  echo "![PSNR reached minus the target; time and samples over the rule's](images/quality.png)"
fi
