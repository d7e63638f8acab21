#!/usr/bin/env bash
# Issue 17: translate of a six-clause instruction as people give it (lights, a description, an
# approach, a stop), whole process with the reader, the lowering and the verification through the
# embedded solver, against its named peer `verify --constraints C --expect SEQ` of the same
# constraints (the verification without the reader), paired and interleaved by hyperfine.
# Writes bench/out/translate_directions.json. RUNS=N (default 10) sets the runs per command.
set -euo pipefail
. "$(dirname "$0")/common.sh"
require_humanav
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '{"step": 2, "feature": "traffic_light"}\n{"step": 3, "feature": "traffic_light"}\n' >"$work/lights.jsonl"
six="Head to the corner and take a right. Go through the next light, then hang a left at the second one, where the bank is on the corner. Take the next right, and stop in front of the pharmacy."
"$humanav" translate --scenario "$work/lights.jsonl" "$six" >"$work/six.dl"
seq=$(sed -n 's/^% humanav translate (built-in): //p' "$work/six.dl")
hyperfine --warmup 3 --runs "$runs" -N --export-json "$out_dir/translate_directions.json" \
  "$humanav translate --scenario $work/lights.jsonl '$six'" \
  "$humanav verify --constraints $work/six.dl --scenario $work/lights.jsonl --expect $seq"
echo "machine: $(machine_line)"
echo "expected sequence: $seq"
echo "translate (six clauses), median: $(median_seconds "$out_dir/translate_directions.json" 0) s (cpu $(cpu_seconds "$out_dir/translate_directions.json" 0) s)"
echo "verify of the same constraints, median: $(median_seconds "$out_dir/translate_directions.json" 1) s (cpu $(cpu_seconds "$out_dir/translate_directions.json" 1) s)"
