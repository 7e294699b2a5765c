#!/usr/bin/env bash
# Runs `pfslam run` + `pfslam eval` on the CARMEN benchmark logs with the carmen preset
# and prints relations errors (Kümmerle et al. 2009), each engine's wall time and × real
# time, and the CPU time (user + system, s) of the whole `pfslam run` process (loading and
# both engines).
# Builds nothing: PFSLAM_BIN points at the pfslam executable (default build/release);
# PFSLAM_ENGINES lists the engines to run (default "pf,dr"; e.g. "pf,dr,rbpf" or "all").
# Usage: bench/run_real_logs.sh [extra pfslam run arguments, e.g. --particles 50 --seed 2]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${PFSLAM_BIN:-$here/build/release/app/pfslam}"
data="${PFSLAM_DATA:-$here/../shared/data}"
out="${PFSLAM_BENCH_OUT:-$(mktemp -d)}"
engines="${PFSLAM_ENGINES:-pf,dr}"
[[ -x "$bin" ]] || { echo "pfslam not found at $bin (set PFSLAM_BIN)" >&2; exit 2; }

printf '%-10s %-4s %9s %9s %10s %10s %8s %10s %10s\n' log engine trans_m trans_sd rot_deg rot_sd wall_s x_realtime proc_cpu_s
for log in intel aces mit-csail; do
  clf="$data/carmen/$log.clf.bz2"
  [[ -f "$clf" ]] || { echo "$log: $clf missing, skipped" >&2; continue; }
  dir="$out/$log"
  mkdir -p "$dir"
  cpu_before=$(awk '{print $14 + $15 + $16 + $17}' /proc/$$/stat)
  "$bin" run "$clf" --preset carmen --engine "$engines" --out "$dir" --quiet "$@"
  # User+system clock ticks of this shell and its waited-for children (/proc/PID/stat 14-17).
  cpu_s=$(awk -v before="$cpu_before" -v hz="$(getconf CLK_TCK)" \
    '{printf "%.2f", ($14 + $15 + $16 + $17 - before) / hz}' /proc/$$/stat)
  for engine in $(python3 -c 'import json, sys; print(" ".join(e["engine"] for e in json.load(open(sys.argv[1]))["engines"]))' "$dir/report.json"); do
    python3 - "$dir/report.json" "$engine" "$log" "$cpu_s" <<'PY'
import json, sys
report = json.load(open(sys.argv[1]))
for e in report["engines"]:
    if e["engine"] != sys.argv[2]:
        continue
    rel = e["scores"].get("relations")
    t = rel["translationM"] if rel else {"mean": float("nan"), "std": float("nan")}
    r = rel["rotationDeg"] if rel else {"mean": float("nan"), "std": float("nan")}
    print(f'{sys.argv[3]:<10} {e["engine"]:<4} {t["mean"]:9.4f} {t["std"]:9.4f} {r["mean"]:10.4f} {r["std"]:10.4f} '
          f'{e["wallSeconds"]:8.2f} {e["timesRealTime"]:10.1f} {float(sys.argv[4]):10.2f}')
PY
    if [[ -f "$data/carmen/$log.relations" ]]; then
      "$bin" eval "$dir/trajectory_$engine.tum" --relations "$data/carmen/$log.relations" > "$dir/eval_$engine.txt"
    fi
  done
done
echo "outputs in $out" >&2
