#!/usr/bin/env bash
# Every C++ source of ours is formatted as .clang-format says (the same file list as
# scripts/lint.sh). Fails with the files and the first differences; fix with
#   clang-format -i FILE...   (or scripts/lint.sh --format-only to see them all)
# Exit 77 (ctest skip) when clang-format is absent: scripts/setup.sh installs it, so CI has it.
set -uo pipefail
cd "${1:?usage: clang_format.sh SOURCE_DIR}"
if ! command -v clang-format >/dev/null 2>&1; then
  echo "skipped: clang-format is not installed (scripts/setup.sh installs it)"
  exit 77
fi
mapfile -t files < <(find ir grammar frontend kb backend solver planner passes llm cli bench tests \
  \( -name '*.h' -o -name '*.cc' \) -not -path '*/build*' 2>/dev/null | sort)
out=$(clang-format --dry-run --Werror "${files[@]}" 2>&1)
if [ -n "$out" ]; then
  echo "$out" | grep -o '^[^:]*\.\(cc\|h\)' | sort -u | sed 's/^/not formatted: /'
  echo "$out" | head -40
  echo "fix: clang-format -i on the files above"
  exit 1
fi
echo "clang-format: ${#files[@]} files formatted"
