#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Checks that every target compiles as merged sources (CI builds with
# -DCHOREOSEG_UNITY_BUILD=ON), without building anything: each merged file is parsed with
# -fsyntax-only. A clash means two files of one target give the same name to different
# things in an anonymous namespace (or one of them copies a helper that should be shared).
#   tools/check_unity.sh [BUILD_DIR]      default build-unity-check; prints each clash
set -euo pipefail
cd "$(dirname "$0")/.."
dir="${1:-build-unity-check}"
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Debug -DCHOREOSEG_UNITY_BUILD=ON -DCHOREOSEG_USE_CCACHE=OFF >/dev/null
python3 - "$dir" "$(nproc)" <<'PY'
import json, shlex, subprocess, sys
from concurrent.futures import ThreadPoolExecutor
build, jobs = sys.argv[1], int(sys.argv[2])
def command(entry):
    args, skip = [], False
    for a in shlex.split(entry["command"]):
        if skip: skip = False; continue
        if a == "-o": skip = True; continue
        args.append(a)
    return args + ["-fsyntax-only"]
def check(entry):
    p = subprocess.run(command(entry), cwd=entry["directory"], capture_output=True, text=True)
    return entry["file"], p.returncode, p.stderr
entries = [e for e in json.load(open(f"{build}/compile_commands.json")) if "/Unity/" in e["file"]]
failed = 0
with ThreadPoolExecutor(jobs) as pool:
    for f, rc, err in pool.map(check, entries):
        if rc:
            failed += 1
            print(f"check_unity: {f} does not compile merged:")
            print("\n".join(l for l in err.splitlines() if " error: " in l or "previous" in l or "candidate" in l))
print(f"check_unity: {len(entries) - failed} of {len(entries)} merged sources compile", file=sys.stderr)
sys.exit(1 if failed else 0)
PY
