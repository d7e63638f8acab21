#!/usr/bin/env bash
# Installs what humanav needs on Debian bookworm and puts the clingo 5.4.1 headers into the build
# tree (never into git). Safe to run again: it skips what is already there.
# Usage: scripts/setup.sh [BUILD_DIR] [--fuzz] [--bench] [--lint]
#   --fuzz   clang and its sanitizer/libFuzzer runtimes (scripts/fuzz.sh)
#   --bench  hyperfine and GNU time (bench/*.sh)
#   --lint   clang-format and clang-tidy (scripts/lint.sh)
set -euo pipefail
build_dir=build
packages=(cmake ninja-build g++ antlr4 libantlr4-runtime-dev libfmt-dev libgtest-dev libgmock-dev
          libbenchmark-dev libcurl4-openssl-dev nlohmann-json3-dev gringo dpkg-dev xz-utils python3 ccache libabsl-dev
          clang-format)
for arg in "$@"; do
  case "$arg" in
    --fuzz) packages+=(clang libclang-rt-14-dev) ;;
    --bench) packages+=(hyperfine time) ;;
    --lint) packages+=(clang-format clang-tidy) ;;
    -*) echo "setup: unknown option $arg" >&2; exit 2 ;;
    *) build_dir=$arg ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
as_root() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  as_root apt-get update -qq
  DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -qq "${missing[@]}" >/dev/null
fi

# libclingo.so ships without headers; the headers of exactly that version are in Debian's gringo
# source package. They are fetched once per gringo version into a user cache and copied into each
# build tree, so extra build dirs (asan, fuzz) cost no download.
inc="$build_dir/_deps/clingo/include"
if [ ! -f "$inc/clingo.hh" ]; then
  mkdir -p "$inc"
  version=$(dpkg-query -W -f='${Version}' gringo)
  cache="${XDG_CACHE_HOME:-$HOME/.cache}/humanav/clingo-headers-$version"
  if [ ! -f "$cache/clingo.hh" ]; then
    # Enable deb-src by copying the machine's own apt source entry (no host is named).
    src_list=/etc/apt/sources.list.d/humanav-deb-src.sources
    if ! apt-get source --download-only --print-uris gringo >/dev/null 2>&1; then
      if [ -f /etc/apt/sources.list.d/debian.sources ]; then
        sed 's/^Types: deb$/Types: deb-src/' /etc/apt/sources.list.d/debian.sources | as_root tee "$src_list" >/dev/null
      elif [ -f /etc/apt/sources.list ]; then
        grep '^deb ' /etc/apt/sources.list | sed 's/^deb /deb-src /' | as_root tee /etc/apt/sources.list.d/humanav-deb-src.list >/dev/null
      fi
      as_root apt-get update -qq
    fi
    tmp=$(mktemp -d)
    trap 'rm -rf "$tmp"' EXIT
    (cd "$tmp" && { apt-get source --download-only "gringo=$version" >/dev/null 2>&1 || apt-get source --download-only gringo >/dev/null; })
    orig=$(ls "$tmp"/gringo_*.orig.tar.* | head -n1)
    tar -xf "$orig" -C "$tmp" --wildcards '*/libclingo/clingo.h' '*/libclingo/clingo.hh'
    mkdir -p "$cache"
    cp "$tmp"/*/libclingo/clingo.h "$tmp"/*/libclingo/clingo.hh "$cache/"
  fi
  cp "$cache/clingo.h" "$cache/clingo.hh" "$inc/"
  echo "setup: clingo headers in $inc"
fi
