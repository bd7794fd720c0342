#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Fit the tempo-level decision of `choreoseg beats` (audio/src/tempo_level_model.h).

For every development clip (gtzan_dev, gtzan_beats/audio16k and the generated corpus, the clips
and folds of tools/accuracy/beats_table.py --cv) `choreoseg-tempo-candidates` lists the tempo
candidates the tracker considers (the comb peak under the prior and its x2, x1/2, x3/2, x2/3,
x3, x1/3, x4/3, x3/4 relatives) with the features the C++ computes. The candidate within 4% of
the annotated tempo (the nearest, when several are) is the right one; a clip with none cannot be
learned from and is scored wrong.

The model is a conditional logit: p(candidate) = softmax over the clip's candidates of w . x,
fitted by L2-regularised maximum likelihood (L-BFGS from zero, deterministic) with every clip
weighted by 1 / (clips of its genre), so the ten genres count alike, as the reported
genre-balanced figures do. The L2 strength is chosen by leave-one-fold-out over the folds the fit
sees (nested inside the outer five folds), maximising the genre-balanced Acc1 of the choice.

Writes OUT/ACTIVATION/fold{k}.txt (OUT is --out, ACTIVATION --activation: by default
build/tempo_level/dsp/fold{k}.txt; fitted without fold k: what `beats_table.py --cv --per-fold`
runs on fold k) and OUT/ACTIVATION/all.txt (all folds: the shipped weights), the candidate dump
cached in OUT, and with --header the C++ defaults.

Usage: /usr/bin/python3 tools/train/fit_tempo_level.py [--dump-bin build/choreoseg-tempo-candidates]
       [--data DIR] [--out build/tempo_level] [--header audio/src/tempo_level_model_defaults.h]
       [--activation dsp|net]
"""
import argparse
import hashlib
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, '..', '..'))
sys.path.insert(0, os.path.join(HERE, '..', 'accuracy'))
from beats_table import GENRES, cv_corpus  # noqa: E402
from conditional_logit import cross_fit, fit, choose, git_head, select_l2, write_model  # noqa: E402

ACC1_TOL = 0.04        # mir_eval's Acc1 tolerance: the right candidate is within 4%
L2_GRID = [0.0003, 0.001, 0.003, 0.01, 0.03, 0.1, 0.3, 1.0]  # per unit of total clip weight
FOLDS = 5
MAGIC = 'choreoseg-tempo-level 1'  # the first line audio/src/tempo_level_model.cpp expects


def dump(dump_bin, clips, cache, activation, bpm_range):
    """Rows of the candidate dump, cached per dump binary, activation and clip list."""
    h = hashlib.sha1()
    with open(dump_bin, 'rb') as f:
        h.update(f.read())
    listing = ''.join(f"{c['name']}\t{c['audio']}\n" for c in clips)
    h.update(listing.encode())
    h.update(activation.encode())
    h.update(repr(bpm_range).encode())
    path = os.path.join(cache, f'candidates-{activation}-{h.hexdigest()[:12]}.tsv')
    if not os.path.exists(path):
        os.makedirs(cache, exist_ok=True)
        lst = path + '.list'
        with open(lst, 'w') as f:
            f.write(listing)
        subprocess.run([dump_bin, lst, path, '--activation', activation, '--min-bpm', str(bpm_range[0]),
                        '--max-bpm', str(bpm_range[1])], check=True)
    with open(path) as f:
        header = f.readline().rstrip('\n').split('\t')
        rows = [line.rstrip('\n').split('\t') for line in f]
    return header[2:], rows


def build(clips, names, rows):
    """Per clip: candidate BPMs, feature matrix, index of the right candidate (or -1)."""
    by = {}
    for r in rows:
        by.setdefault(r[0], []).append((float(r[1]), [float(v) for v in r[2:]]))
    out = []
    for c in clips:
        cands = by.get(c['name'], [])
        bpm = np.array([b for b, _ in cands])
        X = np.array([x for _, x in cands]).reshape(len(cands), len(names))
        y = -1
        if c.get('bpm') and len(bpm):
            err = np.abs(bpm / c['bpm'] - 1)
            if err.min() <= ACC1_TOL:
                y = int(np.argmin(err))
        out.append(dict(clip=c, bpm=bpm, X=X, y=y))
    return out


def balanced_acc1(items, picks):
    per = {}
    for it, k in zip(items, picks):
        if not it['clip'].get('real') or not it['clip'].get('bpm'):
            continue
        per.setdefault(it['clip']['genre'], []).append(float(k >= 0 and k == it['y']))
    return float(np.mean([np.mean(per[g]) for g in GENRES if g in per]))


def per_genre(items, picks):
    rows = {}
    for it, k in zip(items, picks):
        g = it['clip']['genre']
        if not it['clip'].get('bpm'):
            continue
        rows.setdefault(g, []).append(float(k >= 0 and k == it['y']))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--dump-bin', default=os.path.join(ROOT, 'build', 'choreoseg-tempo-candidates'))
    ap.add_argument('--gen', default=os.path.join(ROOT, 'build', 'choreoseg-gen'))
    ap.add_argument('--data', default=os.environ.get('CHOREOSEG_SHARED_DATA', os.path.join(ROOT, '..', 'shared', 'data')))
    ap.add_argument('--synthetic', default=os.path.join(ROOT, 'build', 'beats_cache', 'synthetic'))
    ap.add_argument('--out', default=os.path.join(ROOT, 'build', 'tempo_level'))
    ap.add_argument('--activation', default='dsp', choices=['dsp', 'net'])
    ap.add_argument('--min-bpm', type=float, default=50.0, help='tempo range: the song defaults of choreoseg beats')
    ap.add_argument('--max-bpm', type=float, default=250.0)
    ap.add_argument('--header', help='write the all-folds weights as the C++ defaults here')
    a = ap.parse_args()
    if not os.path.exists(os.path.join(a.synthetic, 'index.json')):
        subprocess.run([a.gen, 'music-corpus', '--out', a.synthetic], check=True, stdout=subprocess.DEVNULL)
    clips = [c for c in cv_corpus(a.data, a.synthetic) if not c.get('beatless')]
    names, rows = dump(a.dump_bin, clips, a.out, a.activation, (a.min_bpm, a.max_bpm))
    items = build(clips, names, rows)
    out = os.path.join(a.out, a.activation)
    os.makedirs(out, exist_ok=True)
    folds = list(range(FOLDS))

    def write_fold(k, l2, w):
        write_model(os.path.join(out, f'fold{k}.txt'), MAGIC, names, w, f'gtzan349+gen-{a.activation}-without-fold{k}',
                    [f'fitted without fold {k} (L2 {l2}); fit_tempo_level.py at {git_head()}'])

    oof, chosen_l2 = cross_fit(items, FOLDS, L2_GRID, balanced_acc1, write_fold)
    l2_all, _ = select_l2(items, folds, L2_GRID, balanced_acc1)
    w_all = fit(items, l2_all)
    infold = [choose(it, w_all) for it in items]
    base = [0 if len(it['bpm']) else -1 for it in items]  # the comb peak under the prior
    oracle = [it['y'] for it in items]
    A, B, C, O = (per_genre(items, p) for p in (oof, infold, base, oracle))
    print(f'\n### Tempo-level choice, Acc1 of the chosen candidate ({a.activation} activation)\n')
    print('| group | n | out of fold | in fold | comb peak under the prior | best candidate (ceiling) |')
    print('|---|---:|---|---|---|---|')
    bal = lambda R: np.mean([np.mean(R[g]) for g in GENRES if g in R])
    print(f'| **balanced** | {sum(len(A[g]) for g in GENRES if g in A)} | **{bal(A):.3f}** | {bal(B):.3f} | '
          f'{bal(C):.3f} | {bal(O):.3f} |')
    for g in GENRES + ['synthetic']:
        if g in A:
            print(f'| {g} | {len(A[g])} | {np.mean(A[g]):.3f} | {np.mean(B[g]):.3f} | {np.mean(C[g]):.3f} | '
                  f'{np.mean(O[g]):.3f} |')
    print('\nL2 per outer fold: ' + ', '.join(f'fold {k}: {chosen_l2[k]}' for k in folds) + f'; all folds: {l2_all}')
    print('\n| feature | weight (all folds, raw units) |\n|---|---|')
    for n, v in zip(names, w_all):
        print(f'| {n} | {v:+.4f} |')
    name = f'gtzan349+gen-{a.activation}-l2{l2_all}'
    write_model(os.path.join(out, 'all.txt'), MAGIC, names, w_all, name,
                [f'fitted on all folds (L2 {l2_all}); fit_tempo_level.py at {git_head()}'])
    if a.header:
        per = ', '.join(f'{g} {np.mean(A[g]):.2f}' for g in GENRES if g in A)
        with open(a.header + '.tmp', 'w') as f:
            f.write(f'''// SPDX-License-Identifier: GPL-3.0-or-later
// Written by tools/train/fit_tempo_level.py --header; do not edit by hand.
// The shipped weights of the tempo-level decision (tempo_level_model.h), {a.activation} activation.
// Data: gtzan_dev (338) + gtzan_beats/audio16k (11) + the generated corpus (seed 1), every clip
// weighted by 1 / clips of its genre; candidates in {a.min_bpm:g}-{a.max_bpm:g} BPM; code at {git_head()}.
// L2 {l2_all}, chosen by leave-one-fold-out over the five genre-stratified folds
// (docs/beat-accuracy.md).
// Acc1 of the choice, genre-balanced: out of fold {bal(A):.3f}, in fold {bal(B):.3f}, ceiling {bal(O):.3f}.
// Out of fold per genre: {per[:60]}
// {per[60:]}.
#pragma once

#include "tempo_candidates.h"

namespace choreoseg::audio::defaults {{

inline constexpr const char* kTempoLevelModelName = "{name}";
// {', '.join(names)}
inline constexpr TempoFeatures kTempoLevelWeights{{{', '.join(f'{v:.9g}' for v in w_all)}}};

}}  // namespace choreoseg::audio::defaults
''')
        os.replace(a.header + '.tmp', a.header)


if __name__ == '__main__':
    main()
