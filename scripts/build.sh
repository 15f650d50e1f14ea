#!/usr/bin/env bash
# scripts/build.sh DIR [CMAKE ARGS...]: configures and builds the project into DIR (warnings are errors).
# The run and test commands share it, so they share build trees and ccache.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dir="$1"
shift
export CCACHE_DIR="${CCACHE_DIR:-$root/.cache/ccache}"
cmake -S "$root" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRASP_WERROR=ON "$@" >/dev/null
cmake --build "$dir" --parallel "$(nproc)"
