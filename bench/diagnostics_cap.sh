#!/usr/bin/env bash
# Issue 16, item 3: `check` on a rule with 20 000 singleton variables (20 000 warnings), through
# the build before the diagnostics cap and the linear singleton check (BASE) and after (default
# build/humanav), alternating in one hyperfine run; with the time of the singleton check alone
# (--time-passes) and the lines printed.
# Usage: BASE=/path/to/old/humanav bench/diagnostics_cap.sh        Environment: RUNS (default 10).
set -euo pipefail
source "$(dirname "$0")/common.sh"
require_humanav
base=${BASE:?set BASE to the humanav binary built before the change}
rule=$out_dir/singletons-20000.lp
python3 -c "print('q :- p(' + ','.join('X%d' % i for i in range(20000)) + ').')" >"$rule"
json=$out_dir/diagnostics_cap.json
hyperfine --warmup 1 --runs "$runs" -i --export-json "$json" -n before "$base check $rule" -n after "$humanav check $rule" >/dev/null
pass_ms() { "$1" check --time-passes "$rule" 2>&1 >/dev/null | awk '$NF == "singleton-variable" { print $1 }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3fx", b / a }'; }
echo "| $(machine_line), load average $(cut -d' ' -f1 /proc/loadavg) | before | after | after/before |"
echo "|---|---|---|---|"
b=$(median_seconds "$json" 0); a=$(median_seconds "$json" 1)
echo "| \`check\` 20 000 singletons, median wall | ${b} s | ${a} s | $(ratio "$b" "$a") |"
b=$(cpu_seconds "$json" 0); a=$(cpu_seconds "$json" 1)
echo "| \`check\` 20 000 singletons, mean CPU | ${b} s | ${a} s | $(ratio "$b" "$a") |"
b=$(pass_ms "$base"); a=$(pass_ms "$humanav")
echo "| the singleton-variable check alone (--time-passes) | ${b} ms | ${a} ms | $(ratio "$b" "$a") |"
b=$("$base" check "$rule" | wc -l || true); a=$("$humanav" check "$rule" | wc -l || true)
echo "| lines printed | $b | $a | |"
