#!/usr/bin/env bash
# The long round-trip fuzz run: generated programs emitted for clingo and through DLV and back,
# solved by the clingo binary before and after (tests/conformance/roundtrip_fuzz.py; ctest runs
# seeds 0..299). Usage: scripts/fuzz-roundtrip.sh [COUNT [FIRST]]   (default 20000 from 1000)
# Every mismatch it finds becomes a golden case under tests/golden/semantics/.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${BUILD_DIR:-build}"
COUNT="${1:-20000}"
FIRST="${2:-1000}"
[[ -x "$BUILD_DIR/humanav" ]] || scripts/build.sh
exec python3 tests/conformance/roundtrip_fuzz.py --humanav "$BUILD_DIR/humanav" --clingo "${CLINGO:-clingo}" \
  --seeds "$FIRST:$COUNT" --jobs "${JOBS:-2}" --keep-going
