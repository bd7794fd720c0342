#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Variants of okada's boundary decision, each measured leave-one-dance-out on the 17 shared dances.

Every variant changes the features the fit sees (a transform of the C++ features that
`segment --boundary-candidates` dumps), the training material or the decoder; everything else is
the shipped procedure of fit_boundary_model.py (L2 strength and threshold chosen by a nested
leave-one-dance-out, so the held-out dance never informs them). Per variant: the out-of-fold F1
means (4/4, waltz) and the 4/4 dances', then the model fitted on all 17 applied to the generated
sample (truth grid / heard grid; `tests/cli/segment_sample_test.cpp` requires >= 0.95) and to
Perfume (`--bpm 130 --first-beat 0.42`: boundaries on aachan, kashiyuka, nocchi, where the paper's
experts found 25 primitives), the two kinds of material the fit never sees.

The tables of docs/segmentation-accuracy.md ("What was tried"), about 15 min on two busy cores
for the rows without a whole-take decode (each of those about 10 min):
    /usr/bin/python3 tools/train/boundary_variants.py [--only NAME,...] [--bin build/choreoseg]
Needs build/choreoseg, build/choreoseg-gen and ../shared/data.
"""
import argparse
import itertools
import json
import math
import os
import sys
import tempfile

import numpy as np

import fit_boundary_model as fbm

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
IX = {f: i for i, f in enumerate(fbm.FEATURES)}
PERFUME_BPM, PERFUME_FIRST_BEAT = 130.0, 0.42  # as tests/cli/segment_perfume_test.cpp
# Generated training material: a fixed set, so the figure can be rerun.
GENERATED_COUNT, GENERATED_SEED = 12, 7


# ---- take-relative forms of a feature -------------------------------------------------------

def bar_values(d, col):
    return d["X"][d["X"][:, IX["bar_line"]] == 1, col]


def rank_among_bars(d, col):
    """The share of the take's bar lines with a lower value."""
    ref = np.sort(bar_values(d, col))
    return np.searchsorted(ref, d["X"][:, col], side="left") / max(1, len(ref))


def z_among_bars(d, col):
    v = bar_values(d, col)
    return (d["X"][:, col] - v.mean()) / (v.std() + 1e-9)


def off_beat_repetition(d):
    """The repetition change at the beats where no unit starts in this data (4/4: beats 2 and 4;
    3/4: beats 2 and 3), between the take's first and last bar line: the cue's level in a take
    whatever share of its bar lines start a unit."""
    r, m = d["repetition_by_beat"], d["meter"]
    bars = d["beats"][d["X"][:, IX["bar_line"]] == 1].astype(int)
    idx = np.arange(len(r))
    rel = (idx - bars[0] % m) % m
    off = (rel != 0) & ~((m == 4) & (rel == 2)) & (r >= 0) & (idx >= bars.min()) & (idx <= bars.max())
    return r[off]


def at_bar_offset(d, name, bars):
    """The feature at the candidate `bars` bar lines later (0 where there is none)."""
    v = d["X"][:, IX[name]]
    pos = {int(b): i for i, b in enumerate(d["beats"])}
    sh = bars * d["meter"]
    return np.array([v[pos[int(b) + sh]] if int(b) + sh in pos else 0.0 for b in d["beats"]])


def add(fn):
    return lambda d: np.hstack([d["X"], np.column_stack(fn(d))])


def replace(fn):
    def out(d):
        x = d["X"].copy()
        for col, v in fn(d).items():
            x[:, col] = v
        return x
    return out


R, POSE, SPEED = IX["repetition"], IX["pose_change"], IX["speed_change"]


def col(d, name):
    return d["X"][:, IX[name]]


# ---- a semi-Markov decoder with a prior on unit length --------------------------------------

MAX_HALF_BARS = 8  # unit lengths in half bars, 0.5-4 bars; longer ones share the last bin
LENGTH_SMOOTHING = 0.5  # added to every bin's count: no length is impossible
DP_ALPHAS = [0.0, 0.5, 1.0, 2.0]  # weight of the log prior against the log-odds
DP_LAMBDAS = [0.1, 0.3, 1.0]  # the L2 strengths the shipped fit chooses on this data (fewer: the DP is slow)


def length_log_prior(dances, meter):
    c = np.full(MAX_HALF_BARS + 1, LENGTH_SMOOTHING)
    c[0] = 0.0
    for d in dances:
        if d["meter"] == meter:
            for beats in np.diff(d["truth"]) / d["period"]:
                c[min(MAX_HALF_BARS, max(1, int(round(2 * beats / meter))))] += 1
    lp = np.log(np.maximum(c / c.sum(), 1e-300))
    lp[0] = -np.inf
    return lp


def dp_decode(d, w, threshold, alpha, lp):
    """The boundary set maximising the sum of (log-odds - log-odds of the threshold) over its
    boundaries plus alpha times the log prior of the units between them (first and last gap free)."""
    nf = len(w) - 3
    z = w[0] + d["X"] @ w[1:1 + nf] - math.log(threshold / (1 - threshold))
    w_long, w_short = w[1 + nf], w[2 + nf]
    b, m = d["beats"], d["meter"]
    best, back = np.full(len(b), -np.inf), np.full(len(b), -1)
    for i in range(len(b)):
        best[i] = z[i] + w_long
        gaps = b[i] - b[:i]
        ok = gaps >= fbm.MIN_SEGMENT_BEATS - 1e-6
        if ok.any():
            bars = gaps / m
            zz = z[i] + np.where(bars >= fbm.LONG_GAP_BARS, w_long, 0.0) + np.where(bars < fbm.SHORT_GAP_BARS, w_short, 0.0)
            bins = np.minimum(MAX_HALF_BARS, np.maximum(1, np.round(2 * gaps / m).astype(int)))
            tot = np.where(ok, best[:i] + zz + alpha * lp[bins], -np.inf)
            j = int(np.argmax(tot))
            if tot[j] > best[i]:
                best[i], back[i] = tot[j], j
    return fbm.best_path(best, back, d["times"])


def fit_dp(dances):
    best = None
    for lam in DP_LAMBDAS:
        f1 = {}
        for held in dances:
            train = [x for x in dances if x is not held]
            w = fbm.fit_fixed(train, lam)
            lp = length_log_prior(train, held["meter"])
            for t, a in itertools.product(fbm.THRESHOLDS, DP_ALPHAS):
                pred = dp_decode(held, w, t, a, lp)
                f1.setdefault((t, a), {})[held["name"]] = fbm.score(held["truth"], pred, 0.5 * held["period"])[2]
        for (t, a), v in f1.items():
            s = fbm.meter_mean(v, dances)
            if best is None or s > best[3] + 1e-12:
                best = (lam, t, a, s)
    lam, t, a, _ = best
    lps = {m: length_log_prior(dances, m) for m in (3, 4)}
    w = fbm.fit_fixed(dances, lam)
    return {"w": w, "threshold": t, "lambda": lam, "decode": lambda d: dp_decode(d, w, t, a, lps[d["meter"]])}


# ---- one threshold per meter, folded into the triple-meter weight ----------------------------

def fit_per_meter_threshold(dances):
    best = None
    for lam in fbm.LAMBDAS:
        f1 = {t: {} for t in fbm.THRESHOLDS}
        for held in dances:
            w = fbm.fit_fixed([d for d in dances if d is not held], lam)
            for t in fbm.THRESHOLDS:
                f1[t][held["name"]] = fbm.dance_f1(held, w, t)
        for t4, t3 in itertools.product(fbm.THRESHOLDS, fbm.THRESHOLDS):
            s = np.mean([np.mean([f1[t4 if d["meter"] == 4 else t3][d["name"]] for d in dances if d["meter"] == m])
                         for m in (3, 4)])
            if best is None or s > best[3] + 1e-12:
                best = (lam, t4, t3, s)
    lam, t4, t3, _ = best
    w = fbm.fit_fixed(dances, lam).copy()
    w[1 + IX["triple_meter"]] += math.log(t4 / (1 - t4)) - math.log(t3 / (1 - t3))
    return {"w": w, "threshold": t4, "lambda": lam}


# ---- the take's edges: the opening and closing units --------------------------------------

def bars_to_take_end(d):
    return (d["take_end_s"] - d["times"]) / d["period"] / d["meter"]


def bars_from_take_start(d):
    return (d["times"] - d["take_start_s"]) / d["period"] / d["meter"]


CLOSING_BARS, OPENING_BARS = 4.0, 2.0  # a closing 16-count, an opening 8-count
# Bar lines sit on whole bars from the take's edges; the JSON's rounded fps moves them by 1e-5 bar.
EDGE_TOLERANCE_BARS = 0.01


def closing_ramp(d):
    """1 at the take's end, falling to 0 CLOSING_BARS before it."""
    return np.clip(1 - bars_to_take_end(d) / CLOSING_BARS, 0, 1)


def opening_ramp(d):
    """1 just after the take's start (0 on its first beat), falling to 0 OPENING_BARS after it."""
    b = bars_from_take_start(d)
    return np.where(b > EDGE_TOLERANCE_BARS, np.clip(1 - b / OPENING_BARS, 0, 1), 0.0)


def fit_whole_take(dances):
    model = fbm.fit(dances, "whole_take")
    return dict(model, decode=lambda d: fbm.decode_model(d, model))


# ---- the variants ----------------------------------------------------------------------------

VARIANTS = [
    ("shipped: all 12 features, one model for both meters", {}),
    ("+ generated dances in the fit (choreoseg-gen sample-set, 12)", {"generated": True}),
    ("+ repetition as a rank among the take's bar lines", {"x": add(lambda d: [rank_among_bars(d, R)])}),
    ("+ the same, and it for pose and speed change",
     {"x": add(lambda d: [rank_among_bars(d, c) for c in (R, POSE, SPEED)])}),
    ("+ repetition as a z-score among the take's bar lines", {"x": add(lambda d: [z_among_bars(d, R)])}),
    ("+ z-scores of repetition, pose and speed change",
     {"x": add(lambda d: [z_among_bars(d, c) for c in (R, POSE, SPEED)])}),
    ("repetition as that z-score instead of raw", {"x": replace(lambda d: {R: z_among_bars(d, R)})}),
    ("repetition minus the take's off-beat median, instead of raw",
     {"x": replace(lambda d: {R: col(d, "repetition") - np.median(off_beat_repetition(d))})}),
    ("repetition over the take's off-beat median, instead of raw",
     {"x": replace(lambda d: {R: col(d, "repetition") / np.median(off_beat_repetition(d))})}),
    ("+ repetition minus the off-beat median (both forms)",
     {"x": add(lambda d: [col(d, "repetition") - np.median(off_beat_repetition(d))])}),
    ("+ the take's off-beat median itself",
     {"x": add(lambda d: [np.full(len(d["X"]), np.median(off_beat_repetition(d)))])}),
    ("+ pose change x 8-count", {"x": add(lambda d: [col(d, "pose_change") * col(d, "eight_count")])}),
    ("+ pose, speed and repetition x 8-count",
     {"x": add(lambda d: [col(d, n) * col(d, "eight_count") for n in ("pose_change", "speed_change", "repetition")])}),
    ("+ repetition at the bar lines 1 bar before and after",
     {"x": add(lambda d: [at_bar_offset(d, "repetition", k) for k in (-1, 1)])}),
    ("+ repetition at the bar lines 1 and 2 bars before and after",
     {"x": add(lambda d: [at_bar_offset(d, "repetition", k) for k in (-2, -1, 1, 2)])}),
    ("one threshold per meter (inner choice of both)", {"fit": fit_per_meter_threshold}),
    ("semi-Markov decoding with a unit-length prior (inner choice of its weight)", {"fit": fit_dp}),
    ("whole-take decode, prior by start phase, centred (fit_boundary_model.py --decoder whole_take)",
     {"fit": fit_whole_take}),
    ("+ closing ramp (last 4 bars of the take)", {"x": add(lambda d: [closing_ramp(d)])}),
    ("+ closing ramp and opening ramp (first 2 bars)", {"x": add(lambda d: [closing_ramp(d), opening_ramp(d)])}),
    ("+ closing (< 3 bars to the end) and opening (first 2 bars) indicators",
     {"x": add(lambda d: [(bars_to_take_end(d) < 3 - EDGE_TOLERANCE_BARS).astype(float),
                          ((bars_from_take_start(d) > EDGE_TOLERANCE_BARS) & (bars_from_take_start(d) < 2 - EDGE_TOLERANCE_BARS)).astype(float)])}),
    ("+ one indicator per bar of the last 4 to the end",
     {"x": add(lambda d: [((bars_to_take_end(d) >= k) & (bars_to_take_end(d) < k + 1 - EDGE_TOLERANCE_BARS)).astype(float)
                          for k in range(4)])}),
]


def load_generated(binary, gen_binary, tmp):
    folder = os.path.join(tmp, "generated")
    fbm.run([gen_binary, "sample-set", "--out", folder, "--count", str(GENERATED_COUNT), "--seed", str(GENERATED_SEED)])
    return [load_sample(binary, os.path.join(folder, f"{k:03d}"), f"gen{k:03d}", "grid", tmp) for k in range(GENERATED_COUNT)]


def load_sample(binary, folder, name, grid, tmp):
    tj = json.load(open(os.path.join(folder, "truth.json")))
    src = ["--grid", os.path.join(folder, "truth.json")] if grid == "grid" else ["--audio", os.path.join(folder, "song.wav")]
    d = {"name": name, "meter": 4, "period": 60.0 / tj["tempo"]["bpm"], "truth": [b["audio_time_s"] for b in tj["boundaries"]],
         "segment_args": [os.path.join(folder, "dance.bvh"), "--offset", str(tj["offset_s"])] + src}
    return fbm.load_candidates(binary, d, tmp)


def load_perfume(binary, data, tmp):
    out = []
    for who in ("aachan", "kashiyuka", "nocchi"):
        bvh = os.path.join(data, "perfume", who + ".bvh")
        if not os.path.exists(bvh):
            return []
        d = {"name": who, "meter": 4, "period": 60.0 / PERFUME_BPM, "truth": [],
             "segment_args": [bvh, "--bpm", repr(PERFUME_BPM), "--first-beat", repr(PERFUME_FIRST_BEAT)]}
        out.append(fbm.load_candidates(binary, d, tmp))
    return out


def with_x(sets, fn):
    return [[dict(d, X=fn(d)) for d in s] for s in sets]


def evaluate(spec, dwm, sample, generated, perfume):
    fn = spec.get("x", lambda d: d["X"])
    dwm, sample, generated, perfume = with_x([dwm, sample, generated, perfume], fn)
    fit = spec.get("fit", fbm.fit)
    extra = generated if spec.get("generated") else []

    def decoded(model, d):
        return model["decode"](d) if "decode" in model else fbm.decode(d, model["w"], model["threshold"])

    f1 = {}
    for d in dwm:
        model = fit([o for o in dwm if o is not d] + extra)
        f1[d["name"]] = fbm.score(d["truth"], decoded(model, d), 0.5 * d["period"])[2]
    full = fit(dwm + extra)
    samp = [fbm.score(s["truth"], decoded(full, s), 0.5 * s["period"])[2] for s in sample]
    counts = [len(decoded(full, p)) for p in perfume]
    four = [f1[d["name"]] for d in dwm if d["meter"] == 4]
    three = [f1[d["name"]] for d in dwm if d["meter"] == 3]
    return np.mean(four), np.mean(three), four, samp, counts


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "choreoseg"))
    ap.add_argument("--gen-bin", default=os.path.join(ROOT, "build", "choreoseg-gen"))
    ap.add_argument("--data", default=os.path.join(ROOT, "..", "shared", "data"))
    ap.add_argument("--only", default="", help="comma-separated row numbers (1 = shipped)")
    args = ap.parse_args()
    if not os.path.isdir(os.path.join(args.data, "dance_with_melody")):
        sys.exit("no Dance-with-Melody data at " + args.data)
    tmp = tempfile.mkdtemp(prefix="choreoseg-variants-")
    dwm = fbm.load_all(args.bin, args.data, tmp)
    sample_dir = os.path.join(ROOT, "data", "sample")
    sample = [load_sample(args.bin, sample_dir, "sample", g, tmp) for g in ("grid", "audio")]
    generated = load_generated(args.bin, args.gen_bin, tmp)
    perfume = load_perfume(args.bin, args.data, tmp)
    only = {int(k) for k in args.only.split(",") if k}
    print("| variant | 4/4 | waltz | 4/4 per dance (C_2 C_6 C_7 R_2 R_4 R_5 R_6) | sample (truth / heard grid) "
          "| Perfume boundaries |")
    print("|---|---|---|---|---|---|")
    for k, (name, spec) in enumerate(VARIANTS, start=1):
        if only and k not in only:
            continue
        four, three, per, samp, counts = evaluate(spec, dwm, sample, generated, perfume)
        print(f"| {name} | {four:.3f} | {three:.3f} | {' '.join(f'{v:.2f}' for v in per)} | "
              f"{samp[0]:.2f} / {samp[1]:.2f} | {', '.join(map(str, counts)) or '—'} |", flush=True)


if __name__ == "__main__":
    main()
