#!/usr/bin/env bash
# Issue 11 benchmark: `humanav eval` over 1 000 recorded replies, --jobs 1 against --jobs 2 (paired,
# interleaved runs in the same session). The replies are generated here, into bench/out
# (never committed): 250 "models" x the 4 instructions of tests/data/paper-suite.tsv, each model a
# copy of one of the fixture folders of tests/data/replies (written for tests, see its README), so
# the mix is 1/3 correct, 1/3 repairable, 1/3 broken (and 1/12 missing: fixture-broken has no ID3).
# Prints replies per second (median) and the speed-up from 1 to 2 workers.
# Usage: bench/eval_bench.sh [MODELS]    Environment: BUILD_DIR or HUMANAV, RUNS (default 3).
set -euo pipefail
source "$(dirname "$0")/common.sh"
require_humanav
runs=${RUNS:-3}
models=${1:-250}
suite=$bench_root/tests/data/paper-suite.tsv
fixtures=(fixture-good fixture-fixable fixture-broken)
dir=$out_dir/eval-replies
rm -rf "$dir"
for ((m = 0; m < models; m++)); do
  name=$(printf 'm%04d' "$m")
  cp -r "$bench_root/tests/data/replies/${fixtures[m % 3]}" "$dir/$name" 2>/dev/null ||
    { mkdir -p "$dir"; cp -r "$bench_root/tests/data/replies/${fixtures[m % 3]}" "$dir/$name"; }
done
replies=$((models * 4))
files=$(find "$dir" -type f | wc -l)
echo "generated $files reply files for $replies rows in $dir"

# RUNS rounds; each round runs --jobs 1 then --jobs 2 (so a change in the machine's load hits both).
times=$out_dir/eval_bench.times
: >"$times"
for ((r = 1; r <= runs; r++)); do
  for j in 1 2; do
    /usr/bin/time -f "$j %e %U %S" -a -o "$times" \
      "$humanav" eval "$suite" --responses "$dir" --format csv --jobs "$j" >"$out_dir/eval-jobs$j.csv"
  done
done
# Both wrote every row, and the same rows.
rows=$(($(wc -l <"$out_dir/eval-jobs1.csv") - 1))
[ "$rows" = "$replies" ] || { echo "bench: eval wrote $rows rows, wanted $replies" >&2; exit 1; }
cmp -s "$out_dir/eval-jobs1.csv" "$out_dir/eval-jobs2.csv" || { echo "bench: --jobs 1 and 2 differ" >&2; exit 1; }
median() { awk -v j="$1" -v c="$2" '$1 == j { print $c }' "$times" | sort -n | awk '{ v[NR] = $1 } END { printf "%.2f", v[int((NR + 1) / 2)] }'; }
cpu() { awk -v j="$1" '$1 == j { s += $3 + $4; n++ } END { printf "%.2f", s / n }' "$times"; }
one=$(median 1 2)
two=$(median 2 2)
one_cpu=$(cpu 1)
two_cpu=$(cpu 2)
{
  echo "| \`eval\` over $replies replies ($files files) | median wall | replies/s | mean CPU (user+sys) |"
  echo "|---|---|---|---|"
  echo "| \`--jobs 1\` | ${one} s | $(awk -v r="$replies" -v t="$one" 'BEGIN { printf "%.0f", r / t }') | ${one_cpu} s |"
  echo "| \`--jobs 2\` | ${two} s | $(awk -v r="$replies" -v t="$two" 'BEGIN { printf "%.0f", r / t }') | ${two_cpu} s |"
  echo "| speed-up 1 → 2 workers | $(awk -v a="$one" -v b="$two" 'BEGIN { printf "%.2fx", a / b }') | | |"
  echo
  echo "Median of $runs interleaved rounds (GNU time; CPU is the mean user+sys of all processes, workers included); load average $(cut -d' ' -f1-3 /proc/loadavg); $(machine_line)."
} | tee "$out_dir/eval_bench.md"
