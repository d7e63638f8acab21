#!/usr/bin/env bash
# Style and static checks on our own sources (never on generated ANTLR code or fetched headers).
# Usage: scripts/lint.sh [--format-only] [FILE...]
#   Without FILE: every *.h / *.cc of the repository outside build dirs.
#   clang-tidy needs a configured build dir with compile_commands.json: LINT_BUILD_DIR (default build).
# Exits non-zero when clang-format would change a file or clang-tidy reports anything.
set -euo pipefail
cd "$(dirname "$0")/.."
format_only=false
files=()
for arg in "$@"; do
  case "$arg" in
    --format-only) format_only=true ;;
    *) files+=("$arg") ;;
  esac
done
if [ ${#files[@]} -eq 0 ]; then
  mapfile -t files < <(find ir grammar frontend kb backend solver planner passes llm cli bench tests \
    \( -name '*.h' -o -name '*.cc' \) -not -path '*/build*' 2>/dev/null | sort)
fi
scripts/setup.sh "${LINT_BUILD_DIR:-build}" --lint >/dev/null
status=0
echo "lint: clang-format on ${#files[@]} files"
clang-format --dry-run --Werror "${files[@]}" || status=1
if ! $format_only; then
  build_dir=${LINT_BUILD_DIR:-build}
  if [ ! -f "$build_dir/compile_commands.json" ]; then
    echo "lint: $build_dir/compile_commands.json missing; run scripts/build.sh first" >&2
    exit 2
  fi
  sources=()
  # Only files the build compiles (the fuzz target, say, is not in a normal build).
  for f in "${files[@]}"; do
    if [[ "$f" == *.cc ]] && grep -q "\"file\": \"$PWD/$f\"" "$build_dir/compile_commands.json"; then
      sources+=("$f")
    fi
  done
  echo "lint: clang-tidy on ${#sources[@]} files"
  for f in "${sources[@]}"; do
    clang-tidy --quiet -p "$build_dir" "$f" 2>/dev/null || status=1
  done
fi
exit $status
