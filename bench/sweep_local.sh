#!/usr/bin/env bash
# The local sweep backend's targets (issue 14): a 200-run sweep over the demo world
# (the axes of resources/sweeps/demo_particles_noise.json: 5 particle counts x 4 sigmaTheta
# x 10 seeds) on 20 s of the simulated robot written once with `pfslam sim` (no RGB-D:
# building the in-memory demo costs ~4 s of CPU per process, more than the filter) is
# interrupted after KILL_AFTER seconds (SIGINT, as Ctrl+C), resumed to the end and
# collected. Prints: runs done before/after the kill; pool efficiency = sweep wall /
# (sum of the runs' CPU / jobs) (target <= 1.1); the sweep's own CPU (the parent process:
# spawning, progress, records) per run; the CPU of a run's fixed cost (process start,
# load, write: a run of 0.05 s of data) against the mean run CPU (target <= 5 %); the
# collect time (target < 2 s). The machine's load average is printed with each phase: on a
# shared machine compare CPU time, not only wall time.
# Usage: bench/sweep_local.sh [OUT_DIR] [JOBS] [KILL_AFTER_S]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${PFSLAM_BIN:-$here/build/release/app/pfslam}"
out="${1:-$(mktemp -d)/sweep200}"
jobs="${2:-2}"
kill_after="${3:-30}"
[[ -x "$bin" ]] || { echo "pfslam not found at $bin (set PFSLAM_BIN)" >&2; exit 2; }
mkdir -p "$out"
data="$out/data-sim-1"
[[ -d "$data" ]] || "$bin" sim --out "$data" --seed 1 --duration 20 --rgbd-rate 0 --quiet
spec="$out/spec.json"
cat >"$spec" <<SPEC
{"datasets": [{"path": "$data", "preset": "demo"}], "engines": ["pf"],
 "axes": [{"key": "filter.particles", "values": [5, 10, 20, 40, 80]},
          {"key": "motion.sigmaTheta", "range": {"from": 0.0005, "to": 0.008, "steps": 4, "scale": "log"}}],
 "seeds": {"from": 1, "count": 10}}
SPEC
load() { cut -d' ' -f1-3 /proc/loadavg; }
echo "sweep folder: $out (jobs $jobs), load before: $(load)"
t0=$(date +%s.%N)
/usr/bin/time -f "%U %S" -o "$out/time1" timeout -s INT "$kill_after" "$bin" sweep "$spec" --out "$out/sweep" --jobs "$jobs" --quiet || true
t1=$(date +%s.%N)
before=$(ls "$out"/sweep/runs/*/report.json 2>/dev/null | wc -l)
echo "interrupted after $kill_after s: $before runs done, load $(load)"
/usr/bin/time -f "%U %S" -o "$out/time2" "$bin" sweep "$spec" --out "$out/sweep" --jobs "$jobs" --quiet
t2=$(date +%s.%N)
after=$(ls "$out"/sweep/runs/*/report.json | wc -l)
echo "resumed: $after runs done, resume took $(awk -v a="$t1" -v b="$t2" 'BEGIN{printf "%.1f", b-a}') s, load $(load)"
c0=$(date +%s.%N)
/usr/bin/time -f "%e s wall, %U s user, %S s sys" "$bin" sweep collect "$out/sweep" >/dev/null
c1=$(date +%s.%N)
echo "collect: $(awk -v a="$c0" -v b="$c1" 'BEGIN{printf "%.2f", b-a}') s ($(ls "$out"/sweep/figures | wc -l) figure files), load $(load)"
rm -rf "$out/fixed"
/usr/bin/time -f "%U %S" -o "$out/time3" "$bin" run "$data" --preset demo --engine pf --end 0.05 --out "$out/fixed" --quiet
python3 - "$out/sweep" "$jobs" "$t0" "$t1" "$t2" "$out" <<'PY'
import glob, json, os, sys
out, jobs = sys.argv[1], int(sys.argv[2])
t0, t1, t2 = map(float, sys.argv[3:6])
cpu_of = lambda f: sum(map(float, open(os.path.join(sys.argv[6], f)).read().split()[-2:]))
sweep_cpu = cpu_of("time1") + cpu_of("time2")  # the sweep processes with their children
fixed_cpu = cpu_of("time3")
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
print(f"sweep parent's own CPU: {(sweep_cpu - cpu) / n * 1000:.1f} ms per run "
      f"({(sweep_cpu - cpu) / cpu * 100:.2f} % of the runs' CPU)")
print(f"fixed cost of a run (start + load + write, 0.05 s of data): {fixed_cpu * 1000:.0f} ms CPU = "
      f"{fixed_cpu / (cpu / n) * 100:.1f} % of the mean run ({cpu / n * 1000:.0f} ms CPU)")
PY
