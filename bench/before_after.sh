#!/usr/bin/env bash
# Issue 8 benchmark: the same commands through two builds of humanav in one run, to show that a
# restructuring costs no speed. BASE is the build before the change, NEW the build after
# (default build/humanav). Times the 1M-fact `check` and the paper's ID1 `verify` with hyperfine
# (the two binaries alternate per benchmark, RUNS runs each after a warm-up), and counts their
# instructions with callgrind (repeatable on a loaded machine; 100 000 facts for the check).
# Usage: BASE=/path/to/old/humanav bench/before_after.sh        Environment: RUNS (default 10).
set -euo pipefail
source "$(dirname "$0")/common.sh"
require_humanav
base=${BASE:?set BASE to the humanav binary built before the change}
facts=$("$bench_root/bench/gen_facts.sh" 1000000)
small=$("$bench_root/bench/gen_facts.sh" 100000)
id1=$bench_root/examples/paper/ID1.dl
verify_args="verify --constraints $id1 --expect left,straight,right"
for bin in "$base" "$humanav"; do "$bin" check "$facts" >/dev/null; "$bin" $verify_args >/dev/null; done

json_check=$out_dir/before_after_check.json
json_verify=$out_dir/before_after_verify.json
hyperfine --warmup 1 --runs "$runs" --export-json "$json_check" -n before "$base check $facts" -n after "$humanav check $facts" >/dev/null
hyperfine --warmup 3 --runs "$((runs * 3))" --export-json "$json_verify" -n before "$base $verify_args" -n after "$humanav $verify_args" >/dev/null

instructions() {
  local log
  log=$(mktemp)
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" >/dev/null 2>"$log"
  # verify runs in a supervised child (a fork, which callgrind follows): the sum over the processes.
  awk '/Collected/ { sum += $NF } END { print sum }' "$log"
  rm -f "$log"
}
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3fx", b / a }'; }
{
  echo "| $(machine_line), load average $(cut -d' ' -f1 /proc/loadavg) | before | after | after/before |"
  echo "|---|---|---|---|"
  b=$(median_seconds "$json_check" 0); a=$(median_seconds "$json_check" 1)
  echo "| \`check\` 1M facts, median wall | ${b} s | ${a} s | $(ratio "$b" "$a") |"
  b=$(cpu_seconds "$json_check" 0); a=$(cpu_seconds "$json_check" 1)
  echo "| \`check\` 1M facts, mean CPU | ${b} s | ${a} s | $(ratio "$b" "$a") |"
  b=$(instructions "$base" check "$small"); a=$(instructions "$humanav" check "$small")
  echo "| \`check\` 100k facts, instructions | $b | $a | $(ratio "$b" "$a") |"
  b=$(median_seconds "$json_verify" 0); a=$(median_seconds "$json_verify" 1)
  echo "| \`verify\` ID1, median wall | ${b} s | ${a} s | $(ratio "$b" "$a") |"
  b=$(instructions "$base" $verify_args); a=$(instructions "$humanav" $verify_args)
  echo "| \`verify\` ID1, instructions (supervisor and child) | $b | $a | $(ratio "$b" "$a") |"
} | tee "$out_dir/before_after.md"
