#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# End-to-end speed of `choreoseg segment` (mocap read, FK, features, detectors, audio decode and
# beat tracking, fusion, JSON) on Perfume's aachan.bvh (70.5 s, 40 fps) with a 70 s 44.1 kHz
# stereo soundtrack: the bundled sample song played twice and padded to 70 s (Perfume's own
# music is not available). Figures go to docs/benchmarks-fusion.md.
#
# Usage: tools/bench/bench_fusion.sh [build/choreoseg] [../shared/data/perfume/aachan.bvh]
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN="${1:-build/choreoseg}"
BVH="${2:-../shared/data/perfume/aachan.bvh}"
[ -x "$BIN" ] || { echo "build $BIN first (cmake --build build --target choreoseg)" >&2; exit 1; }
[ -f "$BVH" ] || { echo "no mocap at $BVH (../shared/data/perfume)" >&2; exit 1; }
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
sox data/sample/song.wav data/sample/song.wav -r 44100 -c 2 -b 16 "$TMP/song70.wav" pad 0 1.5
soxi -D "$TMP/song70.wav" | awk '{printf "soundtrack: %.1f s, 44.1 kHz stereo\n", $1}'
# One core, as the target says; a few warm-up runs so the files are in the page cache.
hyperfine --warmup 3 --runs 20 --export-markdown "$TMP/segment.md" --export-json "$TMP/segment.json" \
  "taskset -c 0 $BIN segment $BVH --audio $TMP/song70.wav -o $TMP/out.json" \
  "taskset -c 0 $BIN segment $BVH --audio $TMP/song70.wav --auto-offset -o $TMP/out.json" \
  "taskset -c 0 $BIN segment $BVH --bpm 130 --first-beat 0.42 -o $TMP/out.json" \
  "taskset -c 0 $BIN beats $TMP/song70.wav -o $TMP/beats.json" \
  "taskset -c 0 $BIN inspect $BVH -o $TMP/inspect.json"
cat "$TMP/segment.md"
# Wall time suffers when other jobs share the cores; CPU time (user + system) is what one core
# spends on the command, and what the < 0.25 s target is checked against here.
/usr/bin/python3 - "$TMP/segment.json" <<'PY'
import json, sys
for r in json.load(open(sys.argv[1]))["results"]:
    cpu = r["user"] + r["system"]
    cmd = r['command'].replace(sys.argv[1].rsplit('/', 1)[0] + '/', '')
    print(f"cpu {cpu * 1000:7.1f} ms  wall {r['mean'] * 1000:7.1f} ms  {cmd.split(' ', 2)[2]}")
PY
uptime
