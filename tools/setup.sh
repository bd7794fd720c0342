#!/usr/bin/env bash
# Installs what choreoseg needs (Debian 12 packages; a no-op when all are present) and
# builds the `choreoseg` command in build/ (only it: the tests build in tools/test.sh, so
# the README's first command prints a result minutes sooner). Run as root, or with sudo.
#   tools/setup.sh                    build and runtime packages, then build/choreoseg
#   tools/setup.sh --with-test-tools  also everything the test suite runs (peers, mir_eval,
#                                     Chromium, Node.js and npm for the browser test)
#   tools/setup.sh --with-fuzz-tools  also clang, libFuzzer and llvm-symbolizer (tools/fuzz)
#   tools/setup.sh --no-build         install only (with any of the above)
#   tools/setup.sh --fuzz-tools-only  clang and libFuzzer only, no build
set -euo pipefail
cd "$(dirname "$0")/.."

# Build and runtime: the libraries choreoseg links, and the toolchain.
BUILD_PACKAGES=(g++ cmake make pkg-config
  libaubio-dev libsndfile1-dev libfftw3-dev libsamplerate0-dev libeigen3-dev
  libcli11-dev nlohmann-json3-dev libgtest-dev libgmock-dev
  ccache)  # optional: CMake compiles through it when present (repeat builds, worktrees)
# Tests: mir_eval checks our beat metrics; sox and aubio-tools are peers and converters;
# GNU parallel runs the README's batch recipe; Chromium drives the report page.
TEST_PACKAGES=(python3 python3-mir-eval sox aubio-tools parallel chromium)
# Node.js and npm run the browser test (playwright-core). A machine that already has a
# `node` (another distribution of it, such as NodeSource's, which bundles npm) keeps it:
# Debian's npm conflicts with such a package.
NODE_PACKAGES=(nodejs npm)

# Fuzzing (.ci/run, tools/fuzz/run.sh): clang and its libFuzzer runtime, which Debian's
# clang only recommends, and llvm for llvm-symbolizer: without it a sanitizer's stack is bare
# addresses, and tools/fuzz/lsan.supp (function names) cannot match the known Vorbis leak.
FUZZ_PACKAGES=(clang libclang-rt-14-dev llvm)

want=("${BUILD_PACKAGES[@]}")
build=1
for arg in "$@"; do
  case "$arg" in
    --with-test-tools)
      want+=("${TEST_PACKAGES[@]}")
      command -v node >/dev/null && command -v npm >/dev/null || want+=("${NODE_PACKAGES[@]}")
      ;;
    --with-fuzz-tools) want+=("${FUZZ_PACKAGES[@]}") ;;
    --no-build) build=0 ;;
    --fuzz-tools-only) want=("${FUZZ_PACKAGES[@]}"); build=0 ;;
    *) echo "usage: $0 [--with-test-tools] [--with-fuzz-tools] [--no-build] | --fuzz-tools-only" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${want[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
fi

((build)) || exit 0
BUILD_DIR="${CHOREOSEG_BUILD_DIR:-build}"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release ${CHOREOSEG_CMAKE_ARGS:-} >/dev/null
cmake --build "$BUILD_DIR" -j"$(nproc)" --target choreoseg
