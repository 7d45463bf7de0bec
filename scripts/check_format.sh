#!/usr/bin/env bash
# Fails when a C++ file of the repository differs from its clang-format form (.clang-format at
# the root). Run by ctest (test clang_format); fix with: clang-format -i FILE.
set -euo pipefail
cd "$(dirname "$0")/.."
git ls-files -z '*.cpp' '*.hpp' | xargs -0 clang-format --dry-run --Werror
