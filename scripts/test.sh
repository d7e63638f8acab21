#!/usr/bin/env bash
# Sets up, builds everything (tests included) and runs the whole test suite with ctest.
# Usage: scripts/test.sh [extra cmake arguments...]
# Environment: BUILD_DIR (default build), BUILD_TYPE (default Release), JOBS (default 2),
#              CTEST_ARGS (extra ctest arguments, e.g. "-L unit" or "-R conformance").
# The longest tests start first: ctest orders by the cost data of earlier runs in the build dir; a
# fresh build dir starts from tests/ctest-costs.txt (seconds per test, measured; refresh it with
# build/Testing/Temporary/CTestCostData.txt, without the failed list after '---').
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
scripts/build.sh -DHUMANAV_TESTS=ON "$@"
costs=$build_dir/Testing/Temporary/CTestCostData.txt
if [ ! -f "$costs" ]; then
  mkdir -p "$(dirname "$costs")"
  cp tests/ctest-costs.txt "$costs"
fi
# --timeout is a hang detector for tests that set no TIMEOUT of their own, not a timing assertion.
# shellcheck disable=SC2086
ctest --test-dir "$build_dir" --output-on-failure --no-tests=error --timeout 1500 -j "${JOBS:-2}" ${CTEST_ARGS:-}
