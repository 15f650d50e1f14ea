#!/usr/bin/env bash
# scripts/check-format.sh [--fix]: holds every tracked C and C++ source to .clang-format (120 columns). Without
# --fix it changes nothing and names each file that differs; with --fix it rewrites them in place. The version is
# pinned because clang-format's output changes between releases.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
formatter=clang-format-14
command -v "$formatter" >/dev/null || { echo "check-format: $formatter is missing (scripts/install-deps.sh installs it)" >&2; exit 2; }

if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -d '' sources < <(git ls-files -z -- '*.c' '*.h' '*.cpp' '*.hpp')
else
  mapfile -d '' sources < <(find core plugin_api plugins hosts firmware tests bench examples -type f \
    \( -name '*.c' -o -name '*.h' -o -name '*.cpp' -o -name '*.hpp' \) -print0)
fi

if [ "${1:-}" = "--fix" ]; then
  printf '%s\0' "${sources[@]}" | xargs -0 "$formatter" -i
  exit 0
fi
# clang-format reports each offending line as "FILE:LINE:COL: error: code should be clang-formatted".
mapfile -t differing < <(printf '%s\0' "${sources[@]}" |
  xargs -0 -n 32 -P "$(nproc)" "$formatter" --dry-run --Werror 2>&1 >/dev/null |
  sed -n 's/^\(.*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' | sort -u)
if [ ${#differing[@]} -gt 0 ]; then
  echo "check-format: ${#differing[@]} file(s) differ from .clang-format (scripts/check-format.sh --fix rewrites them):" >&2
  printf '  %s\n' "${differing[@]}" >&2
  exit 1
fi
echo "check-format: ${#sources[@]} sources follow .clang-format"
