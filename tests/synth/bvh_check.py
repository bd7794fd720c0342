#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""An independent BVH check for the synth tests: a reader written from the format's
description, sharing no code with choreoseg. Prints one JSON line:
{"joints", "end_sites", "channels", "frames", "frame_time", "root_channels", "names"}
and exits 1 (message on stderr) for anything a BVH reader would reject."""
import json
import sys


def fail(msg):
    print(f"bvh_check: {msg}", file=sys.stderr)
    sys.exit(1)


def main(path):
    text = open(path, encoding="utf-8").read()
    tokens = text.split()
    pos = 0

    def take():
        nonlocal pos
        if pos >= len(tokens):
            fail("unexpected end of file")
        pos += 1
        return tokens[pos - 1]

    if take() != "HIERARCHY":
        fail("no HIERARCHY")
    joints, channels, end_sites, depth, root_channels = [], 0, 0, 0, None
    while True:
        t = take()
        if t in ("ROOT", "JOINT"):
            joints.append(take())
            if take() != "{":
                fail(f"no '{{' after {joints[-1]}")
            depth += 1
            if take() != "OFFSET":
                fail(f"no OFFSET in {joints[-1]}")
            [float(take()) for _ in range(3)]
            if take() != "CHANNELS":
                fail(f"no CHANNELS in {joints[-1]}")
            n = int(take())
            names = [take() for _ in range(n)]
            for c in names:
                if c not in ("Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"):
                    fail(f"unknown channel {c}")
            if root_channels is None:
                root_channels = n
            channels += n
        elif t == "End":
            if take() != "Site" or take() != "{" or take() != "OFFSET":
                fail("bad End Site")
            [float(take()) for _ in range(3)]
            if take() != "}":
                fail("End Site not closed")
            end_sites += 1
        elif t == "}":
            depth -= 1
        elif t == "MOTION":
            break
        else:
            fail(f"unexpected token {t}")
    if depth != 0:
        fail(f"unbalanced braces ({depth})")
    if take() != "Frames:":
        fail("no Frames:")
    frames = int(take())
    if take() != "Frame" or take() != "Time:":
        fail("no Frame Time:")
    frame_time = float(take())
    values = tokens[pos:]
    if len(values) != frames * channels:
        fail(f"{len(values)} values for {frames} frames x {channels} channels")
    for v in values:
        x = float(v)
        if x != x or abs(x) == float("inf"):
            fail("non-finite value")
    # Every frame on its own line with exactly `channels` values.
    lines = text.split("MOTION", 1)[1].strip().splitlines()[2:]
    if len(lines) != frames or any(len(l.split()) != channels for l in lines):
        fail("frame lines do not hold one frame each")
    print(json.dumps({"joints": len(joints), "end_sites": end_sites, "channels": channels, "frames": frames,
                      "frame_time": frame_time, "root_channels": root_channels, "names": joints}))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        fail("usage: bvh_check.py FILE.bvh")
    main(sys.argv[1])
