#!/usr/bin/env bash
# Sets up the machine (Debian packages, clingo headers) and builds humanav into build/ with Ninja.
# Usage: scripts/build.sh [extra cmake arguments...]
# Environment: BUILD_DIR (default build), BUILD_TYPE (default Release), JOBS (default: ninja's choice).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
scripts/setup.sh "$build_dir"
# ccache (installed by setup.sh): hash paths relative to the checkout, so worktrees share objects.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD} CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-true}
# Release at -O2: GCC 12's -O3 inlining raises false -Wrestrict warnings in std::string (GCC bug
# 105329), which -Werror would turn into build failures.
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" "$@"
ninja -C "$build_dir" ${JOBS:+-j "$JOBS"}
