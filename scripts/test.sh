#!/usr/bin/env bash
# The test command: installs what is missing, builds warning-free (-Werror) and runs every test, then does the
# same under AddressSanitizer + UndefinedBehaviorSanitizer, then fuzzes every reader of outside input (libFuzzer,
# FUZZ_RUNS inputs each from a fixed seed, so the same on every run; docs/fuzzing.md). Build trees: build/, build-asan/ and build-fuzz/. Each phase's wall time is
# printed at the end (and when a phase fails), so a slow CI run says where
# its time went.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

phases=()
phase_started=0
current_phase=""
begin_phase() {
  end_phase
  current_phase="$1"
  phase_started=$SECONDS
  echo "== $1"
}
end_phase() {
  [ -n "$current_phase" ] && phases+=("$(printf '%6d s  %s' $((SECONDS - phase_started)) "$current_phase")")
  current_phase=""
}
report_phases() {
  local status=$?
  end_phase
  echo "== wall time per phase"
  printf '%s\n' "${phases[@]}"
  printf '%6d s  in all\n' "$SECONDS"
  return $status
}
trap report_phases EXIT

begin_phase "install the Debian packages that are missing"
scripts/install-deps.sh

export CTEST_OUTPUT_ON_FAILURE=1
# Leaks fail the sanitizer run; a plugin's misbehaviour under test is contained in child processes.
# GCC 12's __tls_get_addr interceptor can take a dlopen'd plugin's TLS block for a glibc 2.19 one and
# hand LeakSanitizer a bogus range, which kills its tracer at exit (docs/decisions/0029).
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:intercept_tls_get_addr=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}"

begin_phase "check the sources' layout (.clang-format)"
scripts/check-format.sh
begin_phase "build"
scripts/build.sh build
begin_phase "test"
ctest --test-dir build --parallel "$(nproc)" --timeout 900
begin_phase "build under AddressSanitizer + UndefinedBehaviorSanitizer"
scripts/build.sh build-asan -DGRASP_SANITIZE=ON -DGRASP_BUILD_BENCHMARKS=OFF
begin_phase "test under AddressSanitizer + UndefinedBehaviorSanitizer"
ctest --test-dir build-asan --parallel "$(nproc)" --timeout 900
begin_phase "fuzz every reader of outside input (libFuzzer) from its corpus"
FUZZ_RUNS="${FUZZ_RUNS:-20000}" scripts/fuzz.sh
