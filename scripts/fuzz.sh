#!/usr/bin/env bash
# Fuzzes the handler-tool protocol decoder with libFuzzer (clang, ASan, UBSan) for FUZZ_SECONDS (default 20),
# starting from the checked-in corpus; new inputs go to a scratch folder, so the repository is not changed.
# A crash fails the script and leaves the input under build/fuzz/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
clang="$(command -v clang++-14 || command -v clang++)"
mkdir -p build/fuzz
"$clang" -std=c++14 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -Ifirmware/protocol firmware/protocol/handler_protocol.cpp firmware/protocol/tests/fuzz_decoder.cpp \
  -o build/fuzz/fuzz_decoder
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
build/fuzz/fuzz_decoder -max_total_time="${FUZZ_SECONDS:-20}" -max_len=256 -print_final_stats=1 \
  -artifact_prefix=build/fuzz/ "$scratch" firmware/protocol/corpus 2>&1 | tail -n 12
