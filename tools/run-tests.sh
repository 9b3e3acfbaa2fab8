#!/usr/bin/env bash
# Set up, build, and run the whole test suite (unit, mpi and validation labels).
#   tools/run-tests.sh [ctest options, e.g. -L unit]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${SDPD_VE_BUILD:-$top/build}
"$top/tools/build.sh"
ctest --test-dir "$build" --output-on-failure "$@"
