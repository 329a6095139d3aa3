# shellcheck shell=bash
# Shared by the equal-PSNR scripts (sourced, not run).

# front_at FILE P: Sunflow's rule at PSNR P on its Pareto front, from FILE's lines "psnr time samples
# contrast": "time samples low-high", interpolated log-linearly between the two front points that
# bracket P, or "none" outside the sweep. A contrast that costs more samples than one with a higher
# PSNR is dominated and dropped (Sunflow's rule need not improve as it refines: at samples > 1 its
# coverage quirk can make a tighter contrast worse, docs/robustness.md); bracketing through it would
# credit lass with the dominated point's samples. On a monotonic sweep every point stays.
front_at() {
  sort -gr "$1" | awk 'NR == 1 || $3 < min { print; min = $3 }' | sort -g | awk -v p="$2" '
    { ps[NR] = $1; ts[NR] = $2; ss[NR] = $3; cs[NR] = $4 }
    END {
      for (i = 1; i < NR; i++) {
        if (ps[i] <= p && p <= ps[i + 1]) {
          f = ps[i + 1] > ps[i] ? (p - ps[i]) / (ps[i + 1] - ps[i]) : 0
          printf "%.4f %.4f %s-%s\n", exp(log(ts[i]) + f * (log(ts[i + 1]) - log(ts[i]))),
            exp(log(ss[i]) + f * (log(ss[i + 1]) - log(ss[i]))), cs[i], cs[i + 1]
          exit
        }
      }
      print "none"
    }'
}

# variant_labels VARIANTS: the labels (first field) of VARIANTS' lines "label|launcher|flags", one a line.
variant_labels() {
  while IFS='|' read -r label _; do
    [ -n "$label" ] && printf '%s\n' "$label"
  done <<< "$1"
}
