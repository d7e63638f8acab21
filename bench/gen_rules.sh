#!/usr/bin/env bash
# Writes N statements of the rule-heavy kind of parse_bench.cc's BM_ParseRules (a rule with an
# aggregate and arithmetic, a bounded choice with conditions, a weak constraint), cycling.
# Usage: bench/gen_rules.sh [N] [OUT]    (defaults: 20000, bench/out/rules_N.lp)
set -euo pipefail
cd "$(dirname "$0")/.."
count=${1:-20000}
out=${2:-bench/out/rules_$count.lp}
mkdir -p "$(dirname "$out")"
if [ ! -s "$out" ]; then
  awk -v n="$count" 'BEGIN {
    for (k = 1; k <= n; k++) {
      if (k % 3 == 1) printf "p%d(X,Y) :- q(X), r(Y,Z), not s(Z), X+1 < Y*2, #count{ W : t(W,X) } >= %d.\n", k, k
      else if (k % 3 == 2) printf "1 { c%d(X) : d(X), not e(X) ; f%d } 2 :- g(%d..10).\n", k, k, k % 10
      else printf ":~ h(X,%d). [X@1, %d]\n", k, k
    }
  }' > "$out"
fi
echo "$out"
