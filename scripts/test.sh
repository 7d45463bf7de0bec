#!/usr/bin/env bash
# What CI runs. Sets everything up (packages, build with warnings as errors), then:
#   1. the whole default test suite (ctest -LE long; it replays the fuzzing corpus through the
#      readers);
#   2. a bounded fuzzing run of every target (scripts/fuzz.sh, FUZZ_SECONDS each, default 45);
#   3. the default test suite again, built with AddressSanitizer and UBSan (scripts/sanitize.sh).
# Long validation runs are opt-in: scripts/test.sh --long also runs the tests labelled long
# (in step 1 only). Steps 2 and 3 each build the code again (build-fuzz/, build-asan/).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh -DUNJAM_WERROR=ON
label_filter=(-LE long)
[[ "${1:-}" == "--long" ]] && label_filter=()
ctest --test-dir build --output-on-failure -j"$(nproc)" "${label_filter[@]}"
scripts/fuzz.sh "${FUZZ_SECONDS:-45}"
scripts/sanitize.sh
