#!/usr/bin/env bash
# A longer fuzz run of the protocol decoder than CI's 100,000 mutated frames: libFuzzer with
# AddressSanitizer and UndefinedBehaviorSanitizer (clang and Debian's libclang-rt-14-dev).
#   scripts/fuzz_protocol.sh [SECONDS]    (default 60)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
out=${BUILD_DIR:-build}/fuzz
mkdir -p "$out/corpus"
command -v clang++ >/dev/null || { echo "fuzz_protocol.sh: clang++ is not installed (apt-get install clang libclang-rt-14-dev)" >&2; exit 2; }
clang++ -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -I. -I/usr/include/eigen3 \
  protocol/fuzz/frame_fuzzer.cpp protocol/frame.cpp protocol/messages.cpp -o "$out/frame_fuzzer"
"$out/frame_fuzzer" -max_total_time="$seconds" -max_len=4096 "$out/corpus"
