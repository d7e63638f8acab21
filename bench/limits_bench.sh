#!/usr/bin/env bash
# Issue 6 benchmark: what the supervised child (fork, limits, progress messages) costs `verify` of the
# paper's ID1 and a `drive` event, against the binary of the commit before the limits (BASE) and the
# same binary with --no-isolation, paired and interleaved: ROUNDS rounds, each running the three
# variants RUNS times with hyperfine, the order rotated every round; medians over all rounds.
# A drive event is the slope between a drive of 1 event and one of 41 events (the same event
# repeated), so that start-up cancels out.
# Usage: BASE=/tmp/base-limits/build/humanav bench/limits_bench.sh
#   (git worktree add /tmp/base-limits 368ea1d && cd /tmp/base-limits && scripts/build.sh)
# Environment: BUILD_DIR or HUMANAV, BASE, RUNS (default 10), ROUNDS (default 5).
set -euo pipefail
source "$(dirname "$0")/common.sh"
require_humanav
base=${BASE:?set BASE to a humanav binary built from commit 368ea1d}
rounds=${ROUNDS:-5}
paper=$bench_root/examples/paper
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo '{"step": 1, "junction": "intersection"}' >"$work/events1.jsonl"
for _ in $(seq 41); do echo '{"step": 1, "junction": "intersection"}'; done >"$work/events41.jsonl"

verify="verify --constraints $paper/ID1.dl --expect left,straight,right"
drive1="drive --constraints $paper/ID1.dl --events $work/events1.jsonl"
drive41="drive --constraints $paper/ID1.dl --events $work/events41.jsonl"
# The three variants of one command line: before the change, isolated (the default), in-process.
variants() { printf '%s\n' "base|$base $1" "isolated|$humanav $1" "in-process|$humanav $1 --no-isolation"; }

# measure NAME CMDLINE: ROUNDS rounds of hyperfine, rotated; appends "variant seconds" per run to
# NAME.samples (wall time) and "variant seconds" per round to NAME.cpu (mean user+system CPU of the
# round, children included: less sensitive than wall time to a loaded machine).
measure() {
  local name=$1 line=$2 round
  : >"$work/$name.samples"
  : >"$work/$name.cpu"
  for round in $(seq "$rounds"); do
    mapfile -t all < <(variants "$line")
    local shift=$((round % 3)) args=()
    for i in 0 1 2; do
      IFS='|' read -r label cmd <<<"${all[$(((i + shift) % 3))]}"
      args+=(-n "$label" "$cmd")
    done
    hyperfine -N --warmup 2 --runs "$runs" --export-json "$work/$name.$round.json" "${args[@]}" >/dev/null
    python3 -c '
import json, sys
for r in json.load(open(sys.argv[1]))["results"]:
    for t in r["times"]:
        print(r["command"], t)' "$work/$name.$round.json" >>"$work/$name.samples"
    python3 -c '
import json, sys
for r in json.load(open(sys.argv[1]))["results"]:
    print(r["command"], r["user"] + r["system"])' "$work/$name.$round.json" >>"$work/$name.cpu"
  done
}

median() { # FILE VARIANT -> median seconds
  awk -v v="$2" '$1 == v { print $2 }' "$1" | sort -g | awk '{ a[NR] = $1 } END { printf "%.5f", (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'
}

"$humanav" $verify >/dev/null && "$base" $verify >/dev/null
measure verify "$verify"
measure drive1 "$drive1"
measure drive41 "$drive41"

echo "Machine: $(machine_line); load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "$rounds rounds x $runs runs per variant, interleaved; wall: median of all runs; CPU (user+system,"
echo "children included): median over the rounds of each round's mean"
echo
echo "| | base (368ea1d) wall / CPU | isolated (default) wall / CPU | --no-isolation wall / CPU |"
echo "|---|---|---|---|"
row() { # LABEL NAME
  printf '| %s |' "$1"
  for v in base isolated in-process; do
    printf ' %.2f / %.2f ms |' "$(echo "$(median "$work/$2.samples" "$v") * 1000" | bc -l)" \
      "$(echo "$(median "$work/$2.cpu" "$v") * 1000" | bc -l)"
  done
  echo
}
row "verify ID1 (whole process)" verify
row "drive, 1 event (whole process)" drive1
row "drive, 41 events (whole process)" drive41
printf '| one drive event ((41 - 1 events) / 40) |'
for v in base isolated in-process; do
  a=$(median "$work/drive1.samples" "$v"); b=$(median "$work/drive41.samples" "$v")
  c=$(median "$work/drive1.cpu" "$v"); d=$(median "$work/drive41.cpu" "$v")
  printf ' %.3f / %.3f ms |' "$(echo "($b - $a) * 1000 / 40" | bc -l)" "$(echo "($d - $c) * 1000 / 40" | bc -l)"
done
echo
