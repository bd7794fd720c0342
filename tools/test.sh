#!/usr/bin/env bash
# Installs and builds as needed, then runs the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh --with-test-tools
BUILD_DIR="${CHOREOSEG_BUILD_DIR:-build}"
ctest --test-dir "$BUILD_DIR" --output-on-failure -j"$(nproc)" "$@"
