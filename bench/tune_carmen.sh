#!/usr/bin/env bash
# Relations error (Kümmerle et al. 2009) of the particle filter on a CARMEN log for one
# set of preset overrides over several seeds, one run at a time; prints one line per seed
# (translation mean ± std in m, rotation mean in deg, wall/user CPU s) and the seeds' mean.
# Usage: bench/tune_carmen.sh LOG "SEEDS" [pfslam run arguments, e.g. --set correlation.shiftPenalty=6]
#   e.g. bench/tune_carmen.sh aces "1 2 3" --set correlation.yawOffsets=9
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${PFSLAM_BIN:-$here/build/release/app/pfslam}"
data="${PFSLAM_DATA:-$here/../shared/data}"
[[ $# -ge 2 ]] || { echo "usage: $0 LOG \"SEEDS\" [pfslam run arguments]" >&2; exit 2; }
[[ -x "$bin" ]] || { echo "pfslam not found at $bin (set PFSLAM_BIN)" >&2; exit 2; }
log="$1" seeds="$2"
shift 2
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
for seed in $seeds; do
  /usr/bin/time -f "%e %U" -o "$out/time" "$bin" run "$data/carmen/$log.clf.bz2" --preset carmen \
    --engine pf --quiet --seed "$seed" --out "$out/$seed" "$@"
  python3 - "$out/$seed/report.json" "$log" "$seed" "$(cat "$out/time")" <<'PY'
import json, sys
rel = json.load(open(sys.argv[1]))["engines"][0]["scores"].get("relations")
wall, cpu = sys.argv[4].split()
if rel is None:  # e.g. mit-csail: no .relations file next to the log
    rel = {"translationM": {"mean": float("nan"), "std": float("nan")},
           "rotationDeg": {"mean": float("nan")}}
print(f'{sys.argv[2]} seed {sys.argv[3]}: {rel["translationM"]["mean"]:.4f} ± '
      f'{rel["translationM"]["std"]:.3f} m, {rel["rotationDeg"]["mean"]:.3f} deg, '
      f'wall {wall} s, cpu {cpu} s')
PY
done | tee "$out/lines"
awk '{sum += $4; n++} END {if (n) printf "mean translation over %d seeds: %.4f m\n", n, sum / n}' "$out/lines"
