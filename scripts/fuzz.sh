#!/usr/bin/env bash
# Fuzzes every reader of user files (configuration parsers, HDF5 snapshot reader, checkpoint
# reader) with libFuzzer, AddressSanitizer and UBSan, built by Debian's clang in build-fuzz/:
#   scripts/fuzz.sh [SECONDS]     SECONDS per target, default 60
# Seeds come from fuzz/corpus/<target> (read only); new inputs go to build-fuzz/fuzz/found-*.
# A crash leaves crash-* / leak-* / timeout-* files here and fails the script.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
flags="-g -O1 -fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined"
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DUNJAM_FUZZ=ON -DUNJAM_PYTHON=OFF \
  "-DCMAKE_C_FLAGS=$flags" "-DCMAKE_CXX_FLAGS=$flags" >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target fuzz_config fuzz_snapshot fuzz_checkpoint
# HDF5 (not instrumented) asks malloc for absurd sizes on corrupt metadata (4 GiB seen) and
# handles the NULL it gets: allocations over 1 GiB fail instead of being reported by libFuzzer
# as out-of-memory, as the real program's would on this machine.
export LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan.supp"
export ASAN_OPTIONS="allocator_may_return_null=1:max_allocation_size_mb=1024"
status=0
for target in config snapshot checkpoint; do
  found=build-fuzz/fuzz/found-$target
  mkdir -p "$found"
  echo "fuzz: $target for $seconds s"
  build-fuzz/fuzz/fuzz_$target -max_total_time="$seconds" -seed="${FUZZ_SEED:-1}" \
    -print_final_stats=1 -timeout=10 \
    -rss_limit_mb=2048 "$found" "fuzz/corpus/$target" 2>&1 |
    grep -E "DONE|stat::|ERROR|SUMMARY|crash-|leak-|timeout-" || status=1
done
exit $status
