#!/usr/bin/env bash
# The whole default test suite (ctest -LE long) built with AddressSanitizer and UBSan in
# build-asan/ (Debian's gcc, -O2 -ffp-contract=off as always, -fno-omit-frame-pointer, UB
# fatal): every memory error or undefined behaviour in unjam fails the test that hit it.
#   scripts/sanitize.sh [ctest options...]     (scripts/test.sh runs it after the tests)
# The Python module is not built here: it would load an instrumented library into Debian's
# uninstrumented python3 (the ASan runtime must then be preloaded into every interpreter), so
# the python_engine tests run in the normal build only; the CLI tests drive the instrumented
# program. Findings inside system libraries are suppressed in scripts/sanitize.supp (each
# with its reason: scripts/sanitize-lsan.supp, scripts/sanitize-ubsan.supp), never findings in
# unjam.
set -euo pipefail
cd "$(dirname "$0")/.."
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g1"
# Warnings are the normal build's job (-Werror there): with -fsanitize=address gcc 12 warns
# falsely inside libstdc++ (-Wmaybe-uninitialized in <regex>), so not -Werror here.
flags+=" -Wno-maybe-uninitialized"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release -DUNJAM_WERROR=OFF -DUNJAM_PYTHON=OFF \
  "-DCMAKE_C_FLAGS=$flags" "-DCMAKE_CXX_FLAGS=$flags" \
  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" >/dev/null
cmake --build build-asan -j"$(nproc)"
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/sanitize-lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$PWD/scripts/sanitize-ubsan.supp"
# The ensemble tests start OpenMPI, whose leaks at exit are suppressed by library name: their
# stacks must be unwound in full (slower), so they run on their own.
ctest --test-dir build-asan --output-on-failure -j"$(nproc)" -LE long -E cli_test_ensembles "$@"
ASAN_OPTIONS="$ASAN_OPTIONS:fast_unwind_on_malloc=0" \
  ctest --test-dir build-asan --output-on-failure -LE long -R cli_test_ensembles "$@"
