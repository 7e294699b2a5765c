#!/usr/bin/env bash
# The local sweep backend's targets (issue 14): the 200-run demo sweep
# (resources/sweeps/demo_particles_noise.json: particles x sigmaTheta x 10 seeds, 20 s of
# the demo) is interrupted after KILL_AFTER seconds (SIGINT, as Ctrl+C), resumed to the
# end and collected. Prints: runs done before/after the kill, wall and summed CPU time of
# the runs, pool efficiency = wall / (sum of run CPU / jobs) (target <= 1.1), per-run
# overhead = (process wall - the filter's wall in report.json) / process wall (target
# <= 5 %), and the collect time (target < 2 s). The machine's load average is printed
# with each phase: on a shared machine compare CPU time, not only wall time.
# Usage: bench/sweep_local.sh [OUT_DIR] [JOBS] [KILL_AFTER_S]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${PFSLAM_BIN:-$here/build/release/app/pfslam}"
out="${1:-$(mktemp -d)/sweep200}"
jobs="${2:-2}"
kill_after="${3:-30}"
spec="$here/resources/sweeps/demo_particles_noise.json"
[[ -x "$bin" ]] || { echo "pfslam not found at $bin (set PFSLAM_BIN)" >&2; exit 2; }
load() { cut -d' ' -f1-3 /proc/loadavg; }
echo "sweep folder: $out (jobs $jobs), load before: $(load)"
t0=$(date +%s.%N)
timeout -s INT "$kill_after" "$bin" sweep "$spec" --out "$out" --jobs "$jobs" --quiet || true
t1=$(date +%s.%N)
before=$(ls "$out"/runs/*/report.json 2>/dev/null | wc -l)
echo "interrupted after $kill_after s: $before runs done, load $(load)"
"$bin" sweep "$spec" --out "$out" --jobs "$jobs" --quiet
t2=$(date +%s.%N)
after=$(ls "$out"/runs/*/report.json | wc -l)
echo "resumed: $after runs done, resume took $(awk -v a="$t1" -v b="$t2" 'BEGIN{printf "%.1f", b-a}') s, load $(load)"
c0=$(date +%s.%N)
"$bin" sweep collect "$out" >/dev/null
c1=$(date +%s.%N)
echo "collect: $(awk -v a="$c0" -v b="$c1" 'BEGIN{printf "%.2f", b-a}') s ($(ls "$out"/figures | wc -l) figure files)"
python3 - "$out" "$jobs" "$t0" "$t1" "$t2" <<'PY'
import glob, json, os, sys
out, jobs = sys.argv[1], int(sys.argv[2])
t0, t1, t2 = map(float, sys.argv[3:6])
cpu = wall = filt = 0.0
n = 0
for proc in glob.glob(os.path.join(out, "runs", "*", "process.json")):
    p = json.load(open(proc))
    r = json.load(open(os.path.join(os.path.dirname(proc), "report.json")))
    cpu += p["cpuSeconds"]; wall += p["wallSeconds"]; filt += r["wallSeconds"]; n += 1
span = (t1 - t0) + (t2 - t1)
print(f"{n} runs: sweep wall {span:.1f} s (interrupted + resumed), sum of run CPU {cpu:.1f} s, "
      f"sum of run wall {wall:.1f} s")
print(f"pool efficiency: wall / (CPU sum / {jobs}) = {span / (cpu / jobs):.3f} (target <= 1.1)")
print(f"per-run overhead: (process wall - filter wall) / process wall = {(wall - filt) / wall * 100:.1f} % "
      f"({(wall - filt) / n * 1000:.0f} ms of {wall / n * 1000:.0f} ms per run; target <= 5 %)")
PY
