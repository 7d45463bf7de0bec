#!/usr/bin/env bash
# Fuzzes every reader of user files with libFuzzer, AddressSanitizer and UBSan, built by Debian's
# clang in build-fuzz/: the configuration parsers, the checkpoint reader, the checksum header of
# HDF5 files (the gate before libhdf5), and the HDF5 snapshot and contact-problem readers (fed
# valid files written from a fuzzed script: fuzz/hdf5_script.hpp).
#   scripts/fuzz.sh [SECONDS]     SECONDS per target, default 60 (scripts/test.sh: 45)
#   FUZZ_TARGETS="snapshot problem_dump" scripts/fuzz.sh 600     some targets only
# Seeds come from fuzz/corpus/<target> (read only); new inputs go to build-fuzz/fuzz/found-*.
# A crash leaves crash-* / leak-* / timeout-* files in build-fuzz/fuzz/artifacts and fails the
# script: copy the input into fuzz/corpus/<target> once unjam is fixed, so the default build's
# replay (ctest fuzz_replay_<target>) keeps it fixed.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
read -ra targets <<<"${FUZZ_TARGETS:-config checkpoint hdf5_header snapshot problem_dump}"
flags="-g -O1 -fno-omit-frame-pointer -fsanitize=address,undefined,fuzzer-no-link"
flags+=" -fno-sanitize-recover=undefined"
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DUNJAM_FUZZ=ON -DUNJAM_PYTHON=OFF \
  "-DCMAKE_C_FLAGS=$flags" "-DCMAKE_CXX_FLAGS=$flags" >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]/#/fuzz_}" >/dev/null
# libhdf5 (not instrumented) leaks on some error paths of its own; nothing of unjam's is
# suppressed (fuzz/lsan.supp says why).
export LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan.supp"
artifacts=build-fuzz/fuzz/artifacts
mkdir -p "$artifacts"
status=0
for target in "${targets[@]}"; do
  found=build-fuzz/fuzz/found-$target
  mkdir -p "$found"
  echo "fuzz: $target for $seconds s"
  # -rss_limit_mb and -malloc_limit_mb: a script asks for at most 65535 values per dataset.
  build-fuzz/fuzz/fuzz_$target -max_total_time="$seconds" -seed="${FUZZ_SEED:-1}" \
    -print_final_stats=1 -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
    -artifact_prefix="$artifacts/$target-" "$found" "fuzz/corpus/$target" >"$found.log" 2>&1 ||
    status=1
  grep -E "^#[0-9]+.*DONE|stat::number_of_executed_units|stat::peak_rss|ERROR|SUMMARY|Test unit" \
    "$found.log" || true
  grep -oE "cov: [0-9]+ ft: [0-9]+ corp: [0-9]+" "$found.log" | tail -1 || true
done
((status == 0)) || echo "fuzz: FAILED (inputs in $artifacts)" >&2
exit $status
