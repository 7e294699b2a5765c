#!/usr/bin/env bash
# The local sweep backend's targets (issue 14), on the 200-run demo sweep of
# resources/sweeps/demo_particles_noise.json (demo:1, first 20 s: 5 particle counts x 4
# sigmaTheta x 10 seeds):
#  1. the sweep is interrupted after KILL_AFTER seconds (SIGINT, as Ctrl+C), resumed to
#     the end and collected (target: collect < 2 s);
#  2. pool efficiency = wall of the resumed part / (sum of its runs' CPU / jobs) (target
#     <= 1.1; the resumed part runs only runs: the world cache exists by then);
#  3. the fixed cost of a run inside a sweep (fork, load of the world cache, write,
#     the parent's bookkeeping), measured on 30 runs of 0.02 s of data, against the CPU
#     of a whole demo run (pf, demo preset, the full 150 s path; target <= 5 %), and the
#     same fixed cost of a run as its own `pfslam run demo:1` program (exec + world build).
# The machine's load average is printed with each phase: on a shared machine wall times
# stretch, so CPU times are given too. Run it nice'd, once.
# Usage: bench/sweep_local.sh [OUT_DIR] [JOBS] [KILL_AFTER_S]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${PFSLAM_BIN:-$here/build/release/app/pfslam}"
out="${1:-$(mktemp -d)/sweep200}"
jobs="${2:-2}"
kill_after="${3:-30}"
[[ -x "$bin" ]] || { echo "pfslam not found at $bin (set PFSLAM_BIN)" >&2; exit 2; }
mkdir -p "$out"
spec="$here/resources/sweeps/demo_particles_noise.json"
load() { cut -d' ' -f1-3 /proc/loadavg; }
now() { date +%s.%N; }
cpu() { tail -n1 "$1" | awk '{ print $1 + $2 }'; }  # user + sys of a /usr/bin/time -f "%U %S" file

echo "sweep folder: $out (jobs $jobs, $(nproc) cores), load before: $(load)"
t0=$(now)
/usr/bin/time -f "%U %S" -o "$out/time1" timeout -s INT "$kill_after" \
  "$bin" sweep "$spec" --out "$out/sweep" --jobs "$jobs" --quiet || true
t1=$(now)
before=$(find "$out/sweep/runs" -name report.json 2>/dev/null | wc -l)
echo "interrupted after $kill_after s: $before runs done, load $(load)"
/usr/bin/time -f "%U %S" -o "$out/time2" "$bin" sweep "$spec" --out "$out/sweep" --jobs "$jobs" --quiet
t2=$(now)
after=$(find "$out/sweep/runs" -name report.json | wc -l)
echo "resumed: $after runs done, the resumed part took $(awk -v a="$t1" -v b="$t2" 'BEGIN{printf "%.1f", b-a}') s, load $(load)"
c0=$(now)
/usr/bin/time -f "%e s wall, %U s user, %S s sys" "$bin" sweep collect "$out/sweep" >/dev/null
c1=$(now)
echo "collect: $(awk -v a="$c0" -v b="$c1" 'BEGIN{printf "%.2f", b-a}') s ($(ls "$out/sweep/figures" | wc -l) figure files), load $(load)"

# The fixed cost: 10 runs of 0.05 s of data in a sweep, and one whole demo run.
python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
json.dump({"datasets": ["demo:1"], "engines": ["pf"], "seeds": {"from": 1, "count": 30},
           "run": {"end": 0.02}}, open(os.path.join(out, "fixed.json"), "w"))
json.dump({"datasets": ["demo:1"], "engines": ["pf"]}, open(os.path.join(out, "whole.json"), "w"))
PY
/usr/bin/time -f "%U %S" -o "$out/time_whole" "$bin" sweep "$out/whole.json" --out "$out/whole" --jobs 1 --quiet
cp -r "$out/whole/datasets" "$out/fixed-datasets"  # the fixed-cost sweep finds its world built
rm -rf "$out/fixed" && mkdir -p "$out/fixed" && mv "$out/fixed-datasets" "$out/fixed/datasets"
/usr/bin/time -f "%U %S" -o "$out/time_fixed" "$bin" sweep "$out/fixed.json" --out "$out/fixed" --jobs 1 --quiet
rm -rf "$out/exec"
/usr/bin/time -f "%U %S" -o "$out/time_exec" "$bin" run demo:1 --preset demo --engine pf --end 0.02 --out "$out/exec" --quiet
echo "fixed-cost runs done, load $(load)"

python3 - "$out" "$jobs" "$t1" "$t2" "$(cpu "$out/time_fixed")" "$(cpu "$out/time_exec")" \
  "$(tail -qn1 "$out/time1" "$out/time2" | awk '{ s += $1 + $2 } END { print s }')" <<'PY'
import glob, json, os, sys
out, jobs = sys.argv[1], int(sys.argv[2])
t1, t2, fixed_sweep_cpu, exec_cpu, sweep_cpu = map(float, sys.argv[3:8])

def runs(folder, since=0.0):
    rows = []
    for proc in glob.glob(os.path.join(out, folder, "runs", "*", "process.json")):
        if os.path.getmtime(proc) >= since:
            rows.append(json.load(open(proc)))
    return rows

resumed = runs("sweep", since=t1)
cpu = sum(p["cpuSeconds"] for p in resumed)
allcpu = [p["cpuSeconds"] for p in runs("sweep")]
wall = t2 - t1
print(f"resumed part: {len(resumed)} runs, wall {wall:.1f} s, sum of run CPU {cpu:.1f} s")
print(f"pool efficiency: wall / (CPU sum / {jobs}) = {wall / (cpu / jobs):.3f} (target <= 1.1; "
      f"on a loaded machine the runs' share of the cores, not the pool, sets it)")
occupancy = sum(p["wallSeconds"] for p in resumed) / (jobs * wall)
print(f"pool occupancy: sum of run wall / ({jobs} x sweep wall) = {occupancy:.3f} "
      f"(1 = a run in every slot all the time; load-independent)")
parent = sweep_cpu - sum(allcpu)
print(f"sweep process's own CPU (spawning, waiting, records): {parent / len(allcpu) * 1000:.1f} ms "
      f"per run")
print(f"200-run sweep: mean run CPU {sum(allcpu) / len(allcpu) * 1000:.0f} ms")
fixed = runs("fixed")
child = sum(p["cpuSeconds"] for p in fixed) / len(fixed)
per_run = fixed_sweep_cpu / len(fixed)  # children + the sweep process (its start included)
whole = runs("whole")[0]["cpuSeconds"]
print(f"fixed cost of a run in a sweep (fork + cache load + write, 0.02 s of data): "
      f"{child * 1000:.0f} ms CPU = {child / whole * 100:.1f} % of a whole demo run "
      f"({whole:.2f} s CPU in a sweep) (target <= 5 %); with the sweep process's own CPU "
      f"(its start included) spread over the {len(fixed)} runs: {per_run * 1000:.0f} ms = "
      f"{per_run / whole * 100:.1f} %")
print(f"the same as its own program (pfslam run demo:1: exec + world build): "
      f"{exec_cpu * 1000:.0f} ms CPU = {exec_cpu / whole * 100:.0f} % of the whole demo run")
PY
