#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Fit the weights of `okada`'s boundary decision (fusion/boundary_model.h) on Dance with Melody.

For every dance of ../shared/data/dance_with_melody (7 in 4/4, 10 waltzes) `choreoseg segment
--boundary-candidates` runs on the annotation grid (the truth's own constant-tempo grid, the
clock of SOURCES.md: offset start/25 s, fps = frames * 25 / (end - start)) and lists every
candidate with the features the C++ computed. A candidate is a positive when a ChoreoNet unit
starts within half a beat of it.

The model is an L2-regularised logistic regression (Newton's method, deterministic) over those
features plus two gap features (the bars since the previous boundary: >= 2, < 1; teacher-forced
from the truth while fitting, the decoder's own boundaries at run time). The L2 strength and the
decision threshold are chosen by leave-one-dance-out over the dances the fit sees (nested inside
any outer leave-one-dance-out), maximising the mean F1 of the two meters (each meter's dances
averaged first, so ten waltzes do not outvote seven 4/4 dances).

`--decoder whole_take` fits the same model but decodes the whole take at once
(fusion/boundary_sequence.h): the boundary set maximising its boundaries' log-odds against the
threshold plus a weight times the log prior of each unit's length (in half bars, given where in
the 8-count the unit starts), the prior counted from the fitted dances' truth per meter; the
weight is chosen by the same nested leave-one-dance-out, with the L2 strength and threshold.

Usage: /usr/bin/python3 tools/train/fit_boundary_model.py [--bin build/choreoseg] [--data DIR]
       [--json model.json] [--header fusion/src/boundary_model_defaults.h] [--decoder whole_take]
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

# The evaluation protocol (clocks, truth files, one-to-one scoring) is the accuracy script's.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "accuracy"))
from segmentation_table import annotation_grid, read_cau, run, score  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
DANCES = [("DANCE_C_2", 4), ("DANCE_C_6", 4), ("DANCE_C_7", 4), ("DANCE_R_2", 4), ("DANCE_R_4", 4),
          ("DANCE_R_5", 4), ("DANCE_R_6", 4)] + [(f"DANCE_W_{k}", 3) for k in range(1, 11)]
FEATURES = ["eight_count", "bar_line", "phrase_start", "phrase_last_bar", "symmetry", "symmetry_strength",
            "footstep_rule", "footstep", "repetition", "pose_change", "speed_change", "triple_meter"]
LONG_GAP_BARS, SHORT_GAP_BARS = 2.0, 1.0  # as kLongGapBars, kShortGapBars in boundary_model.h
NO_PREVIOUS_BEATS = 1000.0                # kNoPreviousBoundaryBeats
MIN_SEGMENT_BEATS = 2.0                   # SegmentParams::min_segment_beats
# Chosen by the inner leave-one-dance-out. A grid fixed before looking: L2 strengths a decade
# apart around 1 (features are 0-1 or about 1), thresholds around the even odds.
LAMBDAS = [0.1, 0.3, 1.0, 3.0, 10.0, 30.0]
THRESHOLDS = [0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6]
# The whole-take decoder (boundary_sequence.h). Its prior's weight: none, half, as much as, twice
# the log-odds; fewer L2 strengths (those the left-to-right fit chooses on this data), since the
# decode is quadratic in the candidates.
PRIOR_WEIGHTS = [0.0, 0.5, 1.0, 2.0]
WHOLE_TAKE_LAMBDAS = [0.1, 0.3, 1.0]
MAX_UNIT_HALF_BARS = 8       # kMaxUnitHalfBars
EIGHT_COUNT_HALF_BARS = 4    # kEightCountHalfBars
LENGTH_SMOOTHING = 0.5       # added to every length's count: no length is impossible


def dance_setup(data, dance, meter, tmp):
    """The clock, grid file and truth of one dance (the protocol of docs/segmentation-accuracy.md)."""
    dwm = os.path.join(data, "dance_with_melody")
    start, end, period, truth_all = read_cau(os.path.join(dwm, "derived_cau_boundaries", dance + ".cau.csv"))
    skel = os.path.join(dwm, dance, "skeletons.json")
    frames = json.load(open(skel))["length"]
    offset, fps = start / 25.0, frames * 25.0 / (end - start)
    hi = offset + (frames - 1) / fps
    grid = os.path.join(tmp, dance + ".annotation.json")
    json.dump(annotation_grid(offset, period, meter, hi + 60), open(grid, "w"))
    truth = [t for t in truth_all if offset - 1e-6 <= t <= hi + 1e-6]
    args = [skel, "--fps", repr(fps), "--grid", grid, "--offset", repr(offset)]
    return {"name": dance, "meter": meter, "period": period, "truth": truth, "segment_args": args}


def load_candidates(binary, d, tmp, extra=()):
    out = os.path.join(tmp, d["name"] + ".candidates.json")
    run([binary, "segment"] + d["segment_args"] + ["--boundary-candidates", "-o", out] + list(extra))
    j = json.load(open(out))
    cands = j["boundary_candidates"]
    d["beats"] = np.array([c["beat"] for c in cands], dtype=float)
    d["times"] = np.array([c["audio_time_s"] for c in cands])
    d["X"] = np.array([[c["features"][f] for f in FEATURES] for c in cands], dtype=float)
    tol = 0.5 * d["period"]
    d["y"] = np.array([any(abs(t - x) <= tol + 1e-9 for t in d["truth"]) for x in d["times"]], dtype=float)
    d["repetition_by_beat"] = np.array([-1.0 if v is None else v for v in j.get("repetition_change", [])])
    # The take's extent on the music's clock (for features that look at the take's edges).
    d["take_start_s"] = float(j["offset_s"])
    d["take_end_s"] = float(j["offset_s"]) + j["mocap"]["frames"] / j["mocap"]["fps"]
    return d


def unit_length_bin(beats, meter):
    """As unit_length_bin in boundary_sequence.cpp: half bars, rounded half up, 1..8."""
    return min(MAX_UNIT_HALF_BARS, max(1, int(math.floor(2.0 * beats / meter + 0.5))))


def eight_count_phase(beat, origin, meter):
    """As eight_count_phase in boundary_sequence.cpp: the half bar of the 8-count the beat lies in."""
    return min(EIGHT_COUNT_HALF_BARS - 1, (2 * ((int(beat) - int(origin)) % (2 * meter))) // meter)


def eight_count_origin(d):
    e8 = d["beats"][d["X"][:, FEATURES.index("eight_count")] == 1]
    return int(e8[0]) if len(e8) else 0


def length_log_prior(dances, meter):
    """log P(unit length | start phase) from the truth of `dances` of this meter, centred per phase
    (its expectation under itself is 0), index [phase][half bars]; index 0 unused (0)."""
    c = np.full((EIGHT_COUNT_HALF_BARS, MAX_UNIT_HALF_BARS + 1), LENGTH_SMOOTHING)
    c[:, 0] = 0.0
    for d in dances:
        if d["meter"] != meter:
            continue
        origin = eight_count_origin(d)
        beats = d["beats"][0] + (np.asarray(d["truth"]) - d["times"][0]) / d["period"]
        for a, b in zip(beats[:-1], beats[1:]):
            c[eight_count_phase(round(a), origin, meter), unit_length_bin(b - a, meter)] += 1
    p = c / c.sum(axis=1, keepdims=True)
    lp = np.zeros_like(p)
    lp[:, 1:] = np.log(p[:, 1:])
    lp[:, 1:] += -(p[:, 1:] * lp[:, 1:]).sum(axis=1, keepdims=True)
    return lp


def whole_take_decode(d, w, threshold, weight, lp):
    """The C++ decision with a whole_take model (boundary_sequence.cpp decide_whole_take):
    accepted candidate times. `lp` the meter's length_log_prior (None: no prior)."""
    nf = len(w) - 3
    z = w[0] + d["X"] @ w[1:1 + nf] - math.log(threshold / (1 - threshold))
    w_long, w_short = w[1 + nf], w[2 + nf]
    b, m = d["beats"], d["meter"]
    origin = eight_count_origin(d)
    phase = np.array([eight_count_phase(x, origin, m) for x in b], dtype=int)
    n = len(b)
    best, back = np.full(n, -np.inf), np.full(n, -1)
    for i in range(n):
        best[i] = z[i] + w_long
        if i == 0:
            continue
        gaps = b[i] - b[:i]
        bars = gaps / m
        tot = best[:i] + z[i] + np.where(bars >= LONG_GAP_BARS, w_long, 0.0) + np.where(bars < SHORT_GAP_BARS, w_short, 0.0)
        if lp is not None:
            bins = np.array([unit_length_bin(g, m) for g in gaps])
            tot = tot + weight * lp[phase[:i], bins]
        tot = np.where(gaps >= MIN_SEGMENT_BEATS - 1e-6, tot, -np.inf)
        j = int(np.argmax(tot))
        if tot[j] > best[i]:
            best[i], back[i] = tot[j], j
    return best_path(best, back, d["times"])


def best_path(best, back, times):
    """The boundary times of a whole-take decode: from the best-scoring last boundary back
    through its predecessors (back[i] = -1: none). No boundary when nothing scores above 0."""
    if len(best) == 0 or best.max() <= 0:
        return []
    i, out = int(np.argmax(best)), []
    while i >= 0:
        out.append(times[i])
        i = back[i]
    return out[::-1]


def gap_columns(gap_beats, meter):
    bars = np.asarray(gap_beats, dtype=float) / meter
    return np.stack([(bars >= LONG_GAP_BARS).astype(float), (bars < SHORT_GAP_BARS).astype(float)], axis=1)


def teacher_gaps(d):
    """Beats since the previous true boundary among the candidates (what the decoder sees when it is right)."""
    gaps, last = [], None
    for b, y in zip(d["beats"], d["y"]):
        gaps.append(NO_PREVIOUS_BEATS if last is None else b - last)
        if y:
            last = b
    return np.array(gaps)


def design(d):
    return np.hstack([d["X"], gap_columns(teacher_gaps(d), d["meter"])])


def fit_logistic(X, y, lam):
    """L2-regularised logistic regression by Newton's method; the bias is not penalised."""
    A = np.hstack([np.ones((len(X), 1)), X])
    w = np.zeros(A.shape[1])
    reg = np.full(A.shape[1], lam)
    reg[0] = 0.0
    for _ in range(100):
        p = 1.0 / (1.0 + np.exp(-A @ w))
        g = A.T @ (p - y) + reg * w
        H = (A * (p * (1 - p))[:, None]).T @ A + np.diag(reg) + 1e-9 * np.eye(len(w))
        step = np.linalg.solve(H, g)
        w -= step
        if np.max(np.abs(step)) < 1e-10:
            break
    return w


def decode(d, w, threshold):
    """The C++ decision (boundary_model.cpp decide_at), left to right: accepted candidate times.
    `w` is bias, one weight per column of d["X"], long gap, short gap."""
    nf = len(w) - 3
    bias, wf, w_long, w_short = w[0], w[1:1 + nf], w[1 + nf], w[2 + nf]
    last, out = None, []
    for b, t, x in zip(d["beats"], d["times"], d["X"]):
        gap = NO_PREVIOUS_BEATS if last is None else b - last
        bars = gap / d["meter"]
        z = bias + wf @ x + (w_long if bars >= LONG_GAP_BARS else 0.0) + (w_short if bars < SHORT_GAP_BARS else 0.0)
        p = 1.0 / (1.0 + math.exp(-z))
        if p >= threshold and gap >= MIN_SEGMENT_BEATS - 1e-6:
            out.append(t)
            last = b
    return out


def dance_f1(d, w, threshold):
    return score(d["truth"], decode(d, w, threshold), 0.5 * d["period"])[2]


def decode_model(d, model, threshold=None):
    """Accepted times of a fitted model (either decoder), at its threshold or `threshold`."""
    t = model["threshold"] if threshold is None else threshold
    if model.get("decoder") == "whole_take":
        return whole_take_decode(d, model["w"], t, model["prior_weight"], model["priors"].get(d["meter"]))
    return decode(d, model["w"], t)


def meter_mean(f1_by_dance, dances):
    by = {}
    for d in dances:
        by.setdefault(d["meter"], []).append(f1_by_dance[d["name"]])
    return float(np.mean([np.mean(v) for v in by.values()]))


def fit_fixed(dances, lam):
    X = np.vstack([design(d) for d in dances])
    y = np.concatenate([d["y"] for d in dances])
    return fit_logistic(X, y, lam)


def choose_hyper(dances):
    """(lambda, threshold, inner score) by leave-one-dance-out over `dances`."""
    best = None
    for lam in LAMBDAS:
        f1 = {t: {} for t in THRESHOLDS}
        for held in dances:
            w = fit_fixed([d for d in dances if d is not held], lam)
            for t in THRESHOLDS:
                f1[t][held["name"]] = dance_f1(held, w, t)
        for t in THRESHOLDS:
            s = meter_mean(f1[t], dances)
            if best is None or s > best[2] + 1e-12:
                best = (lam, t, s)
    return best


def choose_whole_take(dances):
    """(lambda, threshold, prior weight, inner score) by leave-one-dance-out over `dances`."""
    f1 = {}
    for held in dances:
        train = [d for d in dances if d is not held]
        lp = length_log_prior(train, held["meter"])
        for lam in WHOLE_TAKE_LAMBDAS:
            w = fit_fixed(train, lam)
            for t in THRESHOLDS:
                for a in PRIOR_WEIGHTS:
                    pred = whole_take_decode(held, w, t, a, lp)
                    f1.setdefault((lam, t, a), {})[held["name"]] = score(held["truth"], pred, 0.5 * held["period"])[2]
    best = None
    for key in f1:  # in grid order; ties keep the first (smaller L2, threshold, weight)
        s = meter_mean(f1[key], dances)
        if best is None or s > best[3] + 1e-12:
            best = key + (s,)
    return best


def fit(dances, decoder="left_to_right"):
    """The shipped procedure: hyperparameters by LODO over `dances`, then weights on all of them."""
    if decoder == "whole_take":
        lam, thr, a, inner = choose_whole_take(dances)
        priors = {m: length_log_prior(dances, m) for m in sorted({d["meter"] for d in dances})}
        return {"w": fit_fixed(dances, lam), "lambda": lam, "threshold": thr, "inner_score": inner,
                "decoder": decoder, "prior_weight": a, "priors": priors}
    lam, thr, inner = choose_hyper(dances)
    return {"w": fit_fixed(dances, lam), "lambda": lam, "threshold": thr, "inner_score": inner}


def model_json(model, name):
    nf = len(FEATURES)
    w = model["w"]
    out = {"name": name, "bias": float(w[0]), "weights": {f: float(w[1 + i]) for i, f in enumerate(FEATURES)},
           "long_gap": float(w[1 + nf]), "short_gap": float(w[2 + nf]), "threshold": model["threshold"],
           "l2": model["lambda"]}
    if model.get("decoder") == "whole_take":
        out["decoder"] = "whole_take"
        out["length_prior_weight"] = model["prior_weight"]
        out["length_log_prior"] = {str(m): lp.tolist() for m, lp in model["priors"].items()}
    return out


def header_text(mj, provenance):
    ws = ", ".join(f"{mj['weights'][f]:.6f}" for f in FEATURES)
    lines = ["// SPDX-License-Identifier: GPL-3.0-or-later",
             "// Written by tools/train/fit_boundary_model.py --header; do not edit by hand.",
             "// The shipped weights of okada's boundary decision (boundary_model.h)."]
    lines += ["// " + l for l in provenance]
    lines += ["#pragma once", "", "#include <array>", "", '#include "choreoseg/fusion/boundary_features.h"', "",
              "namespace choreoseg::fusion::defaults {", "",
              f'inline constexpr const char* kBoundaryModelName = "{mj["name"]}";',
              f"inline constexpr double kBias = {mj['bias']:.6f};",
              "// " + ", ".join(FEATURES),
              f"inline constexpr std::array<double, kBoundaryFeatureCount> kWeights{{{ws}}};",
              f"inline constexpr double kLongGapWeight = {mj['long_gap']:.6f};",
              f"inline constexpr double kShortGapWeight = {mj['short_gap']:.6f};",
              f"inline constexpr double kThreshold = {mj['threshold']:.6f};", "",
              "}  // namespace choreoseg::fusion::defaults", ""]
    return "\n".join(lines)


def load_all(binary, data, tmp):
    return [load_candidates(binary, dance_setup(data, n, m, tmp), tmp) for n, m in DANCES]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "choreoseg"))
    ap.add_argument("--data", default=os.path.join(ROOT, "..", "shared", "data"))
    ap.add_argument("--json", help="write the model fitted on all dances here")
    ap.add_argument("--header", help="write it as the C++ defaults header here")
    ap.add_argument("--decoder", choices=["left_to_right", "whole_take"], default="left_to_right")
    args = ap.parse_args()
    if args.header and args.decoder != "left_to_right":
        sys.exit("--header writes the left-to-right defaults only; use --json for a whole_take model")
    if not os.path.isdir(os.path.join(args.data, "dance_with_melody")):
        sys.exit("no Dance-with-Melody data at " + args.data)
    tmp = tempfile.mkdtemp(prefix="choreoseg-fit-")
    dances = load_all(args.bin, args.data, tmp)
    model = fit(dances, args.decoder)
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip() or "unknown"
    name = f"dwm17-l2{model['lambda']:g}-t{model['threshold']:g}"
    mj = model_json(model, name)
    in_fold = {d["name"]: score(d["truth"], decode_model(d, model), 0.5 * d["period"])[2] for d in dances}
    print(json.dumps(mj, indent=2))
    print(f"inner LODO score (mean of meter means) {model['inner_score']:.3f}; in-fold F1 "
          + " ".join(f"{k[6:]} {v:.2f}" for k, v in in_fold.items()), file=sys.stderr)
    if args.json:
        json.dump(mj, open(args.json, "w"), indent=2)
    if args.header:
        prov = [f"Data: Dance with Melody, all 17 dances (7 in 4/4, 10 waltzes), annotation grid; code at {commit}.",
                f"L2 {model['lambda']:g} and threshold {model['threshold']:g} chosen by leave-one-dance-out over them",
                f"(mean of the meters' mean F1 {model['inner_score']:.3f}); the out-of-fold figures are in",
                "docs/segmentation-accuracy.md (tools/accuracy/segmentation_table.py --lodo).",
                "In-fold F1: " + ", ".join(f"{k[6:]} {v:.2f}" for k, v in in_fold.items()) + "."]
        open(args.header, "w").write(header_text(mj, prov))


if __name__ == "__main__":
    main()
