#!/usr/bin/env bash
# Style and static checks on our own sources (never on generated ANTLR code or fetched headers).
# Usage: scripts/lint.sh [--format-only | --tidy-only] [FILE|DIR...]
#   Without FILE: every *.h / *.cc of the repository outside build dirs; a DIR stands for its files.
#   clang-tidy runs on the .cc files the build compiles (headers through HeaderFilterRegex), LINT_JOBS
#   at a time (default: the number of cores); it needs a configured and built build dir (its
#   compile_commands.json and the generated ANTLR headers): LINT_BUILD_DIR (default build).
# Exits non-zero when clang-format would change a file or clang-tidy reports anything.
set -euo pipefail
cd "$(dirname "$0")/.."
format=true
tidy=true
files=()
for arg in "$@"; do
  case "$arg" in
    --format-only) tidy=false ;;
    --tidy-only) format=false ;;
    -*) echo "lint: unknown option $arg" >&2; exit 2 ;;
    *) if [ -d "$arg" ]; then
         mapfile -t -O ${#files[@]} files < <(find "$arg" \( -name '*.h' -o -name '*.cc' \) -not -path '*/build*' | sort)
       else
         files+=("$arg")
       fi ;;
  esac
done
if [ ${#files[@]} -eq 0 ]; then
  mapfile -t files < <(find ir grammar frontend kb backend solver planner passes llm cli bench tests \
    \( -name '*.h' -o -name '*.cc' \) -not -path '*/build*' 2>/dev/null | sort)
fi
build_dir=${LINT_BUILD_DIR:-build}
scripts/setup.sh "$build_dir" --lint >/dev/null
status=0
if $format; then
  echo "lint: clang-format on ${#files[@]} files"
  clang-format --dry-run --Werror "${files[@]}" || status=1
fi
if $tidy; then
  if [ ! -f "$build_dir/compile_commands.json" ]; then
    echo "lint: $build_dir/compile_commands.json missing; run scripts/build.sh first" >&2
    exit 2
  fi
  sources=()
  # Only files the build compiles (the fuzz targets, say, are not in a normal build).
  for f in "${files[@]}"; do
    if [[ "$f" == *.cc ]] && grep -q "\"file\": \"$PWD/$f\"" "$build_dir/compile_commands.json"; then
      sources+=("$f")
    fi
  done
  jobs=${LINT_JOBS:-$(nproc)}
  echo "lint: clang-tidy on ${#sources[@]} files, $jobs at a time"
  log=$(mktemp)
  trap 'rm -f "$log"' EXIT
  # One file: clang-tidy's findings in our own files (every one an error: WarningsAsErrors). Those
  # outside the checkout or in a build dir (generated code) are dropped: clang 14 cannot compile one header of Debian's ANTLR 4.9 runtime
  # (misc/InterpreterDataReader.h, a const member without initialiser, which GCC accepts) and says so
  # as clang-diagnostic-error in every file that includes antlr4-runtime.h; the rest of such a file
  # is still analysed. Its count of suppressed warnings (on stderr) is dropped too.
  tidy_one() {
    local out rc=0
    out=$(clang-tidy --quiet -p "$LINT_BUILD" "$1" 2>/dev/null) || rc=$?
    local ours
    ours=$(printf '%s\n' "$out" | awk -v root="$LINT_ROOT/" '
      /^[^ ].*:[0-9]+:[0-9]+: (warning|error): / { keep = index($0, root) == 1 && substr($0, length(root) + 1, 5) != "build" }
      keep')
    if [ -n "$ours" ]; then
      printf '%s\n' "$ours"
    elif [ $rc -ne 0 ] && ! printf '%s\n' "$out" | grep -q -E '^[^ ].*:[0-9]+:[0-9]+: error: '; then
      echo "lint: clang-tidy failed on $1 (exit $rc)"
    fi
  }
  export -f tidy_one
  export LINT_BUILD="$build_dir" LINT_ROOT="$PWD"
  if [ ${#sources[@]} -gt 0 ]; then
    printf '%s\0' "${sources[@]}" | xargs -0 -n 1 -P "$jobs" bash -c 'tidy_one "$0"' >"$log"
  fi
  if [ -s "$log" ]; then
    cat "$log"
    echo "lint: clang-tidy: $(grep -E '^[^ ].*:[0-9]+:[0-9]+: (warning|error): ' "$log" | sort -u | wc -l) findings" >&2
    status=1
  fi
fi
exit $status
