#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Whole-process speed of `choreoseg beats` beside aubio's own beat tracker CLI, on the same
# 60 s stereo 44.1 kHz WAV, in the same hyperfine run (see docs/benchmarks-audio.md).
#
# Usage: tools/bench/beats_vs_aubio.sh [WAV]   (default: a 60 s file made from the GTZAN
#        clip disco.00004 with sox, or a synthetic one from choreoseg-gen when that is absent)
# CHOREOSEG_BIN: the binary to time (default build/choreoseg).
# RUNS (default 20): hyperfine runs per program. ROUNDS (default 10): interleaved runs of both
# under /usr/bin/time, whose CPU times (user + sys) and peak RSS carry over to a loaded machine.
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
bin=${CHOREOSEG_BIN:-$here/build/choreoseg}  # another build to compare: CHOREOSEG_BIN=path
[ -x "$bin" ] || { echo "build $bin first (cmake --build build --target choreoseg)" >&2; exit 1; }
command -v hyperfine >/dev/null || { echo "hyperfine is not installed" >&2; exit 1; }
command -v aubiotrack >/dev/null || { echo "aubiotrack (Debian aubio-tools) is not installed" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
wav=${1:-}
if [ -z "$wav" ]; then
    wav="$tmp/bench60.wav"
    clip="${CHOREOSEG_SHARED_DATA:-$here/../shared/data}/gtzan_beats/audio16k/disco.00004.wav"
    if [ -f "$clip" ]; then
        sox "$clip" -r 44100 -c 2 -b 16 "$tmp/half.wav"
        sox "$tmp/half.wav" "$tmp/half.wav" "$wav"
    else
        "$here/build/choreoseg-gen" music --out "$tmp" --name gen --duration 60 --sample-rate 44100 --channels 2 --chord-pad
        wav="$tmp/gen.wav"
    fi
fi
soxi "$wav" | grep -E 'Channels|Sample Rate|Duration'
# -N: no shell between hyperfine and the program, so the figures are the programs' own.
hyperfine -N --warmup 3 --runs "${RUNS:-20}" --export-markdown "$tmp/result.md" \
    "$bin beats $wav -o $tmp/grid.json" \
    "aubiotrack -i $wav"
cat "$tmp/result.md"
[ -x /usr/bin/time ] || { echo "/usr/bin/time (Debian time) is not installed: no CPU figures" >&2; exit 0; }
# Interleaved, so both programs see the same load; the ratio is taken per round.
i=0
while [ "$i" -lt "${ROUNDS:-10}" ]; do
    /usr/bin/time -f "choreoseg %U %S %M" -o "$tmp/c" "$bin" beats "$wav" -o "$tmp/grid.json"
    /usr/bin/time -f "aubiotrack %U %S %M" -o "$tmp/a" aubiotrack -i "$wav" >/dev/null
    cat "$tmp/c" "$tmp/a" >>"$tmp/cpu"
    i=$((i + 1))
done
awk '$1 == "choreoseg" { c = $2 + $3; cs += c; if ($4 > cm) cm = $4 }
     $1 == "aubiotrack" { a = $2 + $3; as += a; if ($4 > am) am = $4; n++
                          printf "round %2d: choreoseg %.2f s, aubiotrack %.2f s CPU, ratio %.2f\n", n, c, a, (a > 0 ? c / a : 0) }
     END { printf "mean CPU per run: choreoseg %.3f s, aubiotrack %.3f s, ratio of the means %.2f\n", cs / n, as / n, cs / as
           printf "peak RSS: choreoseg %.1f MB, aubiotrack %.1f MB\n", cm / 1024, am / 1024 }' "$tmp/cpu"
