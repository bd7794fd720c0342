# SPDX-License-Identifier: GPL-3.0-or-later
"""Clips, truth and folds for the learned beat activation (folds stratified by genre: the i-th clip of a genre, ids sorted, in fold i % 5)."""
import csv
import glob
import json
import os
import subprocess
import sys

import numpy as np

# Annotation files are read as the accuracy script reads them.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "accuracy"))
from beats_table import read_beats  # noqa: E402

FPS = 100.0
CLASSICAL_CUT_S = 15.05  # classical copies hold only the first 15.05 s of the clip
K_FOLDS = 5


def gtzan_clips(data):
    """All GTZAN clips with audio: dict id, genre, audio, beats, downbeats, bpm, fold, end_s."""
    ann = os.path.join(data, 'gtzan_beats/annotations')
    clips = []
    with open(os.path.join(data, 'gtzan_dev/manifest.csv')) as f:
        for row in csv.DictReader(f):
            clips.append(dict(id=row['id'], genre=row['genre'],
                              audio=os.path.join(data, 'gtzan_dev', row['audio']),
                              end_s=float(row['duration_s'])))
    for wav in sorted(glob.glob(os.path.join(data, 'gtzan_beats/audio16k/*.wav'))):
        cid = os.path.basename(wav)[:-4]
        clips.append(dict(id=cid, genre=cid.split('.')[0], audio=wav, end_s=30.0))
    for c in clips:
        g, n = c['id'].split('.')
        c['beats'], c['downbeats'] = read_beats(os.path.join(ann, f'beats/gtzan_{g}_{n}.beats'))
        with open(os.path.join(ann, f'tempo/gtzan_{g}_{n}.bpm')) as f:
            c['bpm'] = float(f.read().split()[0])
        if c['end_s'] < 20:
            c['end_s'] = CLASSICAL_CUT_S
    # Within each genre: ids ascending, the i-th clip in fold i % 5.
    by_genre = {}
    for c in clips:
        by_genre.setdefault(c['genre'], []).append(c)
    for g, cs in by_genre.items():
        for i, c in enumerate(sorted(cs, key=lambda c: c['id'])):
            c['fold'] = i % K_FOLDS
    return sorted(clips, key=lambda c: c['id'])


def corpus_clips(root):
    """Pieces of `choreoseg-gen music-corpus` in ROOT/seed*/: fold = index % 5 in its listing."""
    out = []
    for d in sorted(glob.glob(os.path.join(root, 'seed*'))):
        with open(os.path.join(d, 'index.json')) as f:
            idx = json.load(f)
        for i, p in enumerate(idx['pieces']):
            with open(os.path.join(d, p['truth'])) as f:
                t = json.load(f)
            has = t.get('has_beats', True)
            out.append(dict(id=f"synth.{os.path.basename(d)}.{p['name']}", genre='synthetic',
                            audio=os.path.join(d, p['wav']), fold=i % K_FOLDS, bpm=None,
                            beats=np.array(t['beats']) if has else np.array([]),
                            downbeats=np.array(t['downbeats']) if has else np.array([]),
                            end_s=None))
    return out


def dump_features(binary, clips, cache):
    """Runs the C++ feature dumper on clips whose features are not cached yet."""
    os.makedirs(cache, exist_ok=True)
    todo = [c for c in clips if not os.path.exists(os.path.join(cache, c['id'] + '.npy'))]
    if todo:
        lst = os.path.join(cache, 'todo.tsv')
        with open(lst, 'w') as f:
            for c in todo:
                f.write(f"{c['id']}\t{c['audio']}\n")
        subprocess.run(['nice', '-n', '10', binary, lst, cache], check=True)
    for c in clips:
        c['features'] = os.path.join(cache, c['id'] + '.npy')
