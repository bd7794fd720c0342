#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Segmentation accuracy of every `choreoseg segment --method` on the Dance-with-Melody dances.

Truth: the ChoreoNet choreographic-unit (CAU) boundaries laid on the music timeline
(../shared/data/dance_with_melody/derived_cau_boundaries/*.cau.csv: every unit start plus the
last unit's end), restricted to the part of the music the take covers. Clocks: the skeleton's
frames span the choreography, frame k <-> audio start/25 + k * (end - start) / (25 * frames) s,
so offset = start/25 and fps = frames * 25 / (end - start) (26.3 fps for C_2, 18.3 for R_2,
5.9 for W_1; `--diagnose` shows why: the mocap's foot rhythm is exactly 4 beats = 50 frames on
both 4/4 dances under this clock). `--sync 25fps` keeps the third-party loader's
(start + k)/25 s instead (the waltz spans its choreography either way).

Three beat grids, reported separately:
  audio       the grid `choreoseg beats` hears in the dance's mp3 (what a user gets);
  pinned      the same heard beats with the 8-counts pinned to the first unit's start
              (`--first-downbeat`), as a user who knows where "one" is would run it;
  annotation  the uniform grid the truth itself was laid on (start_pos/25 + k * beat_period,
              8-counts from the first unit's start): a perfect grid, as the paper had;
  motion      the grid `choreoseg beats --mocap` sees in the dancer (on the skeleton clock,
              moved to the music's by the offset); only with --grids ...,motion.
Precision / recall / F1 with one-to-one matching at +-0.5 beat (of the annotation period).

The waltz (W_1) is 3/4 and is reported apart from the 4/4 mean.

`--lodo` (the headline of docs/segmentation-accuracy.md): all 17 dances of the shared subset
(7 in 4/4, 10 waltzes) on the annotation grid. For each dance, okada's boundary model is fitted on
the other 16 (tools/train/fit_boundary_model.py, its own hyperparameters by a nested
leave-one-dance-out) and scored on the held-out one; beside it the shipped model (fitted on all,
in-fold), the hand-set rules (`--no-learned-decision`), okada-paper, beats4 and beats8, and
the generated sample as a sanity check.

Usage: /usr/bin/python3 tools/accuracy/segmentation_table.py [--bin build/choreoseg]
       [--data DIR (default: ../shared/data beside the checkout)] [--markdown] [--extra "--min-segment-beats 2 ..."]
       [--sync span|25fps] [--diagnose] [--perfume] [--lodo [--decoder whole_take]] [--phrases]
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

METHODS = ["okada", "okada-paper", "beats8", "beats4", "symmetry", "footsteps", "shiratori"]
DANCES = [  # name, meter, fps with --sync 25fps (None = the file's 25 fps)
    ("DANCE_C_2", 4, None),
    ("DANCE_R_2", 4, None),
    ("DANCE_W_1", 3, 25.0 * 340 / 1439),
]


def read_cau(path):
    """(start_pos, end_pos, beat_period_s, truth times) from a derived .cau.csv."""
    text = open(path).read()
    start = int(re.search(r"start_pos=(\d+)", text).group(1))
    end = int(re.search(r"end_pos=(\d+)", text).group(1))
    period = float(re.search(r"beat_period_s=([0-9.]+)", text).group(1))
    rows = [l.split(",") for l in text.splitlines() if l and not l.startswith("#")]
    header, rows = rows[0], rows[1:]
    s, e = header.index("start_time_s"), header.index("end_time_s")
    times = [float(r[s]) for r in rows] + [float(rows[-1][e])]
    return start, end, period, times


def annotation_grid(start_s, period, meter, until_s):
    n = int((until_s - start_s) / period) + 2
    beats = [round(start_s + k * period, 6) for k in range(n)]
    return {"tempo": {"bpm": 60.0 / period, "confidence": 1.0}, "meter": meter, "beats": beats,
            "downbeats": beats[::meter], "eight_counts": beats[::2 * meter], "tracker": "annotation"}


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("failed: " + " ".join(cmd) + "\n" + r.stderr)
    return r


def score(truth, pred, tol):
    """One-to-one matching (maximum, by augmenting paths) -> (P, R, F)."""
    owner = {}

    def augment(t, seen):
        for p, x in enumerate(pred):
            if abs(x - truth[t]) <= tol + 1e-9 and p not in seen:
                seen.add(p)
                if p not in owner or augment(owner[p], seen):
                    owner[p] = t
                    return True
        return False

    matched = sum(augment(t, set()) for t in range(len(truth)))
    p = matched / len(pred) if pred else 0.0
    r = matched / len(truth) if truth else 0.0
    return p, r, (2 * p * r / (p + r) if p + r else 0.0)


def diagnose(args, dwm, tmp):
    """The clocks behind the table, in numbers: how the mocap, the truth's constant-tempo grid
    and the heard beats line up on each dance (docs/segmentation-accuracy.md, "Diagnosis")."""
    import numpy as np

    def vector_strength(times, grid_start, period):
        z = np.exp(2j * np.pi * (np.asarray(times) - grid_start) / period)
        return abs(z.mean()), np.angle(z.mean()) / (2 * np.pi)

    # How often a choreography reuses its units: the premise of the repetition cue.
    choreo = os.path.join(args.data, "choreonet", "choreography")
    for style in "CRW":
        path = os.path.join(choreo, style + ".json")
        if os.path.exists(path):
            dances = json.load(open(path))
            units = sum(len(d["movements"]) for d in dances)
            repeats = sum(len(d["movements"]) - len(set(d["movements"])) for d in dances)
            print(f"ChoreoNet {style}.json: {len(dances)} dances, {units} units, "
                  f"{repeats / units:.0%} repeat an earlier unit of the same dance")
    for dance, meter, _ in DANCES:
        start, end, period, truth_all = read_cau(os.path.join(dwm, "derived_cau_boundaries", dance + ".cau.csv"))
        skel = os.path.join(dwm, dance, "skeletons.json")
        j = json.load(open(skel))
        frames = j["length"]
        s0, span_s = start / 25.0, (end - start) / 25.0
        print(f"== {dance} ({meter}/4): {frames} frames; choreography {s0:.2f}-{end / 25:.2f} s, "
              f"{span_s / period:.1f} annotated beats of {period:.4f} s")
        # 1. The mocap's own clock: the period of foot speed, in frames.
        pos = np.array(j["skeletons"]) + np.array(j["center"])[:, None, :]
        feet = np.linalg.norm(np.diff(pos, axis=0), axis=2)[:, [9, 10, 11, 18, 19, 20]].sum(1)
        x = feet - np.convolve(feet, np.ones(51) / 51, "same")
        x -= x.mean()
        ac = np.correlate(x, x, "full")[len(x) - 1:]
        ac /= ac[0]
        lag = max(range(6, min(120, len(ac) - 1)), key=lambda l: ac[l] if ac[l] >= ac[l - 1] and ac[l] >= ac[l + 1] else -9)
        fpb_span = frames / (span_s / period)
        print(f"   mocap: foot-speed period {lag} frames = {lag / fpb_span:.2f} beats if the frames span the "
              f"choreography ({fpb_span:.2f} frames/beat, {frames / span_s:.2f} fps), "
              f"{lag / (25 * period):.2f} beats at 25 fps")
        # 2. Motion cues against the truth's grid under both clocks.
        events = {}
        for sync, fps in (("25fps", 25.0), ("span", frames / span_s)):
            if dance == "DANCE_W_1" and sync == "25fps":
                continue
            out = os.path.join(tmp, f"{dance}.{sync}.inspect.json")
            run([args.bin, "inspect", skel, "--fps", str(fps), "-o", out])
            det = json.load(open(out))["detectors"]
            cells = []
            for key in ("footsteps", "motion_beats"):
                t = [c["time_s"] + s0 for c in det[key]["candidates"]]
                if sync == "span":
                    events[key] = np.array(t)
                r, ph = vector_strength(t, s0, period)
                cells.append(f"{key} {r:.2f} (phase {ph:+.2f})")
            print(f"   vector strength vs the truth's grid, sync {sync}: " + ", ".join(cells))
        # 3. The heard beats against the truth's constant-tempo grid, over the choreography.
        g = os.path.join(tmp, dance + ".audio.json")
        if not os.path.exists(g):
            run([args.bin, "beats", os.path.join(dwm, dance, "audio.mp3"), "-o", g])
        grid = json.load(open(g))
        beats = np.array(grid["beats"])
        n_ann = int(round(span_s / period))
        ann = s0 + period * np.arange(n_ann + 1)
        near = np.array([beats[np.argmin(abs(beats - a))] for a in ann])
        dev = (near - ann) / period
        inside = beats[(beats >= s0 - period / 2) & (beats <= s0 + span_s + period / 2)]
        ibi = np.diff(inside)
        print(f"   tracker {grid['tempo']['bpm']:.2f} bpm vs truth {60 / period:.2f} bpm; {len(inside)} heard beats "
              f"for {n_ann + 1} annotated; IBIs >15% off their median: {np.mean(abs(ibi / np.median(ibi) - 1) > 0.15):.0%}; "
              f"annotated beats with a heard beat within 0.25 beat: {np.mean(abs(dev) <= 0.25):.0%}")
        # Which clock does the dancer follow? Phase of the motion events within the heard beat
        # interval around them, against their phase on the truth's constant-tempo grid.
        cells = []
        for key, t in events.items():
            i = np.clip(np.searchsorted(beats, t) - 1, 0, len(beats) - 2)
            heard_vs = abs(np.exp(2j * np.pi * (t - beats[i]) / (beats[i + 1] - beats[i])).mean())
            cells.append(f"{key} {vector_strength(t, s0, period)[0]:.2f} vs {heard_vs:.2f}")
        print("   motion events locked to the truth's grid vs to the heard beats (vector strength): " + ", ".join(cells))
        blocks = [f"{np.median(dev[k:k + 16]):+.2f}" for k in range(0, len(dev), 16)]
        print("   heard - truth grid, median per 16 beats (beats): " + " ".join(blocks))
        # 4. Where the tracker's 8-counts fall on the truth's grid, and the truth on the tracker's.
        ec = np.array([t for t in grid["eight_counts"] if s0 - period / 2 <= t <= s0 + span_s + period / 2])
        ph8 = np.round(((ec - s0) / period) % (2 * meter), 1)
        print(f"   tracker 8-count starts, in truth beats mod {2 * meter}: " + " ".join(f"{v:g}" for v in ph8))
        truth = [t for t in truth_all if t <= s0 + span_s + 1e-6]
        idx = np.interp(truth, beats, np.arange(len(beats)))
        e8 = np.array([i for i, t in enumerate(beats) if t in set(grid["eight_counts"])])
        rel = []
        for i in idx:
            prev = e8[e8 <= i + 0.5]
            rel.append((i - prev[-1]) if len(prev) else float("nan"))
        rel = np.array(rel)
        hist8 = np.bincount(np.round(rel[~np.isnan(rel)]).astype(int) % (2 * meter), minlength=2 * meter)
        frac = np.abs(rel - np.round(rel))
        # 5. How much is the bar phase: bar lines of the heard grid started on each of its beats,
        # and the heard beat nearest each of the truth grid's bar lines (a phase oracle).
        tr = [t for t in truth_all if t <= s0 + span_s + 1e-6]
        lo, hi = s0 - 1e-6, s0 + span_s + period / 2
        first = e8[0] if len(e8) else 0
        cells = []
        for k in range(meter):
            bars = [t for t in beats[(first + k) % meter::meter] if lo <= t <= hi]
            cells.append(f"+{k}: {score(tr, bars, 0.5 * period)[2]:.2f}")
        ann_bars = ann[::meter]
        nearest_bars = [beats[np.argmin(abs(beats - a))] for a in ann_bars]
        print(f"   beats4 F1 on the heard grid, bar lines shifted by k beats: {', '.join(cells)}; "
              f"truth-grid bars {score(tr, list(ann_bars), 0.5 * period)[2]:.2f}; "
              f"heard beat nearest each truth bar line {score(tr, nearest_bars, 0.5 * period)[2]:.2f}")
        # 6. Can the motion tell unit-start bar lines from the others? Pose change across each
        # mid-8-count bar line (mean per-beat pose features of the 2 beats after minus the 2 before).
        fpb = frames / (span_s / period)
        rel_pos = np.array(j["skeletons"])
        pick = [2, 3, 12, 5, 14, 9, 18, 0]  # pelvis, shoulders, wrists, ankles, head
        speed = np.linalg.norm(np.diff(pos, axis=0), axis=2)
        feats = []
        for b in range(int(frames / fpb)):
            a, z = int(round(b * fpb)), int(round((b + 1) * fpb))
            P = rel_pos[a:z]
            d = [np.linalg.norm(P[:, p] - P[:, q], axis=1).mean() for i, p in enumerate(pick) for q in pick[i + 1:]]
            feats.append(np.concatenate([d, speed[a:min(z, len(speed))].mean(0)]))
        F = np.array(feats)
        F = (F - F.mean(0)) / (F.std(0) + 1e-9)
        starts = {int(round((t - s0) / period)) for t in truth_all}
        mid = [b for b in range(meter, len(F) - 2) if b % (2 * meter) == meter]
        nov = {b: np.linalg.norm(F[b:b + 2].mean(0) - F[b - 2:b].mean(0)) for b in mid}
        def auc(score):
            pos = [score[b] for b in mid if b in starts and b in score]
            neg = [score[b] for b in mid if b not in starts and b in score]
            return len(pos), len(neg), np.mean([1.0 if p > q else 0.5 if p == q else 0.0 for p in pos for q in neg])
        # The repetition cue's own evidence (okada on the truth's grid), at the same bar lines.
        g = os.path.join(tmp, dance + ".diag-annotation.json")
        json.dump(annotation_grid(s0, period, meter, s0 + span_s + 60), open(g, "w"))
        out = os.path.join(tmp, dance + ".diag-okada.json")
        run([args.bin, "segment", skel, "--fps", str(frames / span_s), "--grid", g, "--offset", str(s0), "-o", out])
        change = json.load(open(out)).get("repetition_change", [])
        rep = {b: v for b, v in enumerate(change) if v is not None}
        n_pos, n_neg, pose_auc = auc(nov)
        print(f"   mid-8-count bar lines: {n_pos} unit starts, {n_neg} not; AUC (0.5 = no information): "
              f"pose change {pose_auc:.2f}, repetition change {auc(rep)[2]:.2f}")
        # Does the cue prefer a beat in the bar? (It would then reveal the bar phase.)
        by_phase = [np.mean([v for b, v in rep.items() if b % meter == k]) for k in range(meter)]
        print("   repetition change, mean by beat in the truth's bar: " + " ".join(f"{v:.2f}" for v in by_phase))
        print(f"   truth boundaries on the tracker's grid: beats after its 8-count start (mod {2 * meter}) "
              f"histogram {hist8.tolist()}; {np.mean(frac <= 0.25):.0%} within 0.25 beat of a heard beat")


def perfume(args):
    """No truth on Perfume, but its three dancers perform one choreography: how many boundaries
    each method finds (Okada et al. report 25 primitives from five professional dancers) and
    how well the three dancers' boundaries agree (pairwise F1, +-0.5 beat). The grid is built by
    hand (--bpm 130 --first-beat 0.42), as in tests/cli/segment_perfume_test.cpp."""
    import itertools
    folder = os.path.join(args.data, "perfume")
    dancers = ["aachan", "kashiyuka", "nocchi"]
    if not all(os.path.exists(os.path.join(folder, d + ".bvh")) for d in dancers):
        sys.exit("no Perfume data at " + folder)
    runs = [("okada", []), ("okada, --no-repetition-gates-cues", ["--no-repetition-gates-cues"]),
            ("okada, --repetition-threshold 2 (cue off)", ["--repetition-threshold", "2"])]
    runs += [(m, ["--method", m]) for m in METHODS[1:]]
    sep = " | " if args.markdown else "  "
    if args.markdown:
        print("| method | boundaries (aachan, kashiyuka, nocchi) | pairwise F1 | mean |")
        print("|---|---|---|---|")
    for name, extra in runs:
        times = {}
        for d in dancers:
            r = run([args.bin, "segment", os.path.join(folder, d + ".bvh"), "--bpm", "130", "--first-beat", "0.42"]
                    + extra + args.extra.split())
            times[d] = [b["time_s"] for b in json.loads(r.stdout)["boundaries"]]
        f = [score(times[a], times[b], 0.5 * 60 / 130)[2] for a, b in itertools.combinations(dancers, 2)]
        cells = [name, ", ".join(str(len(times[d])) for d in dancers), " ".join(f"{x:.2f}" for x in f),
                 f"{sum(f) / 3:.2f}"]
        print("| " + " | ".join(cells) + " |" if args.markdown else sep.join(cells))


SWEEP = [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]  # --min-confidence values shown by --lodo
ERROR_KINDS = ["8-count", "mid-8-count", "off the bar lines"]


def error_kinds(d, accepted_times, features):
    """Counts of (kind, TP/FP/FN/TN) over one dance's candidates, plus 'missing': truth boundaries
    with no candidate within the tolerance (a decision cannot find those)."""
    import numpy as np
    e8 = d["X"][:, features.index("eight_count")] == 1
    bar = d["X"][:, features.index("bar_line")] == 1
    kinds = np.where(e8, ERROR_KINDS[0], np.where(bar, ERROR_KINDS[1], ERROR_KINDS[2]))
    accepted = {round(t, 6) for t in accepted_times}
    out = {}
    for kind, t, y in zip(kinds, d["times"], d["y"]):
        a = round(t, 6) in accepted
        key = (str(kind), "TP" if a and y else "FP" if a else "FN" if y else "TN")
        out[key] = out.get(key, 0) + 1
    tol = 0.5 * d["period"]
    out["missing"] = sum(1 for t in d["truth"] if not any(abs(t - x) <= tol + 1e-9 for x in d["times"]))
    return out


def lodo(args):
    """Leave-one-dance-out over the 17 shared dances (see the module docstring)."""
    import numpy as np
    here = os.path.dirname(os.path.abspath(__file__))
    sys.path.insert(0, os.path.join(here, "..", "train"))
    import fit_boundary_model as fbm
    tmp = tempfile.mkdtemp(prefix="choreoseg-lodo-")
    dances = fbm.load_all(args.bin, args.data, tmp)
    extra = args.extra.split()
    runs = [("okada, shipped (in-fold)", ["--method", "okada"]),
            ("okada, rules", ["--method", "okada", "--no-learned-decision"]),
            ("okada-paper", ["--method", "okada-paper"]), ("beats4", ["--method", "beats4"]),
            ("beats8", ["--method", "beats8"])]
    rows, folds, sweep, errors = {}, [], {}, {}
    for d in dances:
        tol = 0.5 * d["period"]
        others = [o for o in dances if o is not d]
        model = fbm.fit(others, args.decoder)
        mj = fbm.model_json(model, "lodo-without-" + d["name"])
        path = os.path.join(tmp, d["name"] + ".model.json")
        json.dump(mj, open(path, "w"))
        out = os.path.join(tmp, d["name"] + ".lodo.json")
        run([args.bin, "segment"] + d["segment_args"] + ["--boundary-model", path, "-o", out] + extra)
        pred = [b["audio_time_s"] for b in json.load(open(out))["boundaries"]]
        # The fit's decoder must be the C++ one, or the inner choice optimised something else.
        mirror = fbm.decode_model(d, model)
        if len(mirror) != len(pred) or any(abs(a - b) > 1e-6 for a, b in zip(mirror, pred)):
            print(f"warning: {d['name']}: the fit's decoder and the C++ disagree "
                  f"({len(mirror)} vs {len(pred)} boundaries)", file=sys.stderr)
        rows[(d["name"], "okada, leave-one-dance-out")] = score(d["truth"], pred, tol)
        # --min-confidence: the same fold's model at other thresholds (the fit's decoder, which
        # matches the C++, checked above).
        for t in SWEEP:
            sweep[(d["name"], t)] = score(d["truth"], fbm.decode_model(d, model, t), tol)
        folds.append((d["name"], model["lambda"], model["threshold"], len(pred), len(d["truth"]),
                      model.get("prior_weight")))
        errors[d["name"]] = error_kinds(d, mirror, fbm.FEATURES)
        for name, flags in runs:
            out = os.path.join(tmp, f"{d['name']}.{name}.json")
            run([args.bin, "segment"] + d["segment_args"] + flags + ["-o", out] + extra)
            pred = [b["audio_time_s"] for b in json.load(open(out))["boundaries"]]
            rows[(d["name"], name)] = score(d["truth"], pred, tol)
        print(f"# {d['name']}: L2 {model['lambda']:g}, threshold {model['threshold']:g}, "
              f"{len(pred)} boundaries for {len(d['truth'])} truth", file=sys.stderr)
    names = ["okada, leave-one-dance-out"] + [n for n, _ in runs]
    md = args.markdown
    print("| dance | " + " | ".join(names) + " |" if md else "dance  " + "  ".join(names))
    if md:
        print("|---" * (len(names) + 1) + "|")
    for d in dances:
        cells = [d["name"][6:]] + [f"{rows[(d['name'], n)][2]:.3f}" for n in names]
        print("| " + " | ".join(cells) + " |" if md else "  ".join(cells))
    for meter, label in ((4, "4/4 mean (7)"), (3, "waltz mean (10)")):
        sel = [d for d in dances if d["meter"] == meter]
        cells = [f"**{label}**" if md else label]
        for n in names:
            f = [rows[(d["name"], n)][2] for d in sel]
            p = [rows[(d["name"], n)][0] for d in sel]
            r = [rows[(d["name"], n)][1] for d in sel]
            cells.append(f"{np.mean(f):.3f} (P {np.mean(p):.2f} R {np.mean(r):.2f})")
        print("| " + " | ".join(cells) + " |" if md else "  ".join(cells))
    print("\n--min-confidence (each fold's model, out of fold), mean P/R/F per meter:")
    for t in SWEEP:
        cells = []
        for meter in (4, 3):
            v = np.array([sweep[(d["name"], t)] for d in dances if d["meter"] == meter]).mean(0)
            cells.append(f"{meter}/4 {v[0]:.2f}/{v[1]:.2f}/{v[2]:.3f}")
        print(f"  {t:.2f}: " + ", ".join(cells))
    print("\nOut-of-fold decisions by kind of candidate (accepted unit start / accepted, none there /"
          " unit start rejected / rightly rejected):")
    for meter in (4, 3):
        total = {}
        for d in dances:
            if d["meter"] == meter:
                for key, n in errors[d["name"]].items():
                    total[key] = total.get(key, 0) + n
        cells = [f"{kind} {total.get((kind, 'TP'), 0)}/{total.get((kind, 'FP'), 0)}/{total.get((kind, 'FN'), 0)}/"
                 f"{total.get((kind, 'TN'), 0)}" for kind in ERROR_KINDS]
        print(f"  {meter}/4: " + ", ".join(cells) + f"; truth boundaries no candidate reaches {total.get('missing', 0)}")
    print("\nFolds (held-out dance: L2, threshold[, prior weight] chosen on the other 16):",
          ", ".join(f"{n[6:]} {l:g}/{t:g}" + ("" if a is None else f"/{a:g}") for n, l, t, _, _, a in folds))
    # The generated sample, with the shipped model: its own truth grid and the heard grid.
    sample = os.path.join(here, "..", "..", "data", "sample")
    tj = json.load(open(os.path.join(sample, "truth.json")))
    truth = [b["audio_time_s"] for b in tj["boundaries"]]
    period = 60.0 / tj["tempo"]["bpm"]
    cells = []
    for src in (["--grid", os.path.join(sample, "truth.json")], ["--audio", os.path.join(sample, "song.wav")]):
        out = os.path.join(tmp, "sample.json")
        run([args.bin, "segment", os.path.join(sample, "dance.bvh"), "--offset", str(tj["offset_s"]), "-o", out]
            + src + extra)
        pred = [b["audio_time_s"] for b in json.load(open(out))["boundaries"]]
        cells.append("%.2f/%.2f/%.2f" % score(truth, pred, 0.5 * period))
    print(f"Generated sample, okada (shipped model) P/R/F: truth grid {cells[0]}, heard grid {cells[1]}")


def phrases(args):
    """Phrase structure in the truth (where the 17 dances' units start within the bar, the 8-count
    and the 32-count phrase) and how well each boundary feature separates unit starts from the
    rest at the 8-count and mid-8-count bar lines (AUC per dance, from the C++ features)."""
    import collections
    import numpy as np
    here = os.path.dirname(os.path.abspath(__file__))
    sys.path.insert(0, os.path.join(here, "..", "train"))
    import fit_boundary_model as fbm
    dwm = os.path.join(args.data, "dance_with_melody", "derived_cau_boundaries")
    by_beat, starts_at, lines_at = collections.Counter(), collections.Counter(), collections.Counter()
    for name, meter in fbm.DANCES:
        rows = [l.split(",") for l in open(os.path.join(dwm, name + ".cau.csv")) if l[0] not in "#i"]
        sb = [int(r[3]) for r in rows]
        total = sb[-1] + int(rows[-1][2])
        for b in sb:
            by_beat[(meter, b % meter)] += 1
        for b in range(0, total, meter):
            k = (b // meter) % 8  # bar in the 32-count phrase (8 bars of 4, or 8 bars of 3)
            starts_at[(meter, k)] += b in set(sb)
            lines_at[(meter, k)] += 1
    for meter in (4, 3):
        n = sum(v for (m, _), v in by_beat.items() if m == meter)
        cells = ", ".join(f"beat {k + 1}: {by_beat[(meter, k)]}" for k in range(meter))
        print(f"{meter}/4: {n} unit starts by beat of the bar: {cells}")
        cells = " ".join(f"{k}: {starts_at[(meter, k)] / lines_at[(meter, k)]:.2f} ({lines_at[(meter, k)]})"
                         for k in range(8))
        print(f"{meter}/4: share of bar lines that start a unit, by bar of the 32-count phrase (bar: share (lines)): {cells}")
    tmp = tempfile.mkdtemp(prefix="choreoseg-phrases-")
    dances = fbm.load_all(args.bin, args.data, tmp)

    def auc(pos, neg):
        if not len(pos) or not len(neg):
            return float("nan")
        return float(np.mean([1.0 if p > q else 0.5 if p == q else 0.0 for p in pos for q in neg]))

    e8, bar = fbm.FEATURES.index("eight_count"), fbm.FEATURES.index("bar_line")
    for meter in (4, 3):
        sel_d = [d for d in dances if d["meter"] == meter]
        off = [(int((d["X"][:, bar] == 0).sum()), int(d["y"][d["X"][:, bar] == 0].sum())) for d in sel_d]
        print(f"{meter}/4: candidates off the bar lines (a cue landed there) / of them unit starts: "
              f"{sum(o[0] for o in off)} / {sum(o[1] for o in off)}")
        for kind in ("8-count", "mid-8-count"):
            print(f"{meter}/4: AUC at the {kind} bar lines, per dance ({' '.join(d['name'][6:] for d in sel_d)}):")
            for j, f in enumerate(fbm.FEATURES):
                a = []
                for d in sel_d:
                    X, y = d["X"], d["y"]
                    sel = (X[:, e8] == 1) if kind == "8-count" else (X[:, bar] == 1) & (X[:, e8] == 0)
                    a.append(auc(X[sel & (y == 1), j], X[sel & (y == 0), j]))
                if np.nanstd(a) > 0 or abs(np.nanmean(a) - 0.5) > 1e-9:
                    print(f"   {f:18s} " + " ".join(f"{v:.2f}" for v in a) + f"   mean {np.nanmean(a):.2f}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    here = os.path.dirname(os.path.abspath(__file__))
    ap.add_argument("--bin", default=os.path.join(here, "..", "..", "build", "choreoseg"))
    ap.add_argument("--data", default=os.path.join(here, "..", "..", "..", "shared", "data"))
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--extra", default="", help="extra flags for every segment run")
    ap.add_argument("--grids", default="annotation,audio,pinned",
                    help="annotation, audio (heard), pinned (heard, 8-counts pinned to the first unit), "
                         "motion (seen in the dancer)")
    ap.add_argument("--no-auto-offset", action="store_true")
    ap.add_argument("--diagnose", action="store_true",
                    help="print how mocap, truth grid and heard beats line up, instead of the table")
    ap.add_argument("--sync", choices=["span", "25fps"], default="span",
                    help="span: the skeleton's frames span the choreography [start, end] (default); "
                         "25fps: the third-party loader's (start + k)/25 s (waltz still spans)")
    ap.add_argument("--perfume", action="store_true",
                    help="print boundary counts and inter-dancer agreement on Perfume instead")
    ap.add_argument("--lodo", action="store_true",
                    help="leave-one-dance-out over the 17 shared dances (annotation grid), instead")
    ap.add_argument("--decoder", choices=["left_to_right", "whole_take"], default="left_to_right",
                    help="with --lodo: the decision each fold's model is fitted for (fit_boundary_model.py)")
    ap.add_argument("--phrases", action="store_true",
                    help="phrase structure in the truth and each boundary feature's AUC, instead")
    args = ap.parse_args()
    if args.phrases:
        return phrases(args)
    if args.lodo:
        return lodo(args)
    if args.perfume:
        return perfume(args)
    dwm = os.path.join(args.data, "dance_with_melody")
    if not os.path.isdir(dwm):
        sys.exit("no Dance-with-Melody data at " + dwm)
    tmp = tempfile.mkdtemp(prefix="choreoseg-segacc-")
    if args.diagnose:
        return diagnose(args, dwm, tmp)
    results = {}  # (grid, dance, method) -> (P, R, F)
    offsets = {}
    for dance, meter, fps in DANCES:
        start, end, period, truth_all = read_cau(os.path.join(dwm, "derived_cau_boundaries", dance + ".cau.csv"))
        offset = start / 25.0
        skel = os.path.join(dwm, dance, "skeletons.json")
        mp3 = os.path.join(dwm, dance, "audio.mp3")
        frames = json.load(open(skel))["length"]
        if args.sync == "span":
            fps = frames * 25.0 / (end - start)
        take_s = (frames - 1) / (fps or 25.0)
        lo, hi = offset, offset + take_s
        truth = [t for t in truth_all if lo - 1e-6 <= t <= hi + 1e-6]
        grids = {}
        if "annotation" in args.grids:
            g = os.path.join(tmp, dance + ".annotation.json")
            json.dump(annotation_grid(offset, period, meter, hi + 60), open(g, "w"))
            grids["annotation"] = g
        if "audio" in args.grids:
            g = os.path.join(tmp, dance + ".audio.json")
            run([args.bin, "beats", mp3, "-o", g])
            grids["audio"] = g
        if "motion" in args.grids:
            g = os.path.join(tmp, dance + ".motion.json")
            mj = json.loads(run([args.bin, "beats", "--mocap", skel, "--fps", str(fps or 25.0)]).stdout)
            for key in ("beats", "downbeats", "eight_counts"):
                mj[key] = [round(t + offset, 6) for t in mj[key]]
            json.dump(mj, open(g, "w"))
            grids["motion"] = g
        if "audio" in grids and "pinned" in args.grids:
            grids["pinned"] = grids["audio"]
        # --fps always: a config.json beside the skeletons would otherwise set the span clock.
        base = [args.bin, "segment", skel, "--fps", str(fps or 25.0)] + args.extra.split()
        for gname, g in grids.items():
            # pinned: the heard beats, with the 8-counts pinned to the choreography's first count
            # (`--first-downbeat`), as a user who knows where "one" is would run it.
            pin = ["--first-downbeat", str(offset)] if gname == "pinned" else []
            for m in METHODS:
                out = os.path.join(tmp, f"{dance}.{gname}.{m}.json")
                run(base + ["--grid", g, "--offset", str(offset), "--method", m, "-o", out] + pin)
                pred = [b["audio_time_s"] for b in json.load(open(out))["boundaries"]]
                results[(gname, dance, m)] = score(truth, pred, 0.5 * period)
            if not args.no_auto_offset and gname not in ("pinned", "motion"):
                out = os.path.join(tmp, f"{dance}.{gname}.auto.json")
                src = ["--audio", mp3] if gname == "audio" else ["--grid", g]
                run(base + src + ["--auto-offset", "-o", out])
                j = json.load(open(out))
                est = j["offset_estimate"]
                offsets[(gname, dance)] = (offset, j["offset_s"], est["confidence"],
                                           est.get("whole_beat_margin", float("nan")), period)
        print(f"# {dance}: {len(truth)} truth boundaries in the take (audio {lo:.2f}-{hi:.2f} s), "
              f"beat {period:.3f} s", file=sys.stderr)

    sep = " | " if args.markdown else "  "
    for gname in [g for g in ["annotation", "audio", "pinned", "motion"] if g in args.grids]:
        print(f"\n{'### ' if args.markdown else ''}grid: {gname}\n")
        cols = ["method"] + [f"{d[0][6:]} P/R/F" for d in DANCES] + ["4/4 mean F"]
        if args.markdown:
            print("| " + " | ".join(cols) + " |")
            print("|" + "---|" * len(cols))
        else:
            print(sep.join(f"{c:>18}" for c in cols))
        for m in METHODS:
            cells = [m]
            for d in DANCES:
                p, r, f = results[(gname, d[0], m)]
                cells.append(f"{p:.2f}/{r:.2f}/{f:.2f}")
            four = [results[(gname, d[0], m)][2] for d in DANCES if d[1] == 4]
            cells.append(f"{sum(four) / len(four):.3f}")
            print("| " + " | ".join(cells) + " |" if args.markdown else sep.join(f"{c:>18}" for c in cells))
    # The bundled sample (tools/gen, exact truth): its own truth grid and the audio grid.
    sample = os.path.join(here, "..", "..", "data", "sample")
    if os.path.isdir(sample):
        truth_json = os.path.join(sample, "truth.json")
        tj = json.load(open(truth_json))
        truth = [b["audio_time_s"] for b in tj["boundaries"]]
        period = 60.0 / tj["tempo"]["bpm"]
        print(f"\n{'### ' if args.markdown else ''}generated sample (data/sample, offset {tj['offset_s']} s)\n")
        if args.markdown:
            print("| method | truth grid P/R/F | audio grid P/R/F |")
            print("|---|---|---|")
        for m in METHODS:
            cells = [m]
            for src in (["--grid", truth_json], ["--audio", os.path.join(sample, "song.wav")]):
                out = os.path.join(tmp, f"sample.{m}.json")
                run([args.bin, "segment", os.path.join(sample, "dance.bvh"), "--offset", str(tj["offset_s"]),
                     "--method", m, "-o", out] + src + args.extra.split())
                pred = [b["audio_time_s"] for b in json.load(open(out))["boundaries"]]
                p, r, f = score(truth, pred, 0.5 * period)
                cells.append(f"{p:.2f}/{r:.2f}/{f:.2f}")
            print("| " + " | ".join(cells) + " |" if args.markdown else sep.join(f"{c:>18}" for c in cells))
    if offsets:
        print(f"\n{'### ' if args.markdown else ''}--auto-offset (search +-30 s around 0)\n")
        if args.markdown:
            print("| grid | dance | given offset s | estimated s | error (beats) | confidence | whole-beat margin |")
            print("|---|---|---|---|---|---|---|")
        for (gname, dance), (given, est, conf, margin, period) in offsets.items():
            err = (est - given) / period
            row = [gname, dance, f"{given:.3f}", f"{est:.3f}", f"{err:+.2f}", f"{conf:.2f}", f"{margin:.2f}"]
            print("| " + " | ".join(row) + " |" if args.markdown else sep.join(f"{c:>12}" for c in row))


if __name__ == "__main__":
    main()
