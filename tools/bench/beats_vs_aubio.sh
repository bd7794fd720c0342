#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Whole-process speed of `choreoseg beats` beside aubio's own beat tracker CLI, on the same
# 60 s stereo 44.1 kHz WAV, in the same hyperfine run (see docs/benchmarks-audio.md).
#
# Usage: tools/bench/beats_vs_aubio.sh [WAV]   (default: a 60 s file made from the GTZAN
#        clip disco.00004 with sox, or a synthetic one from choreoseg-gen when that is absent)
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
bin="$here/build/choreoseg"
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
