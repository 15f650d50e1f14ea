#!/usr/bin/env bash
# scripts/fuzz.sh [SECONDS]: fuzzes every reader of outside input with libFuzzer (clang, ASan, UBSan), each for
# SECONDS (default: FUZZ_SECONDS or 15) from its checked-in corpus in tests/fuzz/corpus/<fuzzer>/ (the handler-tool
# decoder's is firmware/protocol/corpus), from a random seed: exploration. New inputs go to a scratch folder, so the
# repository is not changed; a finding fails the script and leaves the input under build-fuzz/findings/.
#   FUZZ_SECONDS=600 scripts/fuzz.sh        a developer's longer run (copy what it finds into the corpus, with the fix)
#   FUZZ_RUNS=20000 scripts/fuzz.sh         the test command's: that many inputs each, from seed 1, the same inputs on
#                                           every machine, so a failure is the code's and not the run's luck
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
if [[ -n "${FUZZ_RUNS:-}" && -z "${1:-}" ]]; then
  budget=(-seed=1 -runs="$FUZZ_RUNS")
  what="$FUZZ_RUNS inputs from seed 1"
else
  seconds="${1:-${FUZZ_SECONDS:-15}}"
  budget=(-max_total_time="$seconds")
  what="$seconds s from a random seed"
fi
clang="$(command -v clang++-14 || command -v clang++)"
clang_c="$(command -v clang-14 || command -v clang)"
findings="$root/build-fuzz/findings"
mkdir -p "$findings"

# The handler-tool protocol decoder is C++14 firmware code: built on its own.
"$clang" -std=c++14 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -Ifirmware/protocol firmware/protocol/handler_protocol.cpp firmware/protocol/tests/fuzz_decoder.cpp \
  -o build-fuzz/fuzz_handler_protocol
# The rest link the instrumented components (GRASP_FUZZ); clang's warnings are not the build's gate.
scripts/build.sh build-fuzz --target fuzzers -DCMAKE_C_COMPILER="$clang_c" -DCMAKE_CXX_COMPILER="$clang" \
  -DGRASP_FUZZ=ON -DGRASP_BUILD_TESTS=OFF -DGRASP_WERROR=OFF -DGRASP_BUILD_FIRMWARE=OFF

run() {
  local fuzzer="$1" corpus="$2" max_len="$3"
  local scratch
  scratch="$(mktemp -d)"
  echo "== $fuzzer: $what from $corpus ($(ls "$corpus" | wc -l) inputs)"
  if ! "$fuzzer" "${budget[@]}" -max_len="$max_len" -timeout=10 -rss_limit_mb=2560 \
      -print_final_stats=1 -artifact_prefix="$findings/$(basename "$fuzzer")-" "$scratch" "$corpus" \
      >"$scratch.log" 2>&1; then
    tail -n 40 "$scratch.log"
    rm -rf "$scratch"
    echo "fuzz: $(basename "$fuzzer") found a failure; the input is in $findings/" >&2
    return 1
  fi
  grep -E "stat::number_of_executed_units|stat::new_units_added" "$scratch.log" | tr '\n' ' '
  echo
  rm -rf "$scratch" "$scratch.log"
}

status=0
run build-fuzz/fuzz_handler_protocol firmware/protocol/corpus 256 || status=1
for fuzzer in fuzz_dataset fuzz_plugin_config fuzz_configs fuzz_tracker_protocol fuzz_api_requests; do
  run "build-fuzz/bin/$fuzzer" "tests/fuzz/corpus/$fuzzer" 8192 || status=1
done
exit $status
