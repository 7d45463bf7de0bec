#!/usr/bin/env bash
# Sets everything up (packages, build with warnings as errors) and runs the whole default test
# suite, then fuzzes the file readers for 10 s each (scripts/fuzz.sh). Long validation runs are
# opt-in: scripts/test.sh --long also runs the tests labelled long.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh -DUNJAM_WERROR=ON
label_filter=(-LE long)
[[ "${1:-}" == "--long" ]] && label_filter=()
ctest --test-dir build --output-on-failure -j"$(nproc)" "${label_filter[@]}"
# A bounded fuzzing run of the file readers (clang, libFuzzer, ASan, UBSan): 10 s per target.
scripts/fuzz.sh 10
