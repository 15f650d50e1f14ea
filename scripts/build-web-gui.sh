#!/usr/bin/env bash
# Builds the web GUI (hosts/web-gui) into OUT: installs the locked npm packages into WORK (npm ci, once per lockfile)
# and bundles them with esbuild. When npm or its registry is out of reach the GUI is skipped, not the build: OUT then
# holds SKIPPED with the reason, which graspd and `grasp view` report. A bundling error is a bug and fails the build.
# Usage: build-web-gui.sh SOURCE_DIR WORK_DIR OUT_DIR
set -uo pipefail
src="$1" work="$2" out="$3"
mkdir -p "$work" "$out"

skip() {
  rm -f "$out"/*
  echo "$1" > "$out/SKIPPED"
  echo "web GUI skipped: $1 (the C++ build goes on; graspd and grasp view say the GUI is missing)"
  exit 0
}

command -v npm >/dev/null && command -v node >/dev/null || skip "npm and node are not installed"
if ! cmp -s "$src/package-lock.json" "$work/node_modules/.grasp-lock" 2>/dev/null; then
  cp "$src/package.json" "$src/package-lock.json" "$work/"
  if ! (cd "$work" && npm ci --no-audit --no-fund --loglevel=error --fetch-retries=1 --fetch-timeout=30000 \
          > "$work/npm-ci.log" 2>&1); then
    skip "npm ci failed (is the npm registry reachable? $(tail -n 1 "$work/npm-ci.log"))"
  fi
  cp "$src/package-lock.json" "$work/node_modules/.grasp-lock"
fi
rm -f "$out/SKIPPED"
exec node "$src/build.mjs" "$src" "$work/node_modules" "$out"
