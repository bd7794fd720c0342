#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Segmentation accuracy of `choreoseg segment` on the ChoreoNet C3D takes.

Truth: ../shared/data/choreonet/movement_interval.csv, the human choreographic-unit (CAU)
intervals inside each take, in 80 Hz frames counted from the take's first stored frame
(the ll_* takes start at C3D frame 283 or so and their intervals at 0). Boundaries are every
interval's start and end (an end within kMergeFrames of the next start is one boundary);
`NIL` (unlabelled lead-in) intervals are left out. Only boundaries inside the annotated span
(first start to last end) are scored, predictions too (`eval boundaries --from/--to`).

The takes were recorded to a count, not to their mp3, so there is no audio to hear. Two grids,
both taken from the annotation (oracle grids: the figures measure which beats each method
cuts at, not tempo finding), reported separately:
  count  what a user who knows the count gives by hand: `--bpm B --first-beat T` with
         B = 60 * 80 * beats / frames over the take's intervals that carry a beat count and
         T the first interval's start; one tempo for the whole take;
  units  the beats of each annotated unit spread evenly over it (start + k * length / beats),
         extended before the first and after the last unit with their periods (`--grid`):
         the dancers' count drifts within a take (cha-cha take 15's units run from 96 to 133
         bpm), which a single tempo cannot follow.
8-counts start at the first unit's start, 4/4. No parameter is tuned here: every method runs
with its defaults, so there is nothing to cross-validate.

Precision / recall / F1 with one-to-one matching at +-0.5 beat (`choreoseg eval boundaries`).

Usage: /usr/bin/python3 tools/accuracy/c3d_table.py [--grid count|units] [--bin build/choreoseg]
       [--data DIR (default: ../shared/data beside the checkout)] [--markdown]
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile

METHODS = ["okada", "beats4", "beats8"]
TAKES = ["14", "15", "16", "17", "ll_qq_02_2", "ll_lb_06_2", "ll_lb_05_1", "mm_tg_02_1"]
FPS = 80.0
MERGE_FRAMES = 4  # an interval's end and the next one's start 1.2 frames apart are one boundary


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("failed: " + " ".join(cmd) + "\n" + r.stderr)
    return r


def read_intervals(path):
    takes = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            if row["movement_tag"] == "NIL":
                continue
            beats = float(row["beats"]) if row["beats"].strip() else None
            takes.setdefault(row["c3d_file"], []).append(
                (float(row["start_frame"]), float(row["end_frame"]), beats))
    return takes


def truth_of(intervals):
    frames = []
    for s, e, _ in sorted(intervals):
        for x in (s, e):
            if not frames or x - frames[-1] > MERGE_FRAMES:
                frames.append(x)
    return [x / FPS for x in frames]


def grid_of(intervals):
    counted = [(s, e, b) for s, e, b in intervals if b]
    beats = sum(b for _, _, b in counted)
    frames = sum(e - s for s, e, _ in counted)
    return 60.0 * FPS * beats / frames, min(s for s, _, _ in intervals) / FPS


def unit_grid(intervals, take_s):
    """Beats spread evenly over each unit; gaps between units and the take's ends use the
    neighbouring unit's period."""
    beats, period = [], None
    for s, e, b in sorted(intervals):
        s, e = s / FPS, e / FPS
        if period is None and not b:
            continue
        if beats and s > beats[-1] + 1e-6:  # a gap between units: keep the last period
            t = beats[-1] + period
            while t < s - 0.5 * period:
                beats.append(t)
                t += period
        n = int(b) if b else max(1, round((e - s) / period))
        period = (e - s) / n
        if not beats:  # before the first unit, back to the take's start
            t = s - period
            while t > 0:
                beats.insert(0, t)
                t -= period
        beats += [s + k * period for k in range(n)]
        last_end = e
    t = last_end
    while t <= take_s + period:
        beats.append(t)
        t += period
    beats = [round(x, 6) for x in beats]
    first = min(range(len(beats)), key=lambda i: abs(beats[i] - min(iv[0] for iv in intervals) / FPS))
    bpm = 60.0 * (len(beats) - 1) / (beats[-1] - beats[0])
    downs = beats[first % 4::4]
    eights = beats[first % 8::8]
    return {"tempo": {"bpm": bpm, "confidence": 1.0}, "meter": 4, "beats": beats, "downbeats": downs,
            "eight_counts": eights, "tracker": "annotation"}


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", default=os.path.join(root, "build", "choreoseg"))
    ap.add_argument("--data", default=os.path.join(os.path.dirname(root), "shared", "data"))
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--grid", choices=["count", "units"], default="count")
    args = ap.parse_args()
    cn = os.path.join(args.data, "choreonet")
    takes = read_intervals(os.path.join(cn, "movement_interval.csv"))
    rows, pooled = [], {m: [0, 0, 0] for m in METHODS}  # matched, predicted, truth
    with tempfile.TemporaryDirectory() as tmp:
        for take in TAKES:
            c3d = os.path.join(cn, "raw_c3d", take + ".c3d")
            if not os.path.exists(c3d) or take not in takes:
                continue
            iv = takes[take]
            truth = truth_of(iv)
            bpm, first = grid_of(iv)
            tpath = os.path.join(tmp, take + ".truth.txt")
            with open(tpath, "w") as f:
                f.write("".join(f"{t:.4f}\n" for t in truth))
            cells = []
            if args.grid == "units":
                frames = json.loads(run([args.bin, "inspect", c3d]).stdout)["frames"]
                gpath = os.path.join(tmp, take + ".grid.json")
                with open(gpath, "w") as f:
                    json.dump(unit_grid(iv, frames / FPS), f)
                src = ["--grid", gpath]
            else:
                src = ["--bpm", f"{bpm:.4f}", "--first-beat", f"{first:.4f}"]
            for m in METHODS:
                seg = os.path.join(tmp, f"{take}.{m}.json")
                run([args.bin, "segment", c3d] + src + ["--method", m, "-o", seg])
                r = run([args.bin, "eval", "boundaries", "--truth", tpath, "--pred", seg,
                         "--from", f"{truth[0] - 1e-6:.6f}", "--to", f"{truth[-1] + 1e-6:.6f}"])
                s = json.loads(r.stdout)
                matched, npred, ntruth = s["matched"], s["predicted_count"], s["truth_count"]
                for k, v in enumerate((matched, npred, ntruth)):
                    pooled[m][k] += v
                cells.append((s["precision"], s["recall"], s["f1"]))
            rows.append((take, len(truth), bpm, cells))
    if not rows:
        sys.exit(f"no C3D takes found under {cn}")
    head = ["take", "boundaries", "count bpm"] + [f"{m} P/R/F1" for m in METHODS]
    lines = [head]
    for take, n, bpm, cells in rows:
        lines.append([take, str(n), f"{bpm:.1f}"] + [f"{p:.2f} / {r:.2f} / {f:.2f}" for p, r, f in cells])
    tot = ["pooled", str(sum(r[1] for r in rows)), ""]
    for m in METHODS:
        a, p, t = pooled[m]
        pr, rc = (a / p if p else 0.0), (a / t if t else 0.0)
        tot.append(f"{pr:.2f} / {rc:.2f} / {(2 * pr * rc / (pr + rc) if pr + rc else 0.0):.2f}")
    lines.append(tot)
    mean = ["mean over takes", "", ""]
    for k, m in enumerate(METHODS):
        mean.append(" / ".join(f"{sum(r[3][k][i] for r in rows) / len(rows):.2f}" for i in range(3)))
    lines.append(mean)
    if args.markdown:
        print("| " + " | ".join(lines[0]) + " |")
        print("|" + "---|" * len(lines[0]))
        for l in lines[1:]:
            print("| " + " | ".join(l) + " |")
    else:
        for l in lines:
            print("  ".join(f"{c:>22}" if i > 2 else f"{c:>16}" for i, c in enumerate(l)))


if __name__ == "__main__":
    main()
