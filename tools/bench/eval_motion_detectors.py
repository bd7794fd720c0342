#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Accuracy of the motion detectors (symmetry switches, touch-downs) on generated samples.

Generates varied procedural dances with `choreoseg-gen sample` (seed x fps x bpm), runs
`choreoseg inspect` with its default parameters on each, and matches the candidates to the
truth one-to-one within a tolerance. Prints a Markdown table (docs/benchmarks-motion.md).

    python3 tools/bench/eval_motion_detectors.py --build build [--seeds 1-6] [--out DIR]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

TIGHT_TOLERANCE_S = 0.1  # a tenth of a second, whatever the tempo
# The refiner snaps a candidate to the nearest beat within half a beat, so a candidate
# closer than half a beat to its true boundary ends up on the right beat.
SNAP_TOLERANCE_BEATS = 0.5


def match(found, truth, tol):
    """Greedy one-to-one matching of sorted frame lists; returns (hits, errors in frames)."""
    used = [False] * len(found)
    hits, errors = 0, []
    for t in truth:
        best = None
        for i, f in enumerate(found):
            if not used[i] and abs(f - t) <= tol and (best is None or abs(f - t) < abs(found[best] - t)):
                best = i
        if best is not None:
            used[best] = True
            hits += 1
            errors.append(found[best] - t)
    return hits, errors


def evaluate(build, out_dir, seed, fps, bpm):
    sample = os.path.join(out_dir, f"s{seed}_f{fps}_b{bpm}")
    subprocess.run([os.path.join(build, "choreoseg-gen"), "sample", "--out", sample, "--seed", str(seed),
                    "--fps", str(fps), "--bpm", str(bpm)], check=True, capture_output=True)
    got = json.loads(subprocess.run([os.path.join(build, "choreoseg"), "inspect", os.path.join(sample, "dance.bvh")],
                                    check=True, capture_output=True, text=True).stdout)
    truth = json.load(open(os.path.join(sample, "truth.json")))
    det = got["detectors"]
    tolerances = (TIGHT_TOLERANCE_S * fps, SNAP_TOLERANCE_BEATS * 60.0 / bpm * fps)
    r = {}
    for becomes, key in (("asymmetric", "first_frame"), ("symmetric", "last_frame")):
        want = [run[key] + (1 if key == "last_frame" else 0) for run in truth["asymmetric_runs"]]
        have = [c["frame"] for c in det["symmetry"]["candidates"] if c["becomes"] == becomes]
        r.setdefault("sym", []).append(([match(have, want, t) for t in tolerances], len(have), len(want), fps))
    for foot, side in (("LeftFoot", "left"), ("RightFoot", "right")):
        want = [f["frame"] for f in truth["footfalls"][foot]]
        have = [c["frame"] for c in det["footsteps"]["candidates"] if c["foot"] == side]
        r.setdefault("step", []).append(([match(have, want, t) for t in tolerances], len(have), len(want), fps))
    return r, fps


def summarise(rows):
    tight = sum(m[0][0] for m, _, _, _ in rows)
    snap = sum(m[1][0] for m, _, _, _ in rows)
    found = sum(n for _, n, _, _ in rows)
    truth = sum(t for _, _, t, _ in rows)
    errs_ms = [1000.0 * e / fps for m, _, _, fps in rows for e in m[1][1]]
    return tight, snap, found, truth, errs_ms


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default="build")
    ap.add_argument("--seeds", default="1-6", help="inclusive range, e.g. 1-6")
    ap.add_argument("--fps", default="30,60,120")
    ap.add_argument("--bpm", default="90,120,150")
    ap.add_argument("--out", help="keep the generated samples here (default: a temporary directory)")
    a = ap.parse_args()
    lo, hi = (int(x) for x in a.seeds.split("-"))
    fps_list = [int(x) for x in a.fps.split(",")]
    bpm_list = [int(x) for x in a.bpm.split(",")]
    scratch = None if a.out else tempfile.TemporaryDirectory(prefix="choreoseg-eval-motion-")
    out_dir = a.out or scratch.name
    per_fps = {}
    for seed in range(lo, hi + 1):
        for fps in fps_list:
            for bpm in bpm_list:
                r, _ = evaluate(a.build, out_dir, seed, fps, bpm)
                d = per_fps.setdefault(fps, {"sym": [], "step": []})
                d["sym"] += r["sym"]
                d["step"] += r["step"]
    print(f"Samples: seeds {lo}-{hi} x bpm {a.bpm}, rows per frame rate. Matched one-to-one within "
          f"{TIGHT_TOLERANCE_S} s, and within {SNAP_TOLERANCE_BEATS} beat (lands on the right beat "
          f"after snapping); errors (found - true) over the half-beat matches.\n")
    print("| detector | fps | truth | found | recall / precision @0.1 s | recall / precision @1/2 beat "
          "| mean error (ms) | max abs error (ms) |")
    print("|---|---|---|---|---|---|---|---|")
    for kind, name in (("sym", "symmetry switches"), ("step", "touch-downs")):
        for fps in fps_list:
            tight, snap, found, truth, errs = summarise(per_fps[fps][kind])
            mean = sum(errs) / len(errs) if errs else float("nan")
            worst = max((abs(e) for e in errs), default=0.0)
            f = max(found, 1)
            print(f"| {name} | {fps} | {truth} | {found} | {tight / truth:.3f} / {tight / f:.3f} | "
                  f"{snap / truth:.3f} / {snap / f:.3f} | {mean:+.0f} | {worst:.0f} |")


if __name__ == "__main__":
    sys.exit(main())
