#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Accuracy of the beat grid seen in the dancer (`choreoseg beats --mocap`), and of the sync
between the dancer and the soundtrack (`choreoseg segment --audio`).

Truth:
  Dance with Melody (17 dances, ../shared/data/dance_with_melody): the takes are beat-normalised,
    so with --fps frames*25/(end-start) the true tempo is the annotation BPM and the exact grid
    is one beat every frames/total_beats frames from frame 0 (SOURCES.md); the first annotated
    unit starts an 8-count. Beat F at +-70 ms against that grid. For the waltzes the script
    also scores a grid of exactly 4 frames a beat from frame 0 (see docs/motion-grid.md).
  Perfume (six clips, no audio): 130 BPM, first beat 0.42 s.
  The generated sample (data/sample, choreoseg-gen): truth.json.
Leave-one-dance-out: the two beat-phase constants are re-chosen on the other Dance-with-Melody
dances of the same meter for each held-out dance (a change of the constant shifts every beat by
the same fraction of a beat, so it is applied to the printed grid): in 4/4 the constant that
centres their beats on the true ones (least mean |median timing|), then the follow window with
the best beat F; in 3/4 the pair with the best beat F. Perfume and the sample are never chosen
on: their constants come from all seven 4/4 dances. The tempo prior is re-chosen over a grid of
centres and widths with --tempo-prior/--tempo-prior-width.

Usage: /usr/bin/python3 tools/accuracy/motion_grid_table.py [--bin build/choreoseg]
       [--data DIR] [--markdown] [--no-lodo-prior]
"""
import argparse
import json
import os
import re
import subprocess
import sys

import numpy as np

DWM = ["DANCE_C_2", "DANCE_C_6", "DANCE_C_7", "DANCE_R_2", "DANCE_R_4", "DANCE_R_5", "DANCE_R_6"] + \
      [f"DANCE_W_{i}" for i in range(1, 11)]
PERFUME = ["aachan", "kashiyuka", "nocchi", "A_test", "B_test", "C_test"]
TOL_S = 0.07
DUPLE_DEFAULT, TRIPLE_DEFAULT = 0.47, 0.8   # motion_beat_grid.h
DUPLE_GRID = [round(0.30 + 0.01 * i, 2) for i in range(26)]
TRIPLE_GRID = [round(0.05 * i, 2) for i in range(20)]
PRIOR_GRID = [(c, w) for c in (90, 100, 110, 120) for w in (0.5, 0.75, 1.0)]
FOLLOW_DEFAULT = 0.0                        # motion_beat_grid.h follow_half_window_beats
WALTZ_ONE_DEFAULT = 1.8                     # motion_beat_grid.h triple_one_after_bar_peak_beats
WALTZ_ONE_GRID = [-1.0, 0.8, 1.8, 2.8]      # -1: count one where the dancing starts
DUPLE_ONE_Z_DEFAULT = 2.0                   # motion_beat_grid.h duple_one_min_repetition_z
DUPLE_ONE_Z_GRID = [0.0, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0]   # 0: count one where the dancing starts
FOLLOW_GRID = [0.0, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0]   # 0 = one constant grid


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("failed: " + " ".join(cmd) + "\n" + r.stderr)
    return r


def beat_f(found, truth, tol=TOL_S):
    """One-to-one matching of sorted beat lists at +-tol -> F-measure."""
    if not found or not truth:
        return 0.0
    hit, j = 0, 0
    for t in truth:
        while j < len(found) and found[j] < t - tol:
            j += 1
        if j < len(found) and abs(found[j] - t) <= tol:
            hit += 1
            j += 1
    p, r = hit / len(found), hit / len(truth)
    return 2 * p * r / (p + r) if p + r else 0.0


def timing_beats(beats, case):
    """The median signed distance (beats, + = late) of the grid's beats to the nearest true beat,
    over the beats inside the truth grid: where the grid's beats sit against the true ones."""
    truth, period = case["truth"], case["period"]
    d = [((b - truth[0]) / period + 0.5) % 1 - 0.5 for b in beats if truth[0] - period / 2 <= b <= truth[-1] + period / 2]
    return float(np.median(d)) if d else float("nan")


def wrap_beats(x):
    """A phase in beats, into [-0.5, 0.5)."""
    return (x + 0.5) % 1 - 0.5


def dwm_case(data, name):
    d = os.path.join(data, "dance_with_melody")
    cfg = json.load(open(os.path.join(d, name, "config.json")))
    frames = json.load(open(os.path.join(d, name, "skeletons.json")))["length"]
    text = open(os.path.join(d, "derived_cau_boundaries", name + ".cau.csv")).read()
    total = int(re.search(r"total_beats=(\d+)", text).group(1))
    fps = frames * 25.0 / (cfg["end_position"] - cfg["start_position"])
    meter = 3 if "_W_" in name else 4
    period = frames / total / fps
    take_s = (frames - 1) / fps
    case = {"name": name, "path": os.path.join(d, name, "skeletons.json"), "fps": fps, "meter": meter,
            "bpm": 60.0 / period, "period": period, "one": 0.0,
            "truth": [k * period for k in range(int(take_s / period) + 1)]}
    if meter == 3:  # exactly four frames a beat
        case["truth4"] = [k * 4 / fps for k in range(int(take_s * fps / 4) + 1)]
    return case


def grid(args, path, fps=None, prior=None, follow=None, extra=()):
    cmd = [args.bin, "beats", "--mocap", path] + (["--fps", repr(fps)] if fps else []) + list(extra)
    if follow is not None:
        cmd += ["--follow-window-beats", repr(follow)]
    if prior:
        cmd += ["--tempo-prior", str(prior[0]), "--tempo-prior-width", str(prior[1])]
    return json.loads(run(cmd).stdout)


def shifted(g, delta_beats):
    if not g["tempo"]:
        return []
    p = 60.0 / g["tempo"]["bpm"]
    return [t + delta_beats * p for t in g["beats"]]


def eight_phase_right(g, case):
    """The first printed 8-count start lies a whole number of 8-counts from the first unit."""
    if not g["tempo"] or not g["eight_counts"]:
        return False
    k = (g["eight_counts"][0] - case["one"]) / case["period"]
    return round(k) % (2 * case["meter"]) == 0 and abs(k - round(k)) < 0.25


def eight_count_share(g, case):
    """The share of printed 8-count starts whose nearest true beat is a true 8-count start: count
    one right whatever the beats' drift (a grid whose beats drift by a third of a beat still
    counts from the right "one")."""
    if not g["tempo"] or not g["eight_counts"]:
        return 0.0
    hits = [round((t - case["one"]) / case["period"]) % (2 * case["meter"]) == 0 for t in g["eight_counts"]]
    return sum(hits) / len(hits)


def lodo_phase(cases, follow_grids, default, values):
    """Per held-out case: the (follow window, phase constant) pair that maximises the mean F over
    the others (ties: the middle of the maximising pairs, in window-major order), and the
    held-out F at it. follow_grids[w][name] is the take's grid with --follow-window-beats w."""
    pairs = [(w, v) for w in FOLLOW_GRID for v in values]
    f = np.array([[beat_f(shifted(follow_grids[w][c["name"]], v - default), c["truth"]) for w, v in pairs]
                  for c in cases])
    out = {}
    for i, c in enumerate(cases):
        others = np.delete(f, i, 0).mean(0)
        best = np.flatnonzero(others >= others.max() - 1e-12)
        j = best[len(best) // 2]
        out[c["name"]] = (pairs[j], f[i, j])
    return out, f.mean(0)


def lodo_duple_phase(train, cases, follow_grids):
    """Per case: the 4/4 beat-phase constant that centres the beats of the other real dances in
    `train` (Dance with Melody; never the case itself, the sample or Perfume) on their true beats
    (the least mean |timing_beats| of the constant grid; ties: the middle of the minimising
    values), then the follow window that maximises their mean beat F at that constant (ties: the
    middle). Returns {name: ((window, constant), F, timing in beats)} for the held-out case."""
    timing0 = {c["name"]: timing_beats(follow_grids[FOLLOW_DEFAULT][c["name"]]["beats"], c) for c in train + cases}
    out = {}
    for c in cases:
        others = [o for o in train if o["name"] != c["name"]]
        err = [np.mean([abs(wrap_beats(timing0[o["name"]] + v - DUPLE_DEFAULT)) for o in others]) for v in DUPLE_GRID]
        best = [v for v, e in zip(DUPLE_GRID, err) if e <= min(err) + 1e-12]
        v = best[len(best) // 2]
        fw = [np.mean([beat_f(shifted(follow_grids[w][o["name"]], v - DUPLE_DEFAULT), o["truth"]) for o in others])
              for w in FOLLOW_GRID]
        bw = [w for w, f in zip(FOLLOW_GRID, fw) if f >= max(fw) - 1e-12]
        w = bw[len(bw) // 2]
        g = shifted(follow_grids[w][c["name"]], v - DUPLE_DEFAULT)
        out[c["name"]] = ((w, v), beat_f(g, c["truth"]), timing_beats(g, c))
    return out


def first_beats_speed(case, beats=4):
    """The summed joint speed (skeleton only) in each of the first true beats, over its median."""
    j = json.load(open(case["path"]))
    pos = np.array(j["skeletons"]) + np.array(j["center"])[:, None, :]
    speed = np.linalg.norm(np.diff(pos, axis=0), axis=2).sum(1)
    fpb = case["period"] * case["fps"]
    return [speed[int(k * fpb):int((k + 1) * fpb)].mean() / np.median(speed) for k in range(beats)]


def repetition_by_bar_beat(args, case, g):
    """The mean repetition change (segment's "repetition_change" on the motion grid) of the beats on
    each beat of the true bar, beat 1 first; the grid's first beat left out as the tool does."""
    import tempfile
    tmp = tempfile.mkdtemp(prefix="choreoseg-mgrep-")
    gp, out = os.path.join(tmp, "grid.json"), os.path.join(tmp, "seg.json")
    json.dump(g, open(gp, "w"))
    run([args.bin, "segment", case["path"], "--fps", repr(case["fps"]), "--grid", gp, "--offset", "0",
         "--method", "okada", "-o", out])
    rc = json.load(open(out))["repetition_change"]
    pos = [round((t - case["one"]) / case["period"]) % case["meter"] for t in g["beats"]]
    return [np.mean([v for v, p in list(zip(rc, pos))[1:] if p == k and v is not None]) for k in range(case["meter"])]


def waltz_evidence(data, name, window_frames=48, step_frames=12):
    """Which grid the waltz's body follows, from the skeleton alone (no choreoseg code): the peak
    of the beat-rate component (4 frames) of the summed joint speed in sliding windows, as a
    frame position modulo 4. On a uniform grid of frames/total_beats frames a beat (the truth)
    it would move by (frames/beats - 4) frames a beat; on exactly four frames a beat it stays.
    Returns (frames, annotated beats, local phases, the longest run of windows whose phase stays within
    +-0.4 frame of its median, in beats, and how far the truth grid drifts over that run)."""
    d = os.path.join(data, "dance_with_melody", name)
    j = json.load(open(os.path.join(d, "skeletons.json")))
    pos = np.array(j["skeletons"]) + np.array(j["center"])[:, None, :]
    speed = np.linalg.norm(np.diff(pos, axis=0), axis=2).sum(1)
    x = speed - speed.mean()
    t = np.arange(len(x)) + 0.5  # a speed sits between its two frames
    text = open(os.path.join(data, "dance_with_melody", "derived_cau_boundaries", name + ".cau.csv")).read()
    total = int(re.search(r"total_beats=(\d+)", text).group(1))
    frames = j["length"]
    phases = []
    for c in range(window_frames // 2, len(x) - window_frames // 2 + 1, step_frames):
        sl = slice(c - window_frames // 2, c + window_frames // 2)
        z = (x[sl] * np.exp(-2j * np.pi * t[sl] / 4.0)).sum()
        phases.append((np.angle(z) / (2 * np.pi) * 4.0) % 4.0)
    ph = np.unwrap(np.array(phases) * np.pi / 2) * 2 / np.pi  # frames, continuous
    best = 0
    for a in range(len(ph)):
        for b in range(len(ph), a + best, -1):
            if np.all(np.abs(ph[a:b] - np.median(ph[a:b])) <= 0.4):
                best = b - a
                break
    run_beats = (best - 1) * step_frames / 4.0 if best else 0.0
    drift = run_beats * (frames / total - 4.0)
    return frames, total, phases, run_beats, drift


# Dance with Melody skeleton layout (SOURCES.md; one side 3-11, the other 12-20): the bones whose
# angular speeds sum to weight effort as in motion/features.cpp, and the three points of each foot.
DWM_BONES = [(3, 4), (4, 5), (12, 13), (13, 14), (7, 8), (8, 9), (16, 17), (17, 18), (9, 11), (18, 20),
             (3, 12), (7, 16), (2, 3), (2, 12)]
DWM_FEET = [(9, 10, 11), (18, 19, 20)]
DWM_PELVIS = 2


def dwm_cue_signals(path):
    """Weight effort (summed bone angular speed), the summed speed of both feet (each the slowest of
    its points) and the pelvis height, per frame, from a skeletons.json (central differences, per
    frame: a phase does not need the unit of time)."""
    j = json.load(open(path))
    pos = np.array(j["skeletons"]) + np.array(j["center"])[:, None, :]
    n = len(pos)
    lo, hi = np.r_[0, np.arange(n - 1)], np.r_[np.arange(1, n), n - 1]
    span = (hi - lo)[:, None]
    effort = np.zeros(n)
    for a, b in DWM_BONES:
        d = pos[:, b] - pos[:, a]
        cross = np.linalg.norm(np.cross(d[lo], d[hi]), axis=1)
        effort += np.arctan2(cross, (d[lo] * d[hi]).sum(1)) / span[:, 0]
    feet = sum(np.min([np.linalg.norm(pos[hi, k] - pos[lo, k], axis=1) / span[:, 0] for k in foot], axis=0)
               for foot in DWM_FEET)
    return {"effort": effort, "feet": feet, "pelvis": pos[:, DWM_PELVIS, 1]}


def bvh_cue_signals(path):
    """From a BVH's channels alone (no forward kinematics): the summed absolute speed of every joint
    rotation channel (a proxy of weight effort) and the root's height (Y up), per frame, and fps."""
    lines = open(path).read().split("\n")
    i = next(k for k, l in enumerate(lines) if l.startswith("Frame Time"))
    fps = 1.0 / float(lines[i].split()[-1])
    x = np.array([[float(v) for v in l.split()] for l in lines[i + 1:] if l.strip()])
    rot = np.unwrap(np.radians(x[:, 6:]), axis=0)
    n = len(x)
    lo, hi = np.r_[0, np.arange(n - 1)], np.r_[np.arange(1, n), n - 1]
    effort = np.abs(rot[hi] - rot[lo]).sum(1) / (hi - lo)
    return {"effort": effort, "pelvis": x[:, 1]}, fps


def cue_peak_beats(x, fps, case, lo_s=None, hi_s=None):
    """Where the beat-rate component of signal x peaks, in beats after the nearest true beat
    ([-0.5, 0.5)), over [lo_s, hi_s] (default: the whole take), and its strength (|coefficient| of
    the standardised signal)."""
    t = np.arange(len(x)) / fps
    m = np.ones(len(x), bool) if lo_s is None else (t >= lo_s) & (t <= hi_s)
    y = x[m] - x[m].mean()
    y = y / (y.std() or 1.0)
    z = (y * np.exp(-2j * np.pi * (t[m] - case["truth"][0]) / case["period"])).mean()
    return wrap_beats(-np.angle(z) / (2 * np.pi)), abs(z)


def lag_frames(x, y, max_lag=12):
    """How many frames signal x lags y (sub-frame: a parabola through the best correlation)."""
    x, y = (x - x.mean()) / x.std(), (y - y.mean()) / y.std()
    r = {}
    for lag in range(-max_lag, max_lag + 1):
        r[lag] = np.mean(x[lag:] * y[:len(y) - lag]) if lag >= 0 else np.mean(x[:lag] * y[-lag:])
    k = max(r, key=r.get)
    if abs(k) == max_lag:
        return float(k), r[k]
    a, b, c = r[k - 1], r[k], r[k + 1]
    return k + 0.5 * (a - c) / (a - 2 * b + c), b


def perfume_activity(path, fps=40.0):
    """What a Perfume clip holds, from its BVH channels alone: the summed absolute speed of every
    joint rotation channel (rad/s, a proxy of weight effort), its median, how far the root travels,
    and how far the periodicity at 130 and 65 BPM stands above the median of 60-200 BPM."""
    lines = open(path).read().split("\n")
    i = next(k for k, l in enumerate(lines) if l.startswith("Frame Time"))
    x = np.array([[float(v) for v in l.split()] for l in lines[i + 1:] if l.strip()])
    effort = np.abs(np.diff(np.unwrap(np.radians(x[:, 6:]), axis=0), axis=0)).sum(1) * fps
    root_m = np.ptp(x[:, [0, 2]], axis=0).max() / 100.0
    e = effort - effort.mean()
    t = np.arange(len(e)) / fps
    strength = lambda bpm: abs((e * np.exp(-2j * np.pi * bpm / 60.0 * t)).mean())
    ref = np.median([strength(b) for b in np.arange(60.0, 200.0, 0.5)])
    peak = lambda bpm: max(strength(bpm + d) for d in np.arange(-1.0, 1.01, 0.25)) / ref
    return len(x) / fps, np.median(effort), root_m, peak(130.0), peak(65.0)


def segmentation_on_motion(args, tmp):
    """okada's F1 on the 17 Dance-with-Melody dances with the grid seen in the dancer (no audio, no
    BPM) against the same method on the annotation grid (the truth's own), same clock
    (tools/train/fit_boundary_model.py's protocol), the shipped boundary model on both, once per
    count-one setting (WALTZ_ONE_GRID for the waltzes, DUPLE_ONE_Z_GRID for 4/4):
    {name: {"annotation": F, "meter": m, value: F}}."""
    here = os.path.dirname(os.path.abspath(__file__))
    sys.path.insert(0, os.path.join(here, "..", "train"))
    sys.path.insert(0, here)
    import fit_boundary_model as fbm
    import segmentation_table as st
    rows = {}
    for name, meter in fbm.DANCES:
        d = fbm.dance_setup(args.data, name, meter, tmp)
        skel, fps, offset = d["segment_args"][0], float(d["segment_args"][2]), float(d["segment_args"][6])
        f = {"meter": meter}
        variants = [("annotation", d["segment_args"][4])]
        flag = "--waltz-one-after-peak-beats" if meter == 3 else "--count-one-min-repetition-z"
        for one in (WALTZ_ONE_GRID if meter == 3 else DUPLE_ONE_Z_GRID):
            cmd = [args.bin, "beats", "--mocap", skel, "--fps", repr(fps), flag, repr(one)]
            mj = json.loads(run(cmd).stdout)
            if not mj["tempo"]:
                continue
            for key in ("beats", "downbeats", "eight_counts"):
                mj[key] = [round(t + offset, 6) for t in mj[key]]
            mg = os.path.join(tmp, f"{name}.motion{one}.json")
            json.dump(mj, open(mg, "w"))
            variants.append((one, mg))
        for label, g in variants:
            out = os.path.join(tmp, f"{name}.{label}.okada.json")
            run([args.bin, "segment", skel, "--fps", repr(fps), "--grid", g, "--offset", repr(offset),
                 "--method", "okada", "-o", out])
            pred = [b["audio_time_s"] for b in json.load(open(out))["boundaries"]]
            f[label] = st.score(d["truth"], pred, 0.5 * d["period"])[2]
        rows[name] = f
    return rows

def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    here = os.path.dirname(os.path.abspath(__file__))
    ap.add_argument("--bin", default=os.path.join(here, "..", "..", "build", "choreoseg"))
    ap.add_argument("--data", default=os.path.join(here, "..", "..", "..", "shared", "data"))
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--no-lodo-prior", action="store_true", help="skip the tempo-prior LODO (12 runs per take)")
    ap.add_argument("--no-segmentation", action="store_true",
                    help="skip okada on the motion grid vs the annotation grid (17 dances)")
    args = ap.parse_args()
    md = args.markdown
    row = (lambda cells: print("| " + " | ".join(cells) + " |")) if md else (lambda cells: print("  ".join(cells)))

    def header(cols):
        """A table's header row, with the Markdown rule under it."""
        row(cols)
        if md:
            print("|" + "---|" * len(cols))

    cases = []
    if os.path.isdir(os.path.join(args.data, "dance_with_melody")):
        cases += [dwm_case(args.data, n) for n in DWM]
    else:
        print("# no Dance-with-Melody data: skipped", file=sys.stderr)
    pf = os.path.join(args.data, "perfume")
    for n in PERFUME:
        if os.path.exists(os.path.join(pf, n + ".bvh")):
            take_s = 70.5 if "_test" not in n else 32.5
            period = 60.0 / 130
            cases.append({"name": n, "path": os.path.join(pf, n + ".bvh"), "fps": None, "meter": 4, "bpm": 130.0,
                          "period": period, "one": None,
                          "truth": [0.42 + k * period for k in range(int((take_s - 0.42) / period) + 1)]})
    sample = os.path.join(here, "..", "..", "data", "sample")
    tj = json.load(open(os.path.join(sample, "truth.json")))
    st = [b - tj["offset_s"] for b in tj["beats"]]
    cases.append({"name": "sample", "path": os.path.join(sample, "dance.bvh"), "fps": None, "meter": 4,
                  "bpm": tj["tempo"]["bpm"], "period": 60.0 / tj["tempo"]["bpm"],
                  "one": tj["eight_counts"][0] - tj["offset_s"], "truth": st})

    grids = {c["name"]: grid(args, c["path"], c["fps"]) for c in cases}
    for c in cases:  # the sample's truth grid runs over the whole song; score the danced part
        if c["name"] == "sample":
            lo, hi = grids["sample"]["mocap"]["danced_s"]
            c["truth"] = [t for t in c["truth"] if lo - c["period"] / 2 <= t <= hi + c["period"] / 2]

    # Leave-one-dance-out for the phase constants (beat F), on the takes with a known phase.
    phased = [c for c in cases if not c["name"].endswith("_test")]
    duple = [c for c in phased if c["meter"] == 4]
    triple = [c for c in phased if c["meter"] == 3]
    follow_grids = {w: ({c["name"]: grids[c["name"]] for c in phased} if w == FOLLOW_DEFAULT else
                        {c["name"]: grid(args, c["path"], c["fps"], follow=w) for c in phased}) for w in FOLLOW_GRID}
    lodo = {}
    duple_train = [c for c in duple if c["name"].startswith("DANCE")]
    if duple_train:
        lodo.update(lodo_duple_phase(duple_train, duple, follow_grids))
        t0 = [timing_beats(grids[c["name"]]["beats"], c) for c in duple_train]
        curve = [(v, np.mean([abs(wrap_beats(t + v - DUPLE_DEFAULT)) for t in t0])) for v in DUPLE_GRID]
        print("4/4 phase constant on all Dance-with-Melody 4/4 takes, mean |timing| (beats): " +
              ", ".join(f"{v}: {e:.4f}" for v, e in curve if 0.42 <= v <= 0.52), file=sys.stderr)
    if triple:
        l, _ = lodo_phase(triple, follow_grids, TRIPLE_DEFAULT, TRIPLE_GRID)
        lodo.update({n: (wv, f, None) for n, (wv, f) in l.items()})

    # Leave-one-dance-out for the tempo prior (tempo within 2%).
    prior_lodo = {}
    if not args.no_lodo_prior:
        ok = np.array([[bool(g["tempo"]) and abs(g["tempo"]["bpm"] / c["bpm"] - 1) <= 0.02
                        for g in (grid(args, c["path"], c["fps"], p) for p in PRIOR_GRID)] for c in phased])
        for i, c in enumerate(phased):
            others = np.delete(ok, i, 0).sum(0)
            best = np.flatnonzero(others == others.max())
            j = best[len(best) // 2]
            prior_lodo[c["name"]] = (PRIOR_GRID[j], bool(ok[i, j]))

    title = "### " if md else "# "
    print(f"{title}motion grid per take (beat F at +-{int(TOL_S * 1000)} ms; LODO = phase constants chosen "
          "without the take)\n")
    cols = ["take", "true BPM", "BPM", "error %", "meter", "8-count phase (share of 8-count starts nearest a true one)", "beat F LODO (window, phase)", "beat F (in-fold)",
            "first beat - truth (beats)", "beats' median timing LODO / in-fold (beats, + = late)", "confidence"]
    header(cols)
    for c in cases:
        g = grids[c["name"]]
        bpm = g["tempo"]["bpm"] if g["tempo"] else None
        err = f"{(bpm / c['bpm'] - 1) * 100:+.2f}" if bpm else "no beat"
        meter_ok = "" if not bpm else (f"{g['meter']}" + ("" if g["meter"] == c["meter"] else " (wrong)"))
        phase = "-" if c["one"] is None else (("right" if eight_phase_right(g, c) else "wrong") +
                                              f" ({eight_count_share(g, c):.2f})")
        f_in = beat_f(g["beats"], c["truth"]) if bpm else 0.0
        timing = "-"
        if c["name"] in lodo:
            (w, v), f_lodo, t_lodo = lodo[c["name"]]
            f_lodo = f"{f_lodo:.2f} ({w:g}, {v})"
            if t_lodo is not None and bpm:
                t_in = timing_beats(g["beats"], c)
                timing = f"{t_lodo:+.3f} / {t_in:+.3f} ({t_lodo * c['period'] * 1000:+.0f} / {t_in * c['period'] * 1000:+.0f} ms)"
        else:
            f_lodo = "-"
        if bpm:  # phase of the first beat against the truth grid, in beats, in [-0.5, 0.5)
            ph = f"{((g['beats'][0] - c['truth'][0]) / c['period'] + 0.5) % 1 - 0.5:+.2f}"
        else:
            ph = "-"
        extra = ""
        if "truth4" in c and bpm:
            extra = f" [4 frames/beat grid: F {beat_f(g['beats'], c['truth4']):.2f}]"
        row([c["name"], f"{c['bpm']:.2f}", f"{bpm:.2f}" if bpm else "-", err, meter_ok, phase, f_lodo,
             f"{f_in:.2f}{extra}", ph, timing, f"{g['tempo']['confidence'] if bpm else 0:.2f}"])

    def summary(label, sel):
        if not sel:
            return
        n = len(sel)
        tempo = sum(1 for c in sel if grids[c["name"]]["tempo"] and abs(grids[c["name"]]["tempo"]["bpm"] / c["bpm"] - 1) <= 0.02)
        meter = sum(1 for c in sel if grids[c["name"]]["tempo"] and grids[c["name"]]["meter"] == c["meter"])
        fl = [lodo[c["name"]][1] for c in sel if c["name"] in lodo]
        tl = [abs(lodo[c["name"]][2]) for c in sel if c["name"] in lodo and lodo[c["name"]][2] is not None]
        fi = [beat_f(grids[c["name"]]["beats"], c["truth"]) for c in sel]
        ph = [eight_phase_right(grids[c["name"]], c) for c in sel if c["one"] is not None]
        counted = [eight_count_share(grids[c["name"]], c) >= 0.5 for c in sel if c["one"] is not None]
        pl = [prior_lodo[c["name"]][1] for c in sel if c["name"] in prior_lodo]
        print(f"{label}: tempo within 2% {tempo}/{n}" + (f" (prior LODO {sum(pl)}/{len(pl)})" if pl else "") +
              f", meter {meter}/{n}, beat F >= 0.90 LODO {sum(f >= 0.9 for f in fl)}/{len(fl)} "
              f"(mean {np.mean(fl) if fl else 0:.2f}; in-fold mean {np.mean(fi):.2f}), "
              + (f"mean |timing| LODO {np.mean(tl):.3f} beat, median {np.median(tl):.3f}, " if tl else "") +
              f"8-count phase right "
              f"{sum(ph)}/{len(ph)}, counted from the right one (most 8-count starts nearest a true one) "
              f"{sum(counted)}/{len(counted)}")

    print()
    summary("Dance with Melody 4/4", [c for c in cases if c["name"].startswith("DANCE") and c["meter"] == 4])
    summary("Dance with Melody waltz", [c for c in cases if c["name"].startswith("DANCE") and c["meter"] == 3])
    summary("Perfume, full dances", [c for c in cases if c["name"] in PERFUME and not c["name"].endswith("_test")])
    summary("Perfume, test clips", [c for c in cases if c["name"].endswith("_test")])
    summary("generated sample", [c for c in cases if c["name"] == "sample"])
    if prior_lodo:
        chosen = sorted({v for v, _ in prior_lodo.values()})
        print(f"tempo prior chosen per fold (centre BPM, width octaves): {chosen}")

    # Where each motion cue sits against the true beat: is there a constant lead or lag?
    timed = [c for c in cases if (c["name"].startswith("DANCE") and c["meter"] == 4) or c["name"] == "sample"
             or c["name"] in ("aachan", "kashiyuka", "nocchi")]
    if timed:
        print(f"\n{title}motion cues against the true beat (where each signal's beat-rate component peaks, "
              "in beats from the beat; - = before)\n")
        cols = ["take", "BPM", "fps", "weight effort peak (beats / ms)", "foot speed peak (beats)",
                "pelvis lowest (beats)", "grid beats, median (beats / ms, + = late)"]
        header(cols)
        effort_dwm = []
        bvh = {}
        for c in timed:
            g = grids[c["name"]]
            if c["name"].startswith("DANCE"):
                sig, fps, win = dwm_cue_signals(c["path"]), c["fps"], (None, None)
            else:
                sig, fps = bvh_cue_signals(c["path"])
                bvh[c["name"]] = sig
                win = (c["truth"][0], c["truth"][-1]) if c["name"] == "sample" else (None, None)
            # Peaks before the beat, in [-1, 0): effort peaks about half a beat before, where a
            # window centred on the beat would split the takes across +-0.5.
            e = cue_peak_beats(sig["effort"], fps, c, *win)[0] % 1.0 - 1.0
            feet = f"{cue_peak_beats(sig['feet'], fps, c, *win)[0] % 1.0 - 1.0:+.3f}" if "feet" in sig else "-"
            pelvis = wrap_beats(cue_peak_beats(sig["pelvis"], fps, c, *win)[0] + 0.5)
            tb = timing_beats(g["beats"], c) if g["tempo"] else float("nan")
            if c["name"].startswith("DANCE"):
                effort_dwm.append((e, e * c["period"]))
            row([c["name"], f"{c['bpm']:.2f}", f"{fps:.1f}", f"{e:+.3f} / {e * c['period'] * 1000:+.0f}", feet,
                 f"{pelvis:+.3f}", f"{tb:+.3f} / {tb * c['period'] * 1000:+.0f}"])
        if effort_dwm:
            b, ms = np.array(effort_dwm).T
            print(f"\nDance with Melody 4/4: weight effort's beat-rate peak {b.mean():+.3f} +- {b.std():.3f} beat "
                  f"(median {np.median(b):+.3f}); in time {ms.mean() * 1000:+.0f} +- {ms.std() * 1000:.0f} ms "
                  f"(relative spread {b.std() / abs(b.mean()):.2f} in beats, {ms.std() / abs(ms.mean()):.2f} in time)")
        names = [n for n in ("aachan", "kashiyuka", "nocchi") if n in bvh]
        for a, b in [(names[i], names[j]) for i in range(len(names)) for j in range(i + 1, len(names))]:
            for key in ("effort", "pelvis"):
                lag, r = lag_frames(bvh[a][key], bvh[b][key])
                print(f"Perfume {key} (BVH channels): {a} lags {b} by {lag:+.2f} frames "
                      f"({lag / 40.0 * 130 / 60:+.3f} beat at 130 BPM), r {r:.2f}")

    # Count one in 4/4: where the dancing starts against where the repeated figures begin.
    fours = [c for c in cases if c["name"].startswith("DANCE") and c["meter"] == 4]
    if fours:
        print(f"\n{title}4/4 count one: where the dancing starts, and where the figures begin\n")
        cols = ["take", "body speed in beats 1-4 / median", "dancing starts (beat)", "start rule: count one on beat",
                "repetition change by beat of the bar (1 2 3 4)", "z", "rule", "count one on beat"]
        header(cols)
        for c in fours:
            g = grids[c["name"]]
            start = grid(args, c["path"], c["fps"], extra=["--count-one-min-repetition-z", "0"])
            one_at = lambda gg: round((gg["eight_counts"][0] - c["one"]) / c["period"]) % 8
            speed = first_beats_speed(c)
            prof = repetition_by_bar_beat(args, c, g)
            row([c["name"], " ".join(f"{v:.2f}" for v in speed), f"{g['mocap']['danced_s'][0] / c['period']:.2f}",
                 f"{one_at(start)} (mod 8)", " ".join(f"{v:.2f}" for v in prof), f"{g['count_one']['repetition_z']:.2f}",
                 g["count_one"]["rule"], f"{one_at(g)} (mod 8)"])

    # Sync: the three Dance-with-Melody takes with their mp3, and the sample with its song.
    print(f"\n{title}sync (segment --audio; offset from config.json for Dance with Melody)\n")
    cols = ["take", "motion BPM", "audio BPM", "ratio", "on-beat share", "drift (beats)", "follows_audio"]
    header(cols)
    pairs = []
    for n in ("DANCE_C_2", "DANCE_R_2", "DANCE_W_1"):
        mp3 = os.path.join(args.data, "dance_with_melody", n, "audio.mp3")
        if os.path.exists(mp3):
            pairs.append((n, os.path.join(args.data, "dance_with_melody", n, "skeletons.json"), mp3, []))
    pairs.append(("sample", os.path.join(sample, "dance.bvh"), os.path.join(sample, "song.wav"),
                  ["--offset", str(tj["offset_s"])]))
    for n, mocap, song, extra in pairs:
        s = json.loads(run([args.bin, "segment", mocap, "--audio", song] + extra).stdout)["sync"]
        row([n, f"{s['motion_bpm']:.2f}", f"{s['audio_bpm']:.2f}", f"{s['ratio']:.4f}", f"{s['on_beat_fraction']:.2f}",
             f"{s['drift_beats']:.2f}", str(s["follows_audio"]).lower()])
    heard = json.loads(run([args.bin, "beats", os.path.join(sample, "song.wav")]).stdout)["beats"]
    song = tj["beats"]
    dev = [min((b - t for t in song), key=abs) for b in heard if song[0] - 0.25 <= b <= song[-1] + 0.25]
    print(f"\nsample's heard beats (beats song.wav) against truth.json, {len(dev)} inside the song's grid: "
          f"median {np.median(dev) * 1000:+.1f} ms, mean {np.mean(dev) * 1000:+.1f} ms, s.d. {np.std(dev) * 1000:.1f} ms")
    j = json.loads(run([args.bin, "segment", os.path.join(sample, "dance.bvh"), "--audio",
                        os.path.join(sample, "song.wav"), "--auto-offset"]).stdout)
    e = j["offset_estimate"]
    print(f"\nsample --auto-offset: {j['offset_s']:.4f} s (truth {tj['offset_s']} s, error "
          f"{(j['offset_s'] - tj['offset_s']) * 1000:+.1f} ms), confidence {e['confidence']:.2f}, runner-up "
          f"{e['runner_up_offset_s']:.3f} s, whole-beat margin {e['whole_beat_margin']:.2f}, accepted {e['accepted']}")
    if triple:
        print(f"\n{title}waltzes: which grid the body follows (skeleton only)\n")
        cols = ["take", "frames", "beats", "frames - 4 x beats", "longest steady-phase run (beats)",
                "truth grid's drift over it (frames)", "local beat phase (frames mod 4), every 12 frames"]
        header(cols)
        for c in triple:
            frames, total, phases, run_beats, drift = waltz_evidence(args.data, c["name"])
            row([c["name"], str(frames), str(total), str(frames - 4 * total), f"{run_beats:.0f}", f"{drift:.1f}",
                 " ".join(f"{p:.1f}" for p in phases)])
    perfume_clips = [n for n in PERFUME if os.path.exists(os.path.join(pf, n + ".bvh"))]
    if perfume_clips:
        print(f"\n{title}Perfume: what each clip holds (BVH channels only)\n")
        cols = ["clip", "s", "median rotation speed (rad/s)", "root travels (m)", "130 BPM peak / median",
                "65 BPM peak / median", "choreoseg confidence"]
        header(cols)
        for n in perfume_clips:
            dur, med, root_m, p130, p65 = perfume_activity(os.path.join(pf, n + ".bvh"))
            g = grids[n]
            conf = g["tempo"]["confidence"] if g["tempo"] else g.get("confidence", 0.0)
            row([n, f"{dur:.1f}", f"{med:.1f}", f"{root_m:.1f}", f"{p130:.1f}", f"{p65:.1f}",
                 f"{conf:.2f}" if g["tempo"] else "no beat"])
    if not args.no_segmentation and os.path.isdir(os.path.join(args.data, "dance_with_melody")):
        import tempfile
        rows_s = segmentation_on_motion(args, tempfile.mkdtemp(prefix="choreoseg-mgseg-"))
        # The count-one rule, leave-one-dance-out on the other dances of the same meter's okada F1
        # (ties: the middle of the maximising values).
        grid_of_meter = {3: WALTZ_ONE_GRID, 4: DUPLE_ONE_Z_GRID}
        default_of_meter = {3: WALTZ_ONE_DEFAULT, 4: DUPLE_ONE_Z_DEFAULT}
        start_rule_of_meter = {3: -1.0, 4: 0.0}
        one_lodo = {}
        for n, fn in rows_s.items():
            values = grid_of_meter[fn["meter"]]
            others = [o for o, fo in rows_s.items() if o != n and fo["meter"] == fn["meter"]]
            means = [np.mean([rows_s[o].get(v, 0.0) for o in others]) for v in values]
            best = [v for v, m in zip(values, means) if m >= max(means) - 1e-12]
            one_lodo[n] = best[len(best) // 2]
        print(f"\n{title}okada F1 (+-0.5 beat) on the motion grid vs the annotation grid\n")
        print("count one: waltz = beats after the bar's effort peak (-1: where the dancing starts); "
              "4/4 = min repetition z (0: where the dancing starts)\n")
        cols = ["dance", "annotation grid", "motion grid (LODO count one)", "motion grid (in-fold, default)",
                "motion grid (count one where the dancing starts)", "difference (LODO)"]
        header(cols)
        res = []
        cell = lambda v: f"{v:.3f}" if v is not None else "no beat"
        for n, f in rows_s.items():
            fa = f["annotation"]
            fm_in = f.get(default_of_meter[f["meter"]])
            fm_start = f.get(start_rule_of_meter[f["meter"]])
            fm_lodo = f.get(one_lodo[n])
            res.append((f["meter"], fa, fm_lodo, fm_in, fm_start))
            row([n, f"{fa:.3f}", cell(fm_lodo) + f" ({one_lodo[n]:g})", cell(fm_in), cell(fm_start),
                 f"{fm_lodo - fa:+.3f}" if fm_lodo is not None else "-"])
        for meter, label in ((4, "4/4 mean (7)"), (3, "waltz mean (10)")):
            sel = [r for r in res if r[0] == meter and r[2] is not None]
            if sel:
                fa, fl, fi, fs = (np.mean([r[k] for r in sel]) for k in (1, 2, 3, 4))
                row([label, f"{fa:.3f}", f"{fl:.3f}", f"{fi:.3f}", f"{fs:.3f}", f"{fl - fa:+.3f}"])
    c2 = os.path.join(args.data, "dance_with_melody", "DANCE_C_2")
    if os.path.isdir(c2):
        r = run([args.bin, "segment", os.path.join(c2, "skeletons.json"), "--audio", os.path.join(c2, "audio.mp3"),
                 "--auto-offset"])
        j = json.loads(r.stdout)
        e = j["offset_estimate"]
        print(f"DANCE_C_2 --auto-offset: best {e['offset_s']:.3f} s, confidence {e['confidence']:.2f}, margin "
              f"{e['whole_beat_margin']:.2f}, accepted {e['accepted']}; offset used {j['offset_s']:.3f} s "
              f"(config.json {156 / 25:.2f} s)")


if __name__ == "__main__":
    main()
