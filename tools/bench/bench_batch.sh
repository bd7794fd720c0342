#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Batch benchmark. Three measurements, printed as a Markdown table:
#  1. a generated set of COUNT dances (choreoseg-gen sample-set: varied tempo, frame rate,
#     offset), some made corrupt on purpose and some with a wrong manual BPM, segmented
#     with --jobs 1 and --jobs 2: items/s of each, and whether every status is the one
#     expected (target: jobs 2 >= 1.8x the items/s of jobs 1);
#  2. peak resident memory of `batch --beats-only` over 10 and over 1000 items
#     (target: 1000 items <= 1.2x 10 items);
#  3. killing the set's run halfway (SIGKILL) and --resume: same summary as uninterrupted.
# Usage: tools/bench/bench_batch.sh [BUILD_DIR]   (env: COUNT=200, REPEAT=3, WORK=tmp dir, KEEP=1)
# Each --jobs setting runs REPEAT times and keeps its fastest run; the table also shows how
# much CPU the rest of the machine took meanwhile.
# The speed-up needs two idle cores: run it on a quiet machine (the load average is printed).
set -eu

here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$here/build}
bin=$build/choreoseg
gen=$build/choreoseg-gen
count=${COUNT:-200}
# Every CORRUPT_EVERY-th item gets a truncated song, every MISMATCH_EVERY-th (offset by
# one) a manual BPM 1.5x off: a few of each in any set of 20 or more.
corrupt_every=20
mismatch_every=25
[ -x "$bin" ] && [ -x "$gen" ] || { echo "build choreoseg and choreoseg-gen first ($build)" >&2; exit 2; }
work=${WORK:-$(mktemp -d "${TMPDIR:-/tmp}/choreoseg-bench-batch.XXXXXX")}
[ "${KEEP:-0}" = 1 ] || trap 'rm -rf "$work"' EXIT
mkdir -p "$work"

now() { date +%s.%N; }  # not python: its start-up under load would sit inside the timed span
peak_rss_kb() { /usr/bin/time -f %M "$@" 2>&1 >/dev/null | tail -n 1; }

echo "# generating $count samples in $work/set" >&2
t0=$(now)
"$gen" sample-set --out "$work/set" --count "$count" --seed 1 >/dev/null
echo "# generated in $(python3 -c "print(round($(now) - $t0, 1))") s" >&2

# The manifest, and the status each row must end with.
python3 - "$work" "$corrupt_every" "$mismatch_every" <<'PY'
import json, os, sys
work, corrupt_every, mismatch_every = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
index = json.load(open(os.path.join(work, "set", "index.json")))
rows, expected = ["id,mocap,audio,offset_s,check_bpm,truth"], {}
for i, s in enumerate(index["samples"]):
    d = os.path.join("set", s["dir"])
    bpm = s["bpm"]
    status = "ok"
    if i % corrupt_every == corrupt_every - 1:
        song = os.path.join(work, d, "song.wav")
        with open(song, "r+b") as f:  # keep the header, lose the data: a truncated file
            f.truncate(30)
        status = "failed"
    elif i % mismatch_every == 0 and i > 0:
        bpm = round(bpm * 1.5, 1)
        status = "bpm_mismatch"
    rows.append(f"d{s['dir']},{d}/dance.bvh,{d}/song.wav,{s['offset_s']},{bpm},{d}/truth.json")
    expected[f"d{s['dir']}"] = status
open(os.path.join(work, "manifest.csv"), "w").write("\n".join(rows) + "\n")
json.dump(expected, open(os.path.join(work, "expected.json"), "w"))
PY

busy_ticks() {  # CPU time all processes have used since boot, in clock ticks (user+nice+system+irq+softirq+steal)
    awk '/^cpu /{printf "%d\n", $2+$3+$4+$7+$8+$9}' /proc/stat
}
hz=$(getconf CLK_TCK)

run_once() {  # jobs out_dir -> "wall_seconds cpu_seconds other_cores"
    rm -rf "$2"
    t0=$(now)
    b0=$(busy_ticks)
    cpu=$(/usr/bin/time -f '%U %S' "$bin" batch "$work/manifest.csv" --out "$2" --jobs "$1" --quiet 2>&1 |
          tail -n 1)
    b1=$(busy_ticks)
    t1=$(now)
    python3 -c "
u, s = '$cpu'.split(); wall = $t1 - $t0; mine = float(u) + float(s)
# What the rest of the machine used meanwhile, in cores: the speed-up is only meaningful near 0.
print(wall, mine, max(0.0, (($b1 - $b0) / $hz - mine) / wall))"
}

run_set() {  # jobs out_dir -> the fastest of REPEAT runs: a busy neighbour only ever slows a run
    best=""
    for _ in $(seq "${REPEAT:-3}"); do
        r=$(run_once "$1" "$2")
        best=$(python3 -c "
a = '$best'.split(); b = '$r'.split()
print(' '.join(b if not a or float(b[0]) < float(a[0]) else a))")
    done
    echo "$best"
}

check_statuses() {  # out_dir -> "N wrong" and the mean F1
    python3 - "$work/expected.json" "$1/summary.json" <<'PY'
import json, sys
expected = json.load(open(sys.argv[1]))
summary = json.load(open(sys.argv[2]))
got = {i["id"]: i["status"] for i in summary["items"]}
wrong = [(k, v, got.get(k)) for k, v in expected.items() if got.get(k) != v]
for k, v, g in wrong[:10]:
    print(f"#   {k}: expected {v}, got {g}", file=sys.stderr)
agg = summary["aggregate"]
print(f"{len(wrong)} {agg['ok']} {agg['failed']} {agg['bpm_mismatch']} {agg['mean_f1']}")
PY
}

echo "# load average before: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
read -r s1 c1 o1 <<EOF2
$(run_set 1 "$work/j1")
EOF2
read -r s2 c2 o2 <<EOF2
$(run_set 2 "$work/j2")
EOF2
read -r wrong1 ok1 failed1 mism1 f1_1 <<EOF2
$(check_statuses "$work/j1")
EOF2
read -r wrong2 ok2 failed2 mism2 f1_2 <<EOF2
$(check_statuses "$work/j2")
EOF2
echo "# load average after: $(cut -d' ' -f1-3 /proc/loadavg)" >&2

# Kill halfway, resume, compare (seconds aside).
"$bin" batch "$work/manifest.csv" --out "$work/killed" --jobs 2 --quiet &
pid=$!
half=$((count / 2))
while [ "$(ls "$work/killed" 2>/dev/null | grep -c '\.segments\.json$' || true)" -lt "$half" ]; do
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.2
done
kill -KILL "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
"$bin" batch "$work/manifest.csv" --out "$work/killed" --jobs 2 --quiet --resume || true
same=$(python3 - "$work/j2/summary.json" "$work/killed/summary.json" <<'PY'
import json, sys
def rows(p):
    s = json.load(open(p))
    return [{k: v for k, v in i.items() if k != "seconds"} for i in s["items"]], s["aggregate"], s["run"]["resumed"]
a, b = rows(sys.argv[1]), rows(sys.argv[2])
print(f"{'yes' if a[:2] == b[:2] else 'NO'} {b[2]}")
PY
)

# Memory: the same 4 s songs listed 10 and 1000 times (beats only, 2 jobs).
mkdir -p "$work/mem"
for b in 96 120 150; do "$gen" music --out "$work/mem" --name "m$b" --bpm "$b" --duration 4 >/dev/null; done
for n in 10 1000; do
    python3 - "$work/mem" "$n" <<'PY'
import sys
d, n = sys.argv[1], int(sys.argv[2])
rows = ["id,audio,check_bpm"] + [f"s{i},m{b}.wav,{b}" for i in range(n) for b in [(96, 120, 150)[i % 3]]]
open(f"{d}/m{n}.csv", "w").write("\n".join(rows) + "\n")
PY
done
rss10=$(peak_rss_kb "$bin" batch "$work/mem/m10.csv" --beats-only --out "$work/mem/o10" --jobs 2 --quiet)
rss1000=$(peak_rss_kb "$bin" batch "$work/mem/m1000.csv" --beats-only --out "$work/mem/o1000" --jobs 2 --quiet)

BENCH_WORK=$work python3 - "$count" "$s1" "$s2" "$c1" "$c2" "$o1" "$o2" "$wrong1" "$wrong2" "$ok2" "$failed2" "$mism2" "$f1_2" $same "$rss10" "$rss1000" <<'PY'
import sys
count, s1, s2, c1, c2, o1, o2, w1, w2, ok, failed, mism, f1, same, resumed, r10, r1000 = sys.argv[1:]
count, s1, s2, c1, c2, r10, r1000 = int(count), float(s1), float(s2), float(c1), float(c2), int(r10), int(r1000)
o1, o2 = float(o1), float(o2)
print(f"| measurement | value | target |")
print(f"|---|---|---|")
print(f"| items | {count} ({ok} ok, {failed} failed, {mism} bpm_mismatch; mean F1 {f1 if f1 == 'None' else format(float(f1), '.3f')}) | |")
print(f"| statuses not as expected, --jobs 1 / 2 | {w1} / {w2} | 0 |")
print(f"| --jobs 1 | {s1:.1f} s wall, {c1:.1f} s CPU, {count / s1:.2f} items/s | |")
print(f"| --jobs 2 | {s2:.1f} s wall, {c2:.1f} s CPU, {count / s2:.2f} items/s | |")
print(f"| speed-up (items/s) | {s1 / s2:.2f}x | >= 1.8x |")
print(f"| CPU per item, --jobs 2 / --jobs 1 | {c2 / c1:.2f} | ~1 (no serialisation) |")
print(f"| other processes' CPU during the runs (cores), --jobs 1 / 2 | {o1:.2f} / {o2:.2f} | ~0 (else the speed-up is the neighbours') |")
import json, os
def in_flight(d):
    run = json.load(open(os.path.join(os.environ["BENCH_WORK"], d, "summary.json")))["run"]
    return run["item_seconds"] / run["wall_seconds"]
print(f"| items in flight on average (item seconds / wall), --jobs 1 / 2 | {in_flight('j1'):.2f} / {in_flight('j2'):.2f} | 1 / 2 |")
print(f"| killed at half + --resume = uninterrupted summary | {same} ({resumed} recalled) | yes |")
print(f"| peak RSS, 10 items | {r10 / 1024:.1f} MB | |")
print(f"| peak RSS, 1000 items | {r1000 / 1024:.1f} MB | |")
print(f"| ratio | {r1000 / r10:.2f}x | <= 1.2x |")
PY
