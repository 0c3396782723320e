#!/bin/bash
# README command 2: install what is missing, build, run the whole fast test suite (ctest label
# `unit`). Long studies are left out here: `ctest --test-dir build -L long` runs them.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
start=$(date +%s)
scripts/build.sh
echo "test.sh: build took $(($(date +%s) - start)) s"
ctest --test-dir build -L unit -j"$(nproc)" --output-on-failure --timeout 600
