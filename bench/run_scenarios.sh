#!/usr/bin/env bash
# Writes the stress scenarios (core/sim/README.md) as CARMEN logs + relations and runs
# `pfslam run` on each with the carmen preset: relations error (Kümmerle et al. 2009,
# mean translation m / rotation deg) and wall time per engine, peak RSS of the process.
# Builds nothing: PFSLAM_BIN points at the pfslam executable (default build/release);
# PFSLAM_ENGINES lists the engines (default "dr,pf,rbpf"); PFSLAM_SEEDS the seeds
# (default "1"); PFSLAM_SCENARIOS the scenarios (default all four).
# Usage: bench/run_scenarios.sh [extra pfslam run arguments, e.g. --set rbpf.filter.particles=50]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${PFSLAM_BIN:-$here/build/release/app/pfslam}"
out="${PFSLAM_BENCH_OUT:-$(mktemp -d)}"
engines="${PFSLAM_ENGINES:-dr,pf,rbpf}"
seeds="${PFSLAM_SEEDS:-1}"
scenarios="${PFSLAM_SCENARIOS:-fast-turns long-corridor big-loop laser-variants}"
[[ -x "$bin" ]] || { echo "pfslam not found at $bin (set PFSLAM_BIN)" >&2; exit 2; }

printf '%-18s %-6s %9s %9s %8s %9s\n' run engine trans_m rot_deg wall_s peak_mb
for seed in $seeds; do
  for s in $scenarios; do
    "$bin" sim --scenario "$s" --seed "$seed" --out "$out/logs" --quiet
    dir="$out/$s-$seed"
    mkdir -p "$dir"
    /usr/bin/time -o "$dir/time.txt" -f '%M' \
      "$bin" run "$out/logs/$s-$seed.clf" --preset carmen --engine "$engines" --out "$dir" --quiet "$@"
    python3 - "$dir/report.json" "$s-$seed" "$(cat "$dir/time.txt")" <<'PY'
import json, sys
report = json.load(open(sys.argv[1]))
for e in report["engines"]:
    rel = e["scores"]["relations"]
    print(f'{sys.argv[2]:<18} {e["engine"]:<6} {rel["translationM"]["mean"]:9.4f} '
          f'{rel["rotationDeg"]["mean"]:9.3f} {e["wallSeconds"]:8.2f} {int(sys.argv[3]) / 1024:9.0f}')
PY
  done
done
