#!/usr/bin/env bash
# Builds the fuzz targets (clang, libFuzzer + ASan + UBSan) and runs one for a given time.
#   tools/fuzz/run.sh TARGET SECONDS [extra libFuzzer flags...]
#   tools/fuzz/run.sh list                      # the targets there are
#   tools/fuzz/run.sh all SECONDS               # each target in turn (CI smoke run)
#   tools/fuzz/run.sh regress                   # every seed and regression input once; fails on a crash
# TARGET is the name after fuzz_ (time_list, beat_metrics, ...). Seeds are read from
# tests/fuzz/corpus/TARGET/ (never written); inputs libFuzzer finds go to
# $BUILD_DIR/corpus/TARGET/, crashes to $BUILD_DIR/artifacts/TARGET/. Every crash found
# becomes a regression input in tests/fuzz/regressions/TARGET/ once fixed; inputs that still
# fail (owned by another module, not fixed yet) wait in tests/fuzz/open/TARGET/. See docs/fuzzing.md.
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD_DIR="${CHOREOSEG_FUZZ_BUILD_DIR:-build-fuzz}"
# One input taking longer than this is a hang; the issue's bound. CI raises it
# (FUZZ_TIMEOUT_S) because its machine may be loaded: a slow run must not fail a submission.
PER_INPUT_TIMEOUT_S="${FUZZ_TIMEOUT_S:-1}"
# libFuzzer's own cap on resident memory; a reader must refuse before getting near it.
RSS_LIMIT_MB=2048
# Replaying known inputs checks for crashes; a loaded machine may be slower than while fuzzing.
REGRESS_TIMEOUT_S=5

if [[ ! -f "$BUILD_DIR/CMakeCache.txt" ]]; then
  CC=clang CXX=clang++ cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCHOREOSEG_BUILD_FUZZERS=ON -DCHOREOSEG_BUILD_TESTS=OFF -DCHOREOSEG_WERROR=OFF \
    ${CHOREOSEG_CMAKE_ARGS:-} >/dev/null
fi

targets() { ls tools/fuzz/fuzz_*.cpp | sed 's#.*/fuzz_##; s#\.cpp$##'; }
if [[ "${1:-}" == "list" ]]; then
  targets
  exit 0
fi
if [[ "${1:-}" == "all" ]]; then
  (($# >= 2)) || { echo "usage: $0 all SECONDS" >&2; exit 2; }
  for t in $(targets); do "$0" "$t" "$2" || exit 1; done
  exit 0
fi
if [[ "${1:-}" == "regress" ]]; then
  export LSAN_OPTIONS="suppressions=$PWD/tools/fuzz/lsan.supp"
  # Every target in one build, so both cores stay busy across targets.
  fuzz_targets=()
  for t in $(targets); do fuzz_targets+=("fuzz_${t}"); done
  cmake --build "$BUILD_DIR" -j"${CHOREOSEG_FUZZ_JOBS:-2}" --target "${fuzz_targets[@]}" >/dev/null
  for t in $(targets); do
    inputs=()
    for d in "tests/fuzz/corpus/$t" "tests/fuzz/regressions/$t"; do
      [[ -d "$d" ]] && while IFS= read -r f; do inputs+=("$f"); done < <(find "$d" -type f | sort)
    done
    ((${#inputs[@]})) || continue
    echo "regress: $t (${#inputs[@]} inputs)" >&2
    "$BUILD_DIR/tools/fuzz/fuzz_${t}" -timeout="$REGRESS_TIMEOUT_S" "${inputs[@]}" >/dev/null 2>&1 ||
      { echo "regress: $t FAILED; rerun: $BUILD_DIR/tools/fuzz/fuzz_${t} ${inputs[*]}" >&2; exit 1; }
  done
  exit 0
fi
if (($# < 2)); then
  echo "usage: $0 TARGET SECONDS [libFuzzer flags...] | $0 list" >&2
  exit 2
fi
target="$1"; seconds="$2"; shift 2
if [[ ! -f "tools/fuzz/fuzz_${target}.cpp" ]]; then
  echo "$0: no fuzz target '$target' (tools/fuzz/fuzz_${target}.cpp); try: $0 list" >&2
  exit 2
fi
# CHOREOSEG_FUZZ_PREBUILT=1: the caller built every target (`regress` does) and runs several
# targets at once, which must not run make in the same build tree together.
[[ "${CHOREOSEG_FUZZ_PREBUILT:-0}" == 1 ]] ||
  cmake --build "$BUILD_DIR" -j"${CHOREOSEG_FUZZ_JOBS:-2}" --target "fuzz_${target}" >/dev/null

seeds="tests/fuzz/corpus/${target}"
work="$BUILD_DIR/corpus/${target}"
artifacts="$BUILD_DIR/artifacts/${target}"
mkdir -p "$work" "$artifacts"
[[ -d "$seeds" ]] || { echo "$0: no seed corpus $seeds" >&2; exit 2; }

# Leaks in third-party libraries we cannot fix are listed, with their evidence, in lsan.supp.
export LSAN_OPTIONS="suppressions=$PWD/tools/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
exec "$BUILD_DIR/tools/fuzz/fuzz_${target}" \
  -max_total_time="$seconds" -timeout="$PER_INPUT_TIMEOUT_S" -rss_limit_mb="$RSS_LIMIT_MB" \
  -print_final_stats=1 -artifact_prefix="$artifacts/" "$@" "$work" "$seeds"
