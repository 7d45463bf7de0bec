#!/usr/bin/env bash
# Sets everything up (Debian packages, build) and runs the main job: the quick reproduction of
# Deboeuf et al. (2005), with its figures and report, in reproduce-quick/.
# Extra arguments go to `unjam reproduce` (e.g. --piles 4, --preset paper, -o DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
exec build/cli/unjam reproduce --preset quick --jobs "$(nproc)" "$@"
