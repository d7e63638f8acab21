#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) into build-fuzz and runs each for a bounded
# time: the parser (ASP and LLM replies) for SECONDS, then the scenario JSON lines, the drive event
# stream and the --expect notation for SECONDS/3 each (2 x SECONDS in all: 120 s in CI). A crash, a
# leak, a sanitizer report or a hang makes this script fail; the input that caused it is left in
# fuzz-out/crashes/ (git-ignored) for `build-fuzz/.../humanav_<target>_fuzz FILE`.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]   (default 60; targets: parser scenario events expect)
# Environment: FUZZ_BUILD_DIR (default build-fuzz), JOBS (ninja jobs).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(parser scenario events expect)
build_dir=${FUZZ_BUILD_DIR:-build-fuzz}
scripts/setup.sh "$build_dir" --fuzz
# clang rejects one inline constructor in Debian's ANTLR 4.9 runtime headers (InterpreterData() {}
# default-constructs a Vocabulary whose const members have no initialiser; g++ lets it pass). The
# fuzz build reads a copy of the headers, in its own build tree, with that constructor defaulted.
antlr_include=$PWD/$build_dir/_deps/antlr4-runtime
if [ ! -f "$antlr_include/antlr4-runtime.h" ]; then
  rm -rf "$antlr_include"
  cp -r /usr/include/antlr4-runtime "$antlr_include"
  sed -i 's|InterpreterData() {}; // For invalid content.|InterpreterData() = default;  // patched for clang (scripts/fuzz.sh)|' \
    "$antlr_include/misc/InterpreterDataReader.h"
fi
# The libraries get coverage instrumentation (fuzzer-no-link) and the sanitizers; only the fuzz
# targets link libFuzzer's main (frontend/fuzz/ and planner/fuzz/CMakeLists.txt).
CC=clang CXX=clang++ cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DHUMANAV_FUZZ=ON -DHUMANAV_SANITIZE=ON -DHUMANAV_TESTS=OFF -DHUMANAV_BENCH=OFF \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link" -DANTLR4_INCLUDE="$antlr_include"
# shellcheck disable=SC2046
ninja -C "$build_dir" ${JOBS:+-j "$JOBS"} $(printf 'humanav_%s_fuzz ' "${targets[@]}")
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
for target in "${targets[@]}"; do
  case $target in
    parser) binary=$build_dir/frontend/fuzz/humanav_parser_fuzz; seeds=frontend/fuzz/seeds; time=$seconds
            extra=(-dict=frontend/fuzz/asp.dict) ;;
    scenario|events|expect) binary=$build_dir/planner/fuzz/humanav_${target}_fuzz; seeds=planner/fuzz/seeds
            time=$(( seconds / 3 > 0 ? seconds / 3 : 1 )); extra=() ;;
    *) echo "fuzz: unknown target '$target'" >&2; exit 2 ;;
  esac
  mkdir -p "fuzz-out/$target" fuzz-out/crashes
  # New interesting inputs go to fuzz-out/TARGET; the committed seeds are only read.
  "$binary" -max_total_time="$time" -max_len=4096 -timeout=10 -rss_limit_mb=2048 "${extra[@]}" \
    -artifact_prefix="fuzz-out/crashes/$target-" -print_final_stats=1 "fuzz-out/$target" "$seeds"
  echo "fuzz: $target: no crash in ${time}s"
done
