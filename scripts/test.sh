#!/usr/bin/env bash
# Sets everything up (packages, build with warnings as errors) and runs the whole default test
# suite (which replays the fuzzing corpus through the readers). Long validation runs are opt-in:
# scripts/test.sh --long also runs the tests labelled long. Fuzzing itself (scripts/fuzz.sh) is
# not run here: within 10 s it finds memory errors inside Debian's libhdf5 (a use-after-free in
# H5Aopen, a 4 GiB allocation, on corrupt metadata) that unjam cannot fix, so CI would fail on
# the library rather than on unjam.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh -DUNJAM_WERROR=ON
label_filter=(-LE long)
[[ "${1:-}" == "--long" ]] && label_filter=()
ctest --test-dir build --output-on-failure -j"$(nproc)" "${label_filter[@]}"
