#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Do two builds give the same answers? Runs `beats` (default and net trackers) on the sample
# song and on GTZAN clips of every genre, and `segment` on the sample dance, with both
# binaries, and compares the JSON byte for byte. A speed change that should not change
# results must pass this (see docs/benchmarks-audio.md).
#
# Usage: tools/bench/compare_beats_json.sh OLD_BINARY NEW_BINARY
#        (e.g. a build of the previous commit, and build/choreoseg)
# Clips: every file in gtzan_beats/audio16k and the first PER_GENRE (default 4) of each genre
# in gtzan_dev/audio; only the sample song without the shared data.
# Exit status: 0 all identical, 3 some output differs, 2 usage.
set -eu
[ $# -eq 2 ] && [ -x "$1" ] && [ -x "$2" ] || { echo "usage: $0 OLD_BINARY NEW_BINARY" >&2; exit 2; }
here=$(cd "$(dirname "$0")/../.." && pwd)
data="${CHOREOSEG_SHARED_DATA:-$here/../shared/data}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
{
    echo "$here/data/sample/song.wav"
    ls "$data"/gtzan_beats/audio16k/*.wav 2>/dev/null || true
    ls "$data"/gtzan_dev/audio/*.ogg 2>/dev/null |
        awk -F/ -v n="${PER_GENRE:-4}" '{ split($NF, a, "."); if (c[a[1]]++ < n) print }' || true
} >"$tmp/clips"
run() {  # run BINARY OUTDIR
    mkdir -p "$2"
    while read -r clip; do
        for tracker in choreoseg net; do
            # A failure is an answer too: its message and exit status are compared as well.
            "$1" beats "$clip" --tracker "$tracker" -o "$2/$(basename "$clip").$tracker.json" \
                2>"$2/$(basename "$clip").$tracker.err" || echo "exit $?" >>"$2/$(basename "$clip").$tracker.err"
        done
    done <"$tmp/clips"
    "$1" segment "$here/data/sample/dance.bvh" --audio "$here/data/sample/song.wav" \
        -o "$2/segment.json" 2>"$2/segment.err" || echo "exit $?" >>"$2/segment.err"
}
run "$1" "$tmp/old"
run "$2" "$tmp/new"
outputs=$(ls "$tmp/new" | grep -c '\.json$')
echo "$(wc -l <"$tmp/clips") clips, $outputs JSON outputs per binary"
if diff -r "$tmp/old" "$tmp/new" >"$tmp/diff"; then
    echo "identical: every JSON output and message is byte for byte the same"
else
    echo "DIFFERENT:"
    grep -E '^(diff|Only)' "$tmp/diff" | head -20
    exit 3
fi
