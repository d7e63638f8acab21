#!/usr/bin/env bash
# Issue 11: the built-in instruction compiler, whole process. `translate` of the paper's ID1
# (compile, lower, emit DLV, and verify through the embedded solver), against its named peer
# `verify --constraints examples/paper/ID1.dl --expect left,straight,right` (the same verification
# of the paper's own constraints, without the compiler), paired and interleaved by hyperfine.
# Writes bench/out/translate_verify.json. RUNS=N (default 10) sets the runs per command.
set -euo pipefail
. "$(dirname "$0")/common.sh"
require_humanav
id1="Turn left at the next junction, then go straight, then turn right."
hyperfine --warmup 3 --runs "$runs" -N --export-json "$out_dir/translate_verify.json" \
  "$humanav translate '$id1'" \
  "$humanav verify --constraints $bench_root/examples/paper/ID1.dl --expect left,straight,right"
echo "machine: $(machine_line)"
echo "translate + verify of ID1, median: $(median_seconds "$out_dir/translate_verify.json" 0) s (cpu $(cpu_seconds "$out_dir/translate_verify.json" 0) s)"
echo "verify of examples/paper/ID1.dl, median: $(median_seconds "$out_dir/translate_verify.json" 1) s (cpu $(cpu_seconds "$out_dir/translate_verify.json" 1) s)"
