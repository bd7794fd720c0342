#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Segmenting from a soundtrack, end to end, on real motion: the Dance-with-Melody dancers
played against music rendered with exact beats.

The Dance-with-Melody skeletons are beat-normalised (12.50 frames a beat in 4/4, 4.02-4.07 in
the waltzes; ../shared/data/dance_with_melody/SOURCES.md), so a take played at
fps = frames_per_beat * BPM / 60 dances at BPM. Each dance is played against a constant-tempo
piece whose beats are known exactly, with its frame 0 on an 8-count start of the music; then
`choreoseg segment TAKE --audio SONG --offset T0 --fps F` has to hear tempo, beats, bars and the
8-count phase from the audio alone, and its boundaries are scored against the ChoreoNet units
(unit k starts at T0 + start_beat * 60 / BPM), F1 at +-0.5 beat, one-to-one matching. Beside
it: the same take on the exact grid of that music (`--grid`), which isolates what hearing
costs, and `beats4` on both.

Soundtracks:
  pop909  4/4 dances only: a POP909 piano arrangement (../shared/data/pop909) rendered with
          fluidsynth and the FluidR3 GM soundfont; beats and downbeats from its beat_midi.txt.
          Songs qualify when their beats keep one tempo (inter-beat coefficient of variation
          below MAX_BEAT_CV) and every bar has four beats; each dance takes the --songs
          lowest-numbered unused songs within TEMPO_MATCH_RATIO of its annotated tempo that are
          long enough (dances in table order, so no song serves two dances).
          The 8-counts are counted in pairs of bars from the song's first downbeat, and T0 is
          the first such start at least LEAD_S into the song.
  gen     every dance: a piece of the project's generator (`choreoseg-gen music`, drums, bass
          and a chord pad; the waltz pattern in 3/4) at the dance's annotated tempo.
Neither kind of music was used to choose any default. The boundary model is the one fitted
without the dance (leave-one-dance-out, as in segmentation_table.py --lodo), unless
--shipped-model.

Usage: /usr/bin/python3 tools/accuracy/soundtrack_table.py [--bin build/choreoseg] [--gen build/choreoseg-gen]
       [--data DIR] [--cache build/soundtrack_cache] [--soundtracks pop909,gen] [--songs 3] [--shipped-model] [--extra "FLAGS"]
       [--markdown]
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, "tools", "train"))
from segmentation_table import score  # noqa: E402  (one-to-one boundary matching)

MAX_BEAT_CV = 0.005        # "constant tempo": POP909 songs vary by up to 20%; 0.5% is a steady click
TEMPO_MATCH_RATIO = 1.15   # a dancer stretched by more than 15% would move unnaturally fast or slow
LEAD_S = 4.0               # the tracker hears some music before the dancer starts, as at a real take
TAIL_S = 2.0               # and after the dancer stops (the last bar needs its successor beat)
BEAT_TOLERANCE_S = 0.07    # mir_eval's beat F-measure window
SOUNDFONT = "/usr/share/sounds/sf2/FluidR3_GM.sf2"  # Debian fluid-soundfont-gm
RENDER_RATE_HZ = 22050     # the tracker analyses at most 16 kHz; 22.05 kHz keeps the files small


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("failed: " + " ".join(cmd) + "\n" + r.stderr)
    return r


def read_dance(dwm, name):
    """Frames, meter, total beats, annotated BPM and unit start beats (plus the last end)."""
    text = open(os.path.join(dwm, "derived_cau_boundaries", name + ".cau.csv")).read()
    total = int(re.search(r"total_beats=(\d+)", text).group(1))
    period = float(re.search(r"beat_period_s=([0-9.]+)", text).group(1))
    rows = [l.split(",") for l in text.splitlines() if l and not l.startswith("#")]
    header, rows = rows[0], rows[1:]
    sb, db = header.index("start_beat"), header.index("duration_beats")
    starts = [float(r[sb]) for r in rows] + [float(rows[-1][sb]) + float(rows[-1][db])]
    frames = json.load(open(os.path.join(dwm, name, "skeletons.json")))["length"]
    return {"name": name, "meter": 3 if "_W_" in name else 4, "frames": frames, "total_beats": total,
            "bpm": 60.0 / period, "unit_beats": starts, "skeleton": os.path.join(dwm, name, "skeletons.json")}


def pop909_songs(root):
    """Qualifying POP909 songs: (id, bpm, beats, downbeats), ascending id."""
    out = []
    for sid in sorted(os.listdir(root)):
        path = os.path.join(root, sid, "beat_midi.txt")
        if not os.path.isfile(path):
            continue
        t = np.loadtxt(path)
        beats, down = t[:, 0], t[:, 0][t[:, 2] == 1]
        ibi = np.diff(beats)
        gaps = np.diff(np.flatnonzero(t[:, 2] == 1))
        if ibi.std() / ibi.mean() < MAX_BEAT_CV and len(gaps) and (gaps == 4).all():
            out.append((sid, 60.0 / np.median(ibi), beats, down))
    return out


def render_pop909(root, sid, cache):
    wav = os.path.join(cache, "pop909", sid + ".wav")
    if not os.path.isfile(wav):
        os.makedirs(os.path.dirname(wav), exist_ok=True)
        part = wav + ".part"
        run(["fluidsynth", "-ni", "-q", "-F", part, "-T", "wav", "-r", str(RENDER_RATE_HZ), "-g", "0.7",
             SOUNDFONT, os.path.join(root, sid, sid + ".mid")])
        os.replace(part, wav)
    return wav


def pop909_tracks(dance, songs, used, root, cache, count):
    return [t for t in (pop909_track(dance, songs, used, root, cache) for _ in range(count)) if t]


def pop909_track(dance, songs, used, root, cache):
    need_s = dance["total_beats"] * 60.0 / dance["bpm"] * TEMPO_MATCH_RATIO + LEAD_S + TAIL_S
    for sid, bpm, beats, down in songs:
        ratio = bpm / dance["bpm"]
        if sid in used or not (1 / TEMPO_MATCH_RATIO <= ratio <= TEMPO_MATCH_RATIO):
            continue
        eights = down[::2]
        starts = eights[eights >= LEAD_S]
        if not len(starts) or beats[-1] - starts[0] < need_s - LEAD_S:
            continue
        used.add(sid)
        return {"label": "pop909 " + sid, "wav": render_pop909(root, sid, cache), "bpm": bpm, "t0": starts[0],
                "beats": beats, "downbeats": down, "eight_counts": eights}
    return None


def gen_track(dance, gen_bin, cache):
    name = f"{dance['name']}_{dance['bpm']:.2f}"
    out = os.path.join(cache, "gen")
    path = os.path.join(out, name + ".json")
    dur = dance["total_beats"] * 60.0 / dance["bpm"] + LEAD_S + TAIL_S + 4.0
    if not os.path.isfile(path):
        pattern = ["--meter", "3", "--pattern", "waltz"] if dance["meter"] == 3 else ["--pattern", "rock"]
        run([gen_bin, "music", "--out", out, "--name", name, "--bpm", f"{dance['bpm']:.4f}", "--duration",
             f"{dur:.1f}", "--first-beat", "0.5", "--chord-pad", "--seed", "1"] + pattern)
    g = json.load(open(path))
    eights = np.array(g["eight_counts"])
    return {"label": "gen", "wav": os.path.join(out, name + ".wav"), "bpm": dance["bpm"],
            "t0": eights[eights >= LEAD_S][0], "beats": np.array(g["beats"]),
            "downbeats": np.array(g["downbeats"]), "eight_counts": eights}


def exact_grid(track, meter, path):
    """The music's own beats, with 8-counts in step with the dancer's (one at T0)."""
    t0, eights = track["t0"], track["eight_counts"]
    json.dump({"tempo": {"bpm": track["bpm"], "confidence": 1.0}, "meter": meter,
               "beats": [round(x, 6) for x in track["beats"]], "downbeats": [round(x, 6) for x in track["downbeats"]],
               "eight_counts": [round(x, 6) for x in eights], "tracker": "annotation"}, open(path, "w"))
    assert abs(eights - t0).min() < 1e-9


def eight_count_at(eight_counts, t0):
    """Whether an 8-count starts where the dancer's first unit does (+-70 ms)."""
    return bool(eight_counts) and bool(np.abs(np.asarray(eight_counts) - t0).min() <= BEAT_TOLERANCE_S)


def beat_f(ref, est, skip_s=5.0):
    """mir_eval's beat F-measure with its default trimming."""
    import mir_eval
    return mir_eval.beat.f_measure(mir_eval.beat.trim_beats(np.asarray(ref), skip_s),
                                   mir_eval.beat.trim_beats(np.asarray(est), skip_s))


def lodo_models(args, tmp):
    """dance name -> boundary model fitted on the other 16 dances (annotation grid)."""
    import fit_boundary_model as fbm
    dances = fbm.load_all(args.bin, args.data, tmp)
    paths = {}
    for d in dances:
        path = os.path.join(tmp, d["name"] + ".model.json")
        json.dump(fbm.model_json(fbm.fit([o for o in dances if o is not d]), "lodo-without-" + d["name"]),
                  open(path, "w"))
        paths[d["name"]] = path
    return paths


def segment(args, dance, fps, t0, src, method, model, out):
    cmd = [args.bin, "segment", dance["skeleton"], "--fps", f"{fps:.6f}", "--offset", f"{t0:.6f}",
           "--method", method, "-o", out] + src
    if model and method == "okada":
        cmd += ["--boundary-model", model]
    if "--audio" in src:
        cmd += args.extra.split()
    run(cmd)
    return json.load(open(out))


def evaluate(args, dance, track, model, tmp):
    fpb = dance["frames"] / dance["total_beats"]
    fps = fpb * track["bpm"] / 60.0
    period = 60.0 / track["bpm"]
    t0 = track["t0"]
    end = t0 + (dance["frames"] - 1) / fps
    truth = [t0 + b * period for b in dance["unit_beats"] if t0 + b * period <= end + 1e-6]
    grid = os.path.join(tmp, f"{dance['name']}.{track['label'].replace(' ', '_')}.grid.json")
    exact_grid(track, dance["meter"], grid)
    row = {"dance": dance["name"], "music": track["label"], "bpm": track["bpm"], "fps": fps}
    for gname, src in (("heard", ["--audio", track["wav"]]), ("exact", ["--grid", grid])):
        for method in ("okada", "beats4"):
            j = segment(args, dance, fps, t0, src, method, model, os.path.join(tmp, "seg.json"))
            pred = [b["audio_time_s"] for b in j["boundaries"]]
            row[(gname, method)] = score(truth, pred, 0.5 * period)
            if gname == "heard" and method == "okada":
                used = j["grid"]
                row["used_bpm"] = (used.get("tempo") or {}).get("bpm")
                row["used_eight_ok"] = eight_count_at(used.get("eight_counts"), t0)
    # What was heard: tempo, beats and the 8-count phase, from `beats` on the same audio.
    bj = json.loads(run([args.bin, "beats", track["wav"]]).stdout)
    row["heard_bpm"] = (bj.get("tempo") or {}).get("bpm")
    row["beat_f"] = beat_f(track["beats"], bj["beats"])
    row["eight_ok"] = eight_count_at(bj.get("eight_counts"), t0)
    # What the dancer alone shows (`beats --mocap`, on the mocap clock): the tempo within 2%,
    # and 8-counts in phase with the units (their median distance from a whole number of
    # 8-counts after frame 0 under a quarter beat).
    mj = json.loads(run([args.bin, "beats", "--mocap", dance["skeleton"], "--fps", f"{fps:.6f}"]).stdout)
    motion_bpm = (mj.get("tempo") or {}).get("bpm")
    cycle = 2 * dance["meter"]
    off = [(t / period + cycle / 2) % cycle - cycle / 2 for t in mj.get("eight_counts") or []]
    row["dancer_ok"] = bool(motion_bpm) and abs(motion_bpm / track["bpm"] - 1) <= 0.02 and bool(off) and \
        float(np.median(np.abs(off))) < 0.25
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "choreoseg"))
    ap.add_argument("--gen", default=os.path.join(ROOT, "build", "choreoseg-gen"))
    ap.add_argument("--data", default=os.path.join(ROOT, "..", "shared", "data"))
    ap.add_argument("--cache", default=os.path.join(ROOT, "build", "soundtrack_cache"))
    ap.add_argument("--soundtracks", default="pop909,gen")
    ap.add_argument("--songs", type=int, default=3, help="POP909 songs per 4/4 dance")
    ap.add_argument("--shipped-model", action="store_true",
                    help="okada with the shipped boundary model (in fold) instead of leave-one-dance-out")
    ap.add_argument("--extra", default="", help="extra flags for every segment run that hears the song "
                    "(e.g. --no-count-with-dancer)")
    ap.add_argument("--markdown", action="store_true")
    args = ap.parse_args()
    dwm = os.path.join(args.data, "dance_with_melody")
    pop = os.path.join(args.data, "pop909")
    if not os.path.isdir(dwm):
        sys.exit("no Dance-with-Melody data at " + dwm)
    kinds = args.soundtracks.split(",")
    if "pop909" in kinds and not os.path.isdir(pop):
        sys.exit("no POP909 data at " + pop)
    tmp = tempfile.mkdtemp(prefix="choreoseg-soundtrack-")
    names = sorted(n for n in os.listdir(os.path.join(dwm, "derived_cau_boundaries")) if n.endswith(".cau.csv"))
    dances = [read_dance(dwm, n[:-len(".cau.csv")]) for n in names]
    dances.sort(key=lambda d: (-d["meter"], d["name"][:7], int(d["name"].split("_")[-1])))
    models = {} if args.shipped_model else lodo_models(args, tmp)
    songs = pop909_songs(pop) if "pop909" in kinds else []
    used, rows = set(), []
    for d in dances:
        tracks = []
        if "pop909" in kinds and d["meter"] == 4:
            found = pop909_tracks(d, songs, used, pop, args.cache, args.songs)
            if len(found) < args.songs:
                print(f"# {d['name']}: only {len(found)} POP909 songs within {TEMPO_MATCH_RATIO}x of "
                      f"{d['bpm']:.1f} BPM", file=sys.stderr)
            tracks += found
        if "gen" in kinds:
            tracks.append(gen_track(d, args.gen, args.cache))
        for t in tracks:
            row = evaluate(args, d, t, models.get(d["name"]), tmp)
            rows.append(row)
            print(f"# {d['name']} on {t['label']} ({t['bpm']:.1f} BPM, T0 {t['t0']:.2f} s): heard okada F "
                  f"{row[('heard', 'okada')][2]:.3f}, exact {row[('exact', 'okada')][2]:.3f}", file=sys.stderr)
    report(rows, args)


def report(rows, args):
    md = args.markdown
    model = "shipped model" if args.shipped_model else "leave-one-dance-out model"
    cols = ["dance", "music", "BPM", "heard BPM", "beat F", "heard 8-count", "dancer's tempo and 8-count",
            "segmented at BPM", "its 8-count",
            f"okada heard ({model})", "okada exact grid", "beats4 heard", "beats4 exact grid"]
    print("| " + " | ".join(cols) + " |" if md else "  ".join(cols))
    if md:
        print("|" + "---|" * len(cols))

    def cells_of(r):
        hb = f"{r['heard_bpm']:.1f}" if r["heard_bpm"] else "no beat"
        ub = f"{r['used_bpm']:.1f}" if r["used_bpm"] else "no beat"
        return [r["dance"][6:], r["music"], f"{r['bpm']:.1f}", hb, f"{r['beat_f']:.3f}",
                "right" if r["eight_ok"] else "wrong", "right" if r["dancer_ok"] else "wrong", ub,
                "right" if r["used_eight_ok"] else "wrong"] + [f"{r[k][2]:.3f}" for k in KEYS]
    for r in rows:
        print("| " + " | ".join(cells_of(r)) + " |" if md else "  ".join(cells_of(r)))
    for label, sel in group_rows(rows):
        mean = [f"{np.mean([r[k][2] for r in sel]):.3f}" for k in KEYS]
        right = sum(r["eight_ok"] for r in sel)
        used = sum(r["used_eight_ok"] for r in sel)
        dancer = sum(r["dancer_ok"] for r in sel)
        cells = [f"**{label}**" if md else label, "", "", "", f"{np.mean([r['beat_f'] for r in sel]):.3f}",
                 f"{right}/{len(sel)}", f"{dancer}/{len(sel)}", "", f"{used}/{len(sel)}"] + mean
        print("| " + " | ".join(cells) + " |" if md else "  ".join(cells))


KEYS = [("heard", "okada"), ("exact", "okada"), ("heard", "beats4"), ("exact", "beats4")]


def group_rows(rows):
    groups = []
    for music in ("pop909", "gen"):
        for meter, label in ((4, "4/4"), (3, "waltz")):
            sel = [r for r in rows if r["music"].startswith(music) and ("_W_" in r["dance"]) == (meter == 3)]
            if sel:
                groups.append((f"{label} on {music} (mean of {len(sel)})", sel))
    return groups


if __name__ == "__main__":
    main()
