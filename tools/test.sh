#!/usr/bin/env bash
# Installs and builds as needed, then runs the whole test suite with ctest and lists every
# skipped test with the reason it gave. Extra arguments go to ctest (e.g. -L audio).
# CHOREOSEG_NO_SKIPS=1 (set by .ci/run) makes a skip a failure unless tools/allowed-skips.txt
# names it: in CI every prerequisite is installed and ../shared is present, so a skip there
# means a test that silently did not run. Tests of ../shared/data may still skip where it is
# absent.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh --with-test-tools
BUILD_DIR="${CHOREOSEG_BUILD_DIR:-build}"
cmake --build "$BUILD_DIR" -j"$(nproc)"
junit="$BUILD_DIR/ctest-junit.xml"
rm -f "$junit"
status=0
ctest --test-dir "$BUILD_DIR" --output-on-failure -j"$(nproc)" --output-junit "$PWD/$junit" "$@" ||
  status=$?
skip_args=(--allow tools/allowed-skips.txt)
[[ "${CHOREOSEG_NO_SKIPS:-0}" == 1 ]] && skip_args+=(--fail-on-skip)
# Without the third-party data (a fresh clone alone) its tests are expected to skip.
[[ -d "${CHOREOSEG_SHARED_DATA:-../shared/data}" ]] || skip_args+=(--allow-regex "shared data not found")
if [[ -f "$junit" ]]; then
  python3 tools/skipped_tests.py "$junit" "${skip_args[@]}" || { ((status)) || status=1; }
else
  echo "test: ctest wrote no $junit; cannot list skipped tests" >&2
  ((status)) || status=1
fi
exit "$status"
