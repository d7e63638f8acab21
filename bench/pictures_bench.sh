#!/usr/bin/env bash
# Issue 18: `plan --format svg` against its named peer `plan --format json`, whole process, paired
# and interleaved by hyperfine: the paper's ID1 (8 plans) and ID1 over 6 junctions (the first 1000
# answer sets: the drawing's share grows with the plans). Writes bench/out/pictures.json.
# RUNS=N (default 10) sets the runs per command.
set -euo pipefail
. "$(dirname "$0")/common.sh"
require_humanav
id1=$bench_root/examples/paper/ID1.dl
hyperfine --warmup 3 --runs "$runs" -N --export-json "$out_dir/pictures.json" \
  "$humanav plan --constraints $id1 --format json" \
  "$humanav plan --constraints $id1 --format svg" \
  "$humanav plan --constraints $id1 --horizon 6 --format json" \
  "$humanav plan --constraints $id1 --horizon 6 --format svg"
echo "machine: $(machine_line)"
for pair in "0 1 ID1" "2 3 ID1 --horizon 6"; do
  set -- $pair
  json=$(median_seconds "$out_dir/pictures.json" "$1")
  svg=$(median_seconds "$out_dir/pictures.json" "$2")
  shift 2
  echo "$*: json $json s, svg $svg s, svg/json $(python3 -c "print('%.3f' % ($svg / $json))")"
done
