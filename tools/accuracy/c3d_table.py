#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Segmentation accuracy of `choreoseg segment` on the ChoreoNet C3D takes.

Truth: ../shared/data/choreonet/movement_interval.csv, the human choreographic-unit (CAU)
intervals inside each take, in 80 Hz frames counted from the take's first stored frame
(the ll_* takes start at C3D frame 283 or so and their intervals at 0). Boundaries are every
interval's start and end (an end within kMergeFrames of the next start is one boundary);
`NIL` (unlabelled lead-in) intervals are left out. Only boundaries inside the annotated span
(first start to last end) are scored, predictions too (`eval boundaries --from/--to`).

The takes were recorded to a count, not to their mp3, so there is no audio to hear. The grid
is built by hand from the annotation (an oracle grid, as the paper had): tempo
bpm = 60 * 80 * beats / frames over the take's intervals that carry a beat count, first beat
at the first interval's start, 4/4. The figures measure which beats each method cuts at, not
tempo finding. No parameter is tuned here: every method runs with its defaults, so there
is nothing to cross-validate.

Precision / recall / F1 with one-to-one matching at +-0.5 beat (`choreoseg eval boundaries`).

Usage: /usr/bin/python3 tools/accuracy/c3d_table.py [--bin build/choreoseg] [--data DIR] [--markdown]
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


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", default=os.path.join(root, "build", "choreoseg"))
    ap.add_argument("--data", default=os.path.join(os.path.dirname(root), "shared", "data"))
    ap.add_argument("--markdown", action="store_true")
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
            for m in METHODS:
                seg = os.path.join(tmp, f"{take}.{m}.json")
                run([args.bin, "segment", c3d, "--bpm", f"{bpm:.4f}", "--first-beat", f"{first:.4f}",
                     "--method", m, "-o", seg])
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
    head = ["take", "boundaries", "bpm"] + [f"{m} P/R/F1" for m in METHODS]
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
