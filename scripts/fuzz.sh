#!/usr/bin/env bash
# scripts/fuzz.sh [SECONDS]: fuzzes every reader of outside input with libFuzzer (clang, ASan, UBSan), each for
# SECONDS (default: FUZZ_SECONDS or 15) from its checked-in corpus in tests/fuzz/corpus/<fuzzer>/ (the handler-tool
# decoder's is firmware/protocol/corpus), from a random seed: exploration. New inputs go to a scratch folder, so the
# repository is not changed; a finding fails the script and leaves the input under build-fuzz/findings/.
#   FUZZ_SECONDS=600 scripts/fuzz.sh        a developer's longer run (copy what it finds into the corpus, with the fix)
#   FUZZ_RUNS=20000 scripts/fuzz.sh         the test command's: that many inputs each, from seed 1, nearly the same on
#                                           every machine (decision 0018), so a failure is the code's, not luck
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
seeded=0
if [[ -n "${FUZZ_RUNS:-}" && -z "${1:-}" ]]; then
  seeded=1
  # libFuzzer shuffles the corpus it read and sorts it by size; it reads folders in the file system's order, which
  # differs between clones. Seeded runs take it unshuffled, in the order given: one folder per input, by name.
  budget=(-seed=1 -runs="$FUZZ_RUNS" -shuffle=0 -prefer_small=0)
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
  local scratch seeds
  scratch="$(mktemp -d)"
  seeds="$(mktemp -d)"
  local inputs=("$corpus")
  if [ "$seeded" = 1 ]; then
    inputs=()
    local name index=0
    while IFS= read -r name; do
      mkdir "$seeds/$index"
      cp "$corpus/$name" "$seeds/$index/"
      inputs+=("$seeds/$index")
      index=$((index + 1))
    done < <(LC_ALL=C ls "$corpus" | LC_ALL=C sort)
  fi
  echo "== $fuzzer: $what from $corpus ($(ls "$corpus" | wc -l) inputs)"
  if ! "$fuzzer" "${budget[@]}" -max_len="$max_len" -timeout=10 -rss_limit_mb=2560 \
      -print_final_stats=1 -artifact_prefix="$findings/$(basename "$fuzzer")-" "$scratch" "${inputs[@]}" \
      >"$scratch.log" 2>&1; then
    tail -n 40 "$scratch.log"
    rm -rf "$scratch" "$seeds"
    echo "fuzz: $(basename "$fuzzer") found a failure; the input is in $findings/" >&2
    return 1
  fi
  grep -E "stat::number_of_executed_units|stat::new_units_added" "$scratch.log" | tr '\n' ' '
  echo
  rm -rf "$scratch" "$scratch.log" "$seeds"
}

status=0
run build-fuzz/fuzz_handler_protocol firmware/protocol/corpus 256 || status=1
for fuzzer in fuzz_dataset fuzz_plugin_config fuzz_configs fuzz_tracker_protocol fuzz_api_requests fuzz_grasp_formats \
  fuzz_acronym_structure; do
  run "build-fuzz/bin/$fuzzer" "tests/fuzz/corpus/$fuzzer" 8192 || status=1
done
exit $status
