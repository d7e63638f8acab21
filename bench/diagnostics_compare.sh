#!/usr/bin/env bash
# Proves that a performance change kept the diagnostics: runs `check --format json` (and its exit
# status) through two builds of humanav on every corpus file and on edge cases of the checks'
# fast paths and caps, and reports every file where the two differ. BASE is the build before the
# change, NEW the build after (default build/humanav).
#
#   corpora  tests/golden (every .lp .dl .md .asp), /usr/share/doc/gringo/examples (.lp),
#            /work/shared/corpora/dlv2-parser (.asp, also with --from dlv2), when present
#   modes    no flags everywhere; --kb builtin (the solver-backed checks and sort-mismatch) on
#            tests/golden and the edge cases (the other corpora are not driving rules, and some
#            of them ground for minutes against the handbook)
#   edges    generated here: more than 200 distinct duplicate facts (which 200 are listed),
#            contradictions past the 100 000-fact index, spacing variants, pools, negations
#
# Usage: BASE=/path/to/old/humanav bench/diagnostics_compare.sh      Exit 1 when any output differs.
# Environment: CORPORA, KB_CORPORA (space-separated directories, override the lists above), JOBS
# (default 2).
set -euo pipefail
source "$(dirname "$0")/common.sh"
require_humanav
jobs=${JOBS:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Copies: a rebuild during the run must not mix two versions into one side.
cp "${BASE:?set BASE to the humanav binary built before the change}" "$work/base"
cp "$humanav" "$work/new"
base=$work/base
new=$work/new

# ---------------------------------------------------------------- edge cases
edges=$work/edges
mkdir -p "$edges"
awk 'BEGIN { for (k = 1; k <= 300; k++) printf "d(%d).\nd( %d ).\n", k, k }' >"$edges/dup-300.lp"
awk 'BEGIN { for (k = 1; k <= 120000; k++) printf "e(%d,\"n%d\").\n", k, k;
             print ":- e(5,\"n5\")."; print ":- e(110000,\"n110000\")."; print "-e(7,\"n7\")."; print "-e(115000,\"n115000\")." }' \
  >"$edges/past-index.lp"
cat >"$edges/contradictions.lp" <<'EOF'
p(1). -p(1). :- q(a). q(a). q( a ). :- not r(f(1,"x")). :- r(f(1,"x")). r(f(1, "x")).
s(1;2). :- s(2). -t. t. u(#sup). :- u(#sup). v(-1). :- v(-1). w((1,2)). :- w((1,2)).
x(1+2). :- x(3). y("a\"b"). :- y("a\"b"). z(a). z(a) :- b. z(a) :- b. :- z(a), b. :- b, z(a).
EOF
cat >"$edges/rules.lp" <<'EOF'
a(X) :- b(X), not c(X). a(Y) :- not c(Y), b(Y). :~ b(X). [X@1, X] :~ b(Y). [Y@1, Y]
1 { f(X) : b(X) } 2 :- g. 1 { f(Y) : b(Y) } 2 :- g. h :- #count{ X : b(X) } >= 2. h :- 2 <= #count{ Y : b(Y) }.
undefined_predicat(X) :- b(X), undefined_predicate(X). go_straight(1) :- cross_straight(1).
EOF
awk 'BEGIN { for (k = 1; k <= 800; k++) printf "q%d(X) :- r%d(X), s(X).\n", k, k; print ":- q1(X), r0(X)." }' >"$edges/many-predicates.lp"

# ---------------------------------------------------------------- the file list
list=$work/list
: >"$list"
add() { # MODE-FLAGS FILE...
  local flags=$1
  shift
  for f in "$@"; do printf '%s\t%s\n' "$flags" "$f" >>"$list"; done
}
corpora=${CORPORA:-"$bench_root/tests/golden /usr/share/doc/gringo/examples /work/shared/corpora/dlv2-parser $edges"}
kb_corpora=${KB_CORPORA:-"$bench_root/tests/golden $edges"}
for dir in $corpora; do
  if [ ! -d "$dir" ]; then
    echo "diagnostics_compare: skipping $dir (absent)" >&2
    continue
  fi
  mapfile -t files < <(find "$dir" -type f \( -name '*.lp' -o -name '*.dl' -o -name '*.md' -o -name '*.asp' \) | sort)
  add "-" "${files[@]}"
  case " $kb_corpora " in *" $dir "*) add "--kb builtin" "${files[@]}" ;; esac
  mapfile -t asp < <(printf '%s\n' "${files[@]}" | grep '\.asp$' || true)
  [ ${#asp[@]} -eq 0 ] || add "--from dlv2" "${asp[@]}"
done

# ---------------------------------------------------------------- run both builds
compare_one() { # FLAGS FILE: prints a line when the builds differ
  local flags=$1 file=$2 a b
  [ "$flags" = "-" ] && flags=""
  # shellcheck disable=SC2086
  a=$(cd "$(dirname "$file")" && timeout 60 "$BASE_BIN" check --format json $flags "$(basename "$file")" 2>&1; echo "exit $?")
  # shellcheck disable=SC2086
  b=$(cd "$(dirname "$file")" && timeout 60 "$NEW_BIN" check --format json $flags "$(basename "$file")" 2>&1; echo "exit $?")
  if [ "$a" != "$b" ]; then
    echo "DIFFERS: check $flags $file"
    diff <(echo "$a") <(echo "$b") | head -20
  fi
}
export -f compare_one
export BASE_BIN=$base NEW_BIN=$new
total=$(wc -l <"$list")
report=$work/report
tr '\t' '\n' <"$list" | tr '\n' '\0' | xargs -0 -n 2 -P "$jobs" bash -c 'compare_one "$1" "$2"' _ >"$report"
differing=$(grep -c '^DIFFERS' "$report" || true)
cat "$report"
echo "diagnostics_compare: $total runs ($(cut -f2 "$list" | sort -u | wc -l) files), $differing differ"
[ "$differing" -eq 0 ]
