#!/usr/bin/env bash
# The test command: installs what is missing, builds warning-free (-Werror) and runs every test, then does the
# same under AddressSanitizer + UndefinedBehaviorSanitizer. Build trees: build/ and build-asan/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
scripts/install-deps.sh

export CTEST_OUTPUT_ON_FAILURE=1
# Leaks fail the sanitizer run; a plugin's misbehaviour under test is contained in child processes.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}"

run_suite() {
  scripts/build.sh "$@"
  ctest --test-dir "$1" --parallel "$(nproc)" --timeout 900
}

echo "== build and test"
run_suite build
echo "== build and test under AddressSanitizer + UndefinedBehaviorSanitizer"
run_suite build-asan -DGRASP_SANITIZE=ON
echo "== fuzz the handler-tool protocol decoder (libFuzzer) from its corpus"
scripts/fuzz.sh
