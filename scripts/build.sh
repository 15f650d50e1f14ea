#!/usr/bin/env bash
# scripts/build.sh DIR [--target TARGET] [CMAKE ARGS...]: configures and builds the project into DIR (warnings are
# errors), everything or only TARGET. The run and test commands share it, so they share build trees and ccache.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dir="$1"
shift
target=()
if [ "${1:-}" = "--target" ]; then
  target=(--target "$2")
  shift 2
fi
# The cache lives in the user's cache folder, not the clone, so that a fresh clone on the same machine reuses what
# earlier builds compiled (CI clones afresh every run).
export CCACHE_DIR="${CCACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/ccache}"
# Paths inside the clone are hashed relative to it, so a clone in another folder hits the same entries.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-true}"
cmake -S "$root" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRASP_WERROR=ON "$@" >/dev/null
cmake --build "$dir" --parallel "$(nproc)" "${target[@]}"
