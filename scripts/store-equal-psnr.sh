#!/usr/bin/env bash
# A second invocation from the model store on Sunflow's own front, at equal PSNR (issue 32): for each
# lass variant (VARIANTS, one "label|launcher|flags" a line), a first invocation on FIRST fills a fresh
# store (`FLAGS --store DIR`), then a second one on SECOND (another camera of the same set) renders
# from it; the second is what is compared. Sunflow's rule is swept over -contrast (CONTRASTS) on
# SECOND; every render alternated REPEATS times in fresh processes, medians of the wall time. The
# rule's time and samples are interpolated at the second invocation's PSNR, log-linearly between the
# two swept contrasts that bracket it on the rule's Pareto front (as scripts/equal-psnr.sh: dominated
# contrasts left out, a PSNR outside the sweep said, not extrapolated). The first invocation's cost is
# not the second's; it is reported beside it. The promise (never more than 0.5 dB under the rule at
# its contrast, PROMISE_CONTRAST, on the whole image) is checked on the second invocation's PSNR.
# PSNR against Sunflow's aa 2 2 (what --policy full renders), rendered once per scene and size.
# Usage: VARIANTS=$'before|/tmp/old/lass|--learn\nafter|./lass|--learn' scripts/store-equal-psnr.sh [REPEATS]
# Env: FIRST (gumbo_teapot), SECOND (gumbo_view_side), SIZE (800x450), CONTRASTS, PROMISE_CONTRAST (0.1),
#      THREADS (2), RULE_LAUNCHER (./lass: what renders the references and the rule's sweep, Sunflow's own
#      sampler), WORK (a folder kept after the run; default a temporary one, removed; with RESUME=1 a
#      render whose JSON is already there in WORK is not run again, so an interrupted run goes on).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
# shellcheck source=scripts/front.sh
. scripts/front.sh
repeats=${1:-3}
first=${FIRST:-gumbo_teapot}
second=${SECOND:-gumbo_view_side}
size=${SIZE:-800x450}; w=${size%x*}; h=${size#*x}
threads=${THREADS:-2}
read -r -a contrasts <<< "${CONTRASTS:-0.2 0.14 0.1 0.07 0.05 0.035}"
promise=${PROMISE_CONTRAST:-0.1}
variants=${VARIANTS:-$'lass|./lass|--learn'}
rule_bin=${RULE_LAUNCHER:-./lass}
command -v jq > /dev/null || { echo "store-equal-psnr.sh needs jq (apt-get install jq)" >&2; exit 2; }
case " ${contrasts[*]} " in *" $promise "*) ;; *) echo "CONTRASTS must hold PROMISE_CONTRAST=$promise" >&2; exit 2;; esac
refs=out/equal-psnr/ref
mkdir -p "$refs"
if [ -n "${WORK:-}" ]; then work=$WORK; mkdir -p "$work"; else work=$(mktemp -d); trap 'rm -rf "$work"' EXIT; fi
done_already() { [ "${RESUME:-0}" = 1 ] && [ -s "$1" ]; }
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
ref_of() { echo "$refs/$1.${w}x$h.png"; }
for s in "$first" "$second"; do
  [ -f "$(ref_of "$s")" ] || "$rule_bin" render "scenes/$s.sc" -resolution "$w" "$h" -aa 2 2 -sampler bucket -threads "$threads" \
    -o "$(ref_of "$s")" > /dev/null
done
# One line of a render's JSON: PSNR, samples per pixel, wall seconds, full-depth patch samples per image
# pixel, whether the store hit, the policy.
line() {
  jq -r '[(.reference.error.psnr // 200), .samples.primarySamplesPerPixel, .wallTimeNanos / 1e9,
    ((.lass.learning.patches.samplesPerPixel // 0) * (.lass.learning.patches.imageShare // 0)),
    (.lass.stored.hit // false), (.lass.learning.outcome // "-"), .lass.policy] | @tsv' "$1"
}
mapfile -t labels < <(variant_labels "$variants")
for ((i = 0; i < repeats; i++)); do
  for c in "${contrasts[@]}"; do
    if ! done_already "$work/rule.$c.$i.json"; then
      "$rule_bin" render "scenes/$second.sc" -resolution "$w" "$h" -aa 0 2 -sampler bucket -contrast "$c" \
        -threads "$threads" --reference "$(ref_of "$second")" --json 2> "$work/rule.$c.$i.err" > "$work/rule.$c.$i.json"
    fi
    line "$work/rule.$c.$i.json" > "$work/rule.$c.$i"
  done
  while IFS='|' read -r label bin flags; do
    [ -n "$label" ] || continue
    read -r -a f <<< "$flags"
    store="$work/store.$label.$i"
    done_already "$work/$label.second.$i.json" && continue
    rm -rf "$store"
    for which in first second; do
      s=$first; [ "$which" = second ] && s=$second
      "$bin" render "scenes/$s.sc" -resolution "$w" "$h" -aa 0 2 -threads "$threads" "${f[@]}" --store "$store" \
        --reference "$(ref_of "$s")" --json 2> "$work/$label.$which.$i.err" > "$work/$label.$which.$i.json"
      line "$work/$label.$which.$i.json" > "$work/$label.$which.$i"
    done
  done <<< "$variants"
  echo "repeat $((i + 1)) of $repeats done, $(uptime | sed 's/.*load/load/')" >&2
done
# Medians of a render's time over the repeats (its PSNR and samples are the same every time: tested).
med() {
  local t
  t=$(for ((i = 0; i < repeats; i++)); do cut -f3 "$work/$1.$i"; done | median)
  awk -v t="$t" 'BEGIN {FS = OFS = "\t"} {$3 = t; print}' "$work/$1.0"
}
: > "$work/front"
sweep=""
for c in "${contrasts[@]}"; do
  read -r p s t _ <<< "$(med "rule.$c")"
  echo "$p $t $s $c" >> "$work/front"
  sweep+=$(printf "| %s | %.2f dB | %.3f | %.2f s |\\\\n" "$c" "$p" "$s" "$t")
done
promise_psnr=$(awk -v c="$promise" '$4 == c {print $1}' "$work/front")
echo "# A second invocation from the store: $second after $first at ${w}x$h, on the rule's front"
echo
echo "Written by \`scripts/store-equal-psnr.sh $repeats\` on $(date -u +%Y-%m-%d), $(nproc) cores, -threads $threads, aa 0 2;"
echo "the rule on $second at -contrast ${contrasts[*]}; every render alternated in fresh processes, medians of the wall"
echo "time; the rule's time and samples interpolated (log-linear in PSNR) at the second invocation's PSNR. Load at the end:"
echo "$(uptime | sed 's/.*load/load/')."
echo
echo "| variant | first invocation ($first): time, spp, PSNR, store | second ($second): time, spp, patches spp, PSNR, store, outcome | rule at that PSNR: time, spp (bracket) | time ratio | samples ratio | PSNR - rule at $promise ($promise_psnr dB) |"
echo "|---|---|---|---|---|---|---|"
for label in "${labels[@]}"; do
  IFS=$'\t' read -r p1 s1 t1 _ hit1 _ _ <<< "$(med "$label.first")"
  IFS=$'\t' read -r p2 s2 t2 patch2 hit2 outcome2 policy2 <<< "$(med "$label.second")"
  r=$(front_at "$work/front" "$p2")
  d=$(echo "$p2 - $promise_psnr" | bc -l)
  if [ "$r" = none ]; then
    printf "| %s | %.2f s, %.3f, %.2f dB, hit %s | %.2f s, %.3f, %.3f, %.2f dB, hit %s, %s | outside the sweep | | | %+.2f dB |\n" \
      "$label" "$t1" "$s1" "$p1" "$hit1" "$t2" "$s2" "$patch2" "$p2" "$hit2" "$outcome2" "$d"
  else
    read -r rt rs bracket <<< "$r"
    printf "| %s | %.2f s, %.3f, %.2f dB, hit %s | %.2f s, %.3f, %.3f, %.2f dB, hit %s, %s | %.2f s, %.3f (%s) | %.3fx | %.3fx | %+.2f dB |\n" \
      "$label" "$t1" "$s1" "$p1" "$hit1" "$t2" "$s2" "$patch2" "$p2" "$hit2" "$outcome2" "$rt" "$rs" "$bracket" \
      "$(echo "$t2 / $rt" | bc -l)" "$(echo "$s2 / $rs" | bc -l)" "$d"
  fi
  echo "$label: second invocation's policy: $policy2" >&2
done
echo
echo "The rule's sweep on $second:"
echo
echo "| contrast | PSNR | spp | time |"
echo "|---|---|---|---|"
printf "%b" "$sweep"
