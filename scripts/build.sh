#!/bin/bash
# Configure and build pdamp in build/ (Release unless BUILD_TYPE says otherwise), on all cores.
# PDAMP_WERROR=ON makes warnings in project code fatal (CI sets it).
#   scripts/build.sh            everything (the program and the tests)
#   scripts/build.sh pdamp      the program only
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" -DPDAMP_WERROR="${PDAMP_WERROR:-OFF}" >/dev/null
cmake --build build -j"$(nproc)" ${1:+--target "$1"}
