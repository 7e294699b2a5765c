#!/usr/bin/env bash
# `pfslam sweep --backend slurm` against a real one-node Slurm cluster (slurm_cluster.sh):
# a 6-run sweep as a job array gives the same table as the local sweep (errors bit for
# bit); `sweep status` counts runs (done/running/pending/failed/interrupted) from the
# reports and the live array tasks; one array task killed mid-run is completed by
# re-submitting, and the five finished runs are not re-run (their report.json files are
# untouched).
# Usage: test_sweep_slurm.sh PFSLAM_BINARY TESTS_SWEEP_DIR
set -euo pipefail
pfslam="${1:?usage: $0 PFSLAM_BINARY TESTS_SWEEP_DIR}"
here="${2:?usage: $0 PFSLAM_BINARY TESTS_SWEEP_DIR}"
fail() { echo "FAIL: $*" >&2; exit 1; }
[[ "$(id -u)" -eq 0 ]] || fail "needs root to start slurmctld/slurmd (scripts/test runs as root in CI)"
for tool in munged slurmctld slurmd sbatch squeue scancel sinfo; do
  command -v "$tool" >/dev/null || fail "$tool not found: scripts/setup-deps installs slurm-wlm and munge"
done
tmp="$(mktemp -d)"
mkdir "$tmp/cluster"
cleanup() { "$here/slurm_cluster.sh" stop "$tmp/cluster" || true; rm -rf "$tmp"; }
trap cleanup EXIT

# 6 runs: particles 4, 8, 4000 x seeds 1, 2 on 8 s of the demo world (demo:1: the first
# task to start builds DIR/datasets/demo-1.pfds under its lock, the others wait for it and
# load it); task i runs run i. Tasks 4 and 5 (4000 particles: ~4 s CPU each with the world
# loaded from the cache, ~1 ms per particle; 400 particles took ~0.4 s, short enough for the
# array to finish before the poll below saw task 4 running) are the slow ones, so task 4 is
# killed while it runs.
cat >"$tmp/spec.json" <<SPEC
{"datasets": ["demo:1"], "engines": ["pf"], "preset": "demo",
 "axes": [{"key": "filter.particles", "values": [4, 8, 4000]}],
 "seeds": [1, 2], "run": {"end": 8}}
SPEC

"$pfslam" sweep "$tmp/spec.json" --out "$tmp/local" --jobs 2 --quiet
"$pfslam" sweep collect "$tmp/local" >/dev/null

eval "$("$here/slurm_cluster.sh" start "$tmp/cluster")"
export SLURM_CONF

waitJob() {  # until squeue lists no task of job $1 (at most 240 s)
  local deadline=$((SECONDS + 240))
  while ((SECONDS < deadline)); do
    [[ -z "$(squeue -h -r -j "$1" -o %i 2>/dev/null)" ]] && return 0
    sleep 0.1
  done
  fail "job $1 still queued after 240 s"
}

t0=$(date +%s.%N)
"$pfslam" sweep "$tmp/spec.json" --out "$tmp/slurm" --backend slurm --max-parallel 2
job="$(tail -n1 "$tmp/slurm/slurm_jobs.txt" | cut -d' ' -f1)"
[[ "$(tail -n1 "$tmp/slurm/slurm_jobs.txt" | cut -d' ' -f2)" == 6 ]] || fail "slurm_jobs.txt lacks the task count"
# Right after submission every run is done, running or pending: none is interrupted.
"$pfslam" sweep status "$tmp/slurm" >"$tmp/status0.txt"
grep -Eq "^[^:]*: ([0-6])/6 runs done, ([0-6]) running, ([0-6]) pending, 0 failed, 0 interrupted" "$tmp/status0.txt" ||
  fail "status after submit: $(head -n1 "$tmp/status0.txt")"
read -r d r p < <(sed -E -n '1s/.*: ([0-9]+)\/6 runs done, ([0-9]+) running, ([0-9]+) pending.*/\1 \2 \3/p' "$tmp/status0.txt")
[[ $((d + r + p)) -eq 6 ]] || fail "status after submit does not add up to 6 runs: $(head -n1 "$tmp/status0.txt")"
grep -q -- "--array=0-5%2" "$tmp/slurm/sweep.sbatch" || fail "sbatch script lacks the array line"
# Task 4 has started once slurmstepd has created its output file (it does so before the
# batch script runs): a look at the file, not only at squeue, which under load was seen to
# list the task as PENDING until its run had finished. Then `sweep status` must count its
# run as running (the run's locked log, or the RUNNING task) before task 4 is cancelled.
taskStarted() {
  [[ -e "$tmp/slurm/slurm/${job}_4.out" ]] ||
    [[ "$(squeue -h -r -j "${job}_4" -o %T 2>/dev/null)" == RUNNING ]]
}
killed=""
deadline=$((SECONDS + 240))
while ((SECONDS < deadline)); do
  if taskStarted; then
    seen=""
    for _ in $(seq 100); do  # up to 10 s
      "$pfslam" sweep status "$tmp/slurm" >"$tmp/status1.txt"
      if grep -Eq "runs done, [1-2] running, " "$tmp/status1.txt"; then seen=yes; break; fi
      grep -q "6/6 runs done" "$tmp/status1.txt" && break
      sleep 0.1
    done
    [[ -n "$seen" ]] || fail "status while task 4 runs: $(head -n1 "$tmp/status1.txt")"
    scancel "${job}_4"
    killed=yes
    break
  fi
  sleep 0.1
done
[[ -n "$killed" ]] || fail "task ${job}_4 never ran"
waitJob "$job"
reports=("$tmp"/slurm/runs/*/report.json)
[[ ${#reports[@]} -eq 5 ]] ||
  fail "expected 5 finished runs after killing task 4, found ${#reports[@]} (task 4's run ended before scancel reached it?)"
# squeue drops the task before its killed run has exited and let go of its log's lock
# (seen under load: "1 running" right after waitJob); the run must then be counted as
# interrupted, never as done. Up to 30 s for the process to go.
for _ in $(seq 300); do
  "$pfslam" sweep status "$tmp/slurm" >"$tmp/status.txt"
  grep -q "runs done, 0 running, " "$tmp/status.txt" && break
  sleep 0.1
done
cat "$tmp/status.txt"
grep -q "5/6 runs done, 0 running, 0 pending, 0 failed, 1 interrupted" "$tmp/status.txt" ||
  fail "status after the kill does not report 5 done and 1 interrupted run: $(head -n1 "$tmp/status.txt")"
stat -c '%n %i %Y %y' "${reports[@]}" >"$tmp/before.txt"

"$pfslam" sweep "$tmp/spec.json" --out "$tmp/slurm" --backend slurm --max-parallel 2
job2="$(tail -n1 "$tmp/slurm/slurm_jobs.txt" | cut -d' ' -f1)"
[[ "$job2" != "$job" ]] || fail "re-submission did not submit a new job"
waitJob "$job2"
"$pfslam" sweep collect "$tmp/slurm" >/dev/null
t1=$(date +%s.%N)
stat -c '%n %i %Y %y' "${reports[@]}" >"$tmp/after.txt"
diff "$tmp/before.txt" "$tmp/after.txt" || fail "finished runs were re-run by the re-submission"
n=$(ls "$tmp"/slurm/runs/*/report.json | wc -l)
[[ "$n" -eq 6 ]] || fail "expected 6 finished runs after re-submitting, found $n"
"$pfslam" sweep status "$tmp/slurm" | grep -q "6/6 runs done, 0 running, 0 pending, 0 failed, 0 interrupted" ||
  fail "status after the re-submission does not report 6/6 done"
# The world was built once per sweep folder, the same bytes on both backends.
cmp "$tmp/local/datasets/demo-1.pfds" "$tmp/slurm/datasets/demo-1.pfds" || fail "dataset caches differ"

# Same rows, same errors and N_eff, bit for bit (columns 1-12: ids .. neff_mean; wall,
# CPU and memory differ between machines and runs).
cut -d, -f1-12 "$tmp/local/results.csv" >"$tmp/local.cut"
cut -d, -f1-12 "$tmp/slurm/results.csv" >"$tmp/slurm.cut"
diff "$tmp/local.cut" "$tmp/slurm.cut" || fail "Slurm results differ from the local sweep"
[[ "$(grep -c ',ok,' "$tmp/slurm.cut")" -eq 6 ]] || fail "not every Slurm run is ok"
awk -v a="$t0" -v b="$t1" 'BEGIN { printf "PASS: slurm sweep equals local (6 runs); kill + re-submit re-ran only task 4; submit to collected %.1f s\n", b - a }'
