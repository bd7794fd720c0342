#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Quality of `choreoseg synth`: match against random order and against the paper's baseline
(the same dances cut every 4 beats, joined in random order), on the generated sample and on
Perfume, for a silent grid at a new tempo and for a generated song heard through the audio
module; plus the time a 60 s dance for a 60 s song takes (hyperfine).

Libraries (each take segmented beside a copy of its BVH):
  sample   data/sample/dance.bvh, `segment --bpm 120 --first-beat 1 --offset 0.25`
  perfume  ../shared/data/perfume/{aachan,kashiyuka,nocchi}.bvh, `segment --bpm 130 --first-beat 0.42`
with --method okada (choreographic primitives) or --method beats4 (the paper's baseline).

Columns, from each plan's "quality" (random rows: the mean over seeds 1-5):
  join cost    mean transition cost of the joins, body heights (pose distance after aligning
               root and heading + 0.25 beat x joint-velocity mismatch)
  beat align   AIST++ beat-alignment score of the output's kinematic beats against the song's
  max jump     largest joint step at a join / median frame-to-frame joint motion
  sliding      mean speed of planted feet along the floor, body heights/s (the takes' own
               over the same contacts in brackets)
  replays      joins that replay a take's own order / joins

Usage: /usr/bin/python3 tools/accuracy/synth_table.py [--build build] [--data DIR] [--out docs/synth.md]
       [--no-timing]
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
CHECKOUT = os.path.dirname(os.path.dirname(HERE))
SEEDS = [1, 2, 3, 4, 5]


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        sys.exit("failed: " + " ".join(cmd) + "\n" + r.stderr)
    return r


def make_library(cli, work, name, takes, grid_args, method):
    lib = os.path.join(work, f"{name}-{method}")
    os.makedirs(lib, exist_ok=True)
    for bvh in takes:
        dst = os.path.join(lib, os.path.basename(bvh))
        shutil.copyfile(bvh, dst)
        run([cli, "segment", dst, *grid_args, "--method", method, "-o", dst[:-4] + ".json"])
    return lib


def synth(cli, lib, target, out, extra):
    plan = out + ".plan.json"
    run([cli, "synth", "--library", lib, *target, "-o", out, "--plan", plan, *extra])
    return json.load(open(plan))["quality"], json.load(open(plan))


def row(qs, plans):
    n = len(qs)
    mean = lambda k: sum(q[k] for q in qs) / n
    joins = sum(len(p["joins"]) for p in plans) / n
    return {"join_cost": mean("mean_join_cost_h"), "beat_alignment": mean("beat_alignment"),
            "max_step": mean("max_join_step_ratio"), "worst_step": max(q["max_join_step_ratio"] for q in qs),
            "max_jump": mean("max_join_jump_ratio"),
            "sliding": mean("foot_sliding_h_per_s"), "takes_sliding": mean("library_foot_sliding_h_per_s"),
            "replays": mean("continuations"), "joins": joins}


def fmt_row(label, r, n):
    step = f"{r['max_step']:.2f}" + (f" (worst {r['worst_step']:.2f})" if n > 1 else "")
    return (f"| {label} | {r['join_cost']:.4f} | {r['beat_alignment']:.3f} | {step} | {r['max_jump']:.2f} | "
            f"{r['sliding']:.4f} ({r['takes_sliding']:.4f}) | {r['replays']:.0f} / {r['joins']:.0f} |")


def hyperfine(cmd, work):
    if not shutil.which("hyperfine"):
        return None
    out = os.path.join(work, "hf.json")
    run(["hyperfine", "--warmup", "1", "--runs", "10", "--export-json", out, cmd])
    r = json.load(open(out))["results"][0]
    return r["mean"], r["stddev"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(CHECKOUT, "build"))
    ap.add_argument("--data", default=os.environ.get("CHOREOSEG_SHARED_DATA",
                                                      os.path.join(os.path.dirname(CHECKOUT), "shared", "data")))
    ap.add_argument("--out", default=os.path.join(CHECKOUT, "docs", "synth.md"))
    ap.add_argument("--no-timing", action="store_true")
    a = ap.parse_args()
    cli, gen = os.path.join(a.build, "choreoseg"), os.path.join(a.build, "choreoseg-gen")
    work = tempfile.mkdtemp(prefix="synth_table_")
    # A new song for the audio rows: another generated piece at 96 BPM (seed 2).
    run([gen, "sample", "--out", os.path.join(work, "song96"), "--bpm", "96", "--seed", "2"])
    song96 = os.path.join(work, "song96", "song.wav")

    sample = [os.path.join(CHECKOUT, "data", "sample", "dance.bvh")]
    sets = [("sample", sample, ["--bpm", "120", "--first-beat", "1", "--offset", "0.25"],
             [("grid 100 BPM x 64 beats", ["--bpm", "100", "--beats", "64", "--first-beat", "0.6"]),
              ("generated song, 96 BPM (audio)", ["--audio", song96])])]
    perfume_dir = os.path.join(a.data, "perfume")
    if os.path.isdir(perfume_dir):
        takes = [os.path.join(perfume_dir, f + ".bvh") for f in ("aachan", "kashiyuka", "nocchi")]
        sets.append(("perfume", takes, ["--bpm", "130", "--first-beat", "0.42"],
                     [("grid 110 BPM x 128 beats", ["--bpm", "110", "--beats", "128", "--first-beat", "0.5"]),
                      ("generated song, 96 BPM (audio)", ["--audio", song96])]))
    else:
        print(f"perfume not found under {a.data}: sample only", file=sys.stderr)

    lines = ["# `choreoseg synth`: composing a new dance from segmented primitives", "",
             "Generated by `tools/accuracy/synth_table.py` (rerun it to refresh; it needs `build/choreoseg`,",
             "`build/choreoseg-gen`, and `../shared/data/perfume` for the Perfume rows).", "",
             "Each library is the takes segmented beside copies of their BVH files: the sample with",
             "`--bpm 120 --first-beat 1 --offset 0.25`, Perfume's three full takes with `--bpm 130",
             "--first-beat 0.42`; `okada` = choreographic primitives (the default method), `beats4` = the",
             "same takes cut every 4 beats (the paper's baseline, section 5.2). Random rows are the mean",
             "over seeds 1-5. Defaults otherwise (blend 0.5 beat, repeat penalty 0.15 h within 32 beats,",
             "off-beat cost 0.02 h/beat, 0.05 h for a join that replays a take's own order).",
             "\"replays free\" sets that to 0 (`--continuation-penalty-h 0`), \"new joins only\" to 1 h.", "",
             "Columns: **join cost** = mean transition cost, body heights (pose distance after aligning root",
             "position and heading + 0.25 beat x joint-velocity mismatch); **beat align** = AIST++",
             "beat-alignment score (kinematic beats = local minima of summed joint speed, +-10 frames at",
             "60 fps; sigma 3 frames) against the song's beats; **max step** = largest joint step at a join",
             "/ median frame-to-frame joint motion (target <= 3; it includes the dancer's own motion there);",
             "**max jump** = the part of that step that is not motion (its excess over the mean of the steps",
             "either side), / the same median; **sliding** = planted feet's speed along",
             "the floor, body heights/s (the takes' own over the same contacts); **replays** = joins that",
             "replay a take's own order / joins.", "",
             "## How synth composes", "",
             "1. **Library**: every segment that starts on a beat, lasts a whole number of beats (within",
             "   0.1 beat) and moves (joints' mean speed >= 0.05 body heights/s: standing is not a",
             "   primitive) is one, with its take's beat times, its start and end posture (joint",
             "   positions relative to the floor point under the root, heading removed, in body heights)",
             "   and joint velocities (body heights per beat, central differences over 0.05 s).",
             "2. **Slots**: the target's 8-counts (plus the pickup before the first and the tail after the",
             "   last); a slot no combination of primitive lengths fills is held (the dancer stands).",
             "3. **Plan**: `match` is a dynamic programme over (beat in slot, last primitive) minimising",
             "   the sum of join costs (pose distance + 0.25 beat x velocity mismatch), a repeat penalty",
             "   (0.15 h within 32 beats, judged on each state's best path), an off-beat cost (0.02 h per",
             "   beat x (1 - the primitive's own AIST++ alignment at the target tempo)) and a continuation",
             "   penalty (0.05 h for a join that replays a take's own order). `random` draws, per slot,",
             "   uniformly among primitives that still let the slot be filled exactly (mt19937_64 seed).",
             "4. **Render**: each primitive is warped piecewise-linearly from its beats to the slot's",
             "   beats and resampled at the library's frame rate; its root is turned about the up axis and",
             "   shifted along the floor so it starts where and facing the way the previous piece ended;",
             "   across each join a 0.5-beat smoothstep slerp blend runs from the previous take's own",
             "   continuation to the next piece's own lead-in.", "",
             "## What the numbers say", "",
             "- `match` beats `random` and the paper's 4-beat baseline on join cost and on beat",
             "  alignment on both libraries, and keeps every join's largest joint step under 3x the",
             "  median frame motion; random order on Perfume does not (up to ~5x): the blend then has",
             "  to swing the body through a large pose difference in half a beat.",
             "- With replays free, the cheapest plan on Perfume replays a take (every join): three",
             "  dancers of one choreography offer no cheaper transition than the original. The default",
             "  0.05 h continuation penalty makes a quarter to a third of the joins new ones, at",
             "  a join cost still ~10x below random; \"new joins only\" costs more and moves less on the beat.",
             "- Planned by `match`, the 4-beat cuts do about as well as the primitives on these",
             "  measures (most of their joins replay the take, and a replayed 4-beat cut is the take",
             "  itself): what the paper's viewers disliked in the 4-beat dances, the character changing",
             "  move in the middle of a primitive, is a random-order effect these numbers do not see.",
             "- Foot sliding of a retimed dance is compared with the takes' own over the same contacts;",
             "  slower target tempi lower both speeds, so compare rows within one table only.", ""]
    configs = [("match", "okada", ["--order", "match"], [0]),
               ("match, replays free", "okada", ["--order", "match", "--continuation-penalty-h", "0"], [0]),
               ("match, new joins only", "okada", ["--order", "match", "--continuation-penalty-h", "1"], [0]),
               ("random", "okada", ["--order", "random"], SEEDS),
               ("every 4 beats, random (paper)", "beats4", ["--order", "random"], SEEDS),
               ("every 4 beats, match", "beats4", ["--order", "match"], [0])]
    for name, takes, grid_args, targets in sets:
        libs = {m: make_library(cli, work, name, takes, grid_args, m) for m in ("okada", "beats4")}
        for tname, target in targets:
            lines += [f"## {name}: {tname}", "",
                      "| plan | join cost (h) | beat align | max step (x median) | max jump (x median) | sliding h/s (takes) | replays |",
                      "|---|---|---|---|---|---|---|"]
            for label, method, extra, seeds in configs:
                qs, plans = [], []
                for s in seeds:
                    out = os.path.join(work, f"{name}-{method}-{len(lines)}-{s}.bvh")
                    q, p = synth(cli, libs[method], target, out, extra + (["--seed", str(s)] if s else []))
                    qs.append(q)
                    plans.append(p)
                lines.append(fmt_row(label, row(qs, plans), len(seeds)))
            lines.append("")

    if not a.no_timing:
        run([gen, "sample", "--out", os.path.join(work, "song60"), "--bpm", "120", "--eight-counts", "15",
             "--seed", "3"])
        song60 = os.path.join(work, "song60", "song.wav")
        lines += ["## Speed: a 60 s dance for a 60 s song", "",
                  "`hyperfine --warmup 1 --runs 10` on the whole command (hearing the song, reading the",
                  "library's segment JSON and BVH files, planning, rendering, measuring, writing the BVH);",
                  "the song is a generated 120 BPM piece of 15 8-counts (62 s). Target: under 1 s.", "",
                  "| library | mean (s) | sd (s) |", "|---|---|---|"]
        for name, takes, grid_args, _ in sets:
            lib = os.path.join(work, f"{name}-okada")
            t = hyperfine(f"{cli} synth --library {lib} --audio {song60} -o {work}/t.bvh", work)
            if t:
                lines.append(f"| {name} ({len(takes)} take{'s' if len(takes) > 1 else ''}) | {t[0]:.3f} | {t[1]:.3f} |")
        lines.append("")
    lines += ["Reproduce: `cmake --build build --target choreoseg choreoseg-gen && "
              "/usr/bin/python3 tools/accuracy/synth_table.py`", ""]
    text = "\n".join(lines)
    # The work folder's name is this machine's: keep it out of the committed doc.
    text = text.replace(work, "$WORK")
    with open(a.out, "w") as f:
        f.write(text)
    shutil.rmtree(work)
    print(text)


if __name__ == "__main__":
    main()
