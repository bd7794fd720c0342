#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Fit the learned bar-phase choice of `choreoseg beats` (audio/src/bar_phase_model.h).

For every development clip (gtzan_dev, gtzan_beats/audio16k and the generated corpus, the clips
and folds of tools/accuracy/beats_table.py --cv) `choreoseg-bar-candidates` writes the default
tracker's beats and the bar readings the bar decision weighs (meter 4 at its four phases, meter 3
at its three) with the cues the C++ measures. The reading whose downbeats score the best
downbeat F against the annotation (at least 0.5) is the right one; a clip with none (its beats
are wrong, or no reading fits) is not learned from but is scored.

The model is a conditional logit: p(reading) = softmax over the clip's readings of w . x, fitted
by L2-regularised maximum likelihood with every clip weighted by 1 / (clips of its genre), the
fit of fit_tempo_level.py. The L2 strength is chosen by leave-one-fold-out over the folds the fit
sees (nested inside the outer five folds), maximising the genre-balanced downbeat F of the choice.
The beats do not depend on the bar choice, so the downbeat F of a choice is computed here from the
dumped beats, exactly as beats_table.py scores `beats` output (mir_eval, trimmed).

Writes OUT/FEATURES/fold{k}.txt (fitted without fold k: what `beats_table.py --cv --per-fold
'bar-model=...'` runs on fold k) and OUT/FEATURES/all.txt (all folds), FEATURES being dsp (the
onset cues) or net (also the beat network's downbeat cue, each clip's cue from the network fitted
without its fold); --shipped PATH also writes the all-folds weights there (data/models/).

Usage: /usr/bin/python3 tools/train/fit_bar_phase.py [--dump-bin build/choreoseg-bar-candidates]
       [--data DIR] [--out build/bar_phase] [--net 'build/beatnet/fold{fold}.bin']
       [--shipped data/models/bar_phase_v1.txt]
"""
import argparse
import hashlib
import json
import os
import subprocess
import sys

import mir_eval
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, '..', '..'))
sys.path.insert(0, os.path.join(HERE, '..', 'accuracy'))
from beats_table import GENRES, cv_corpus  # noqa: E402
from conditional_logit import cross_fit, fit, choose, git_head, select_l2, write_model  # noqa: E402

FOLDS = 5
MAGIC = 'choreoseg-bar-phase 1'  # the first line audio/src/bar_phase_model.cpp expects
RIGHT_F = 0.5  # a reading whose downbeats score less explains nothing: no label
L2_GRID = [0.001, 0.003, 0.01, 0.03, 0.1, 0.3, 1.0, 3.0]  # per unit of total clip weight


def dump(dump_bin, clips, cache, net_pattern):
    """The dump's clips by id, cached per dump binary, clip list and network pattern."""
    h = hashlib.sha1()
    with open(dump_bin, 'rb') as f:
        h.update(f.read())
    lines = []
    for c in clips:
        line = f"{c['name']}\t{c['audio']}"
        if net_pattern:
            model = net_pattern.replace('{fold}', str(c['fold']))
            with open(model, 'rb') as f:
                h.update(f.read())
            line += f'\t{model}'
        lines.append(line + '\n')
    listing = ''.join(lines)
    h.update(listing.encode())
    kind = 'net' if net_pattern else 'dsp'
    path = os.path.join(cache, f'bar-candidates-{kind}-{h.hexdigest()[:12]}.jsonl')
    if not os.path.exists(path):
        os.makedirs(cache, exist_ok=True)
        lst = path + '.list'
        with open(lst, 'w') as f:
            f.write(listing)
        subprocess.run([dump_bin, lst, path] + (['--net'] if net_pattern else []), check=True)
    out = {}
    with open(path) as f:
        for line in f:
            j = json.loads(line)
            out[j['id']] = j
    return out


def downbeat_f(ref, beats, meter, first):
    t = mir_eval.beat.trim_beats
    return mir_eval.beat.f_measure(t(ref), t(np.asarray(beats)[first::meter]))


def build(clips, dumped):
    """Per scored clip: candidate features, each candidate's downbeat F, the right one (or -1),
    the rule's pick."""
    items = []
    for c in clips:
        d = dumped.get(c['name'])
        if d is None or c.get('downbeats') is None or len(c['downbeats']) < 2:
            continue
        cands = d['candidates']
        if not cands:
            # No beats heard: every choice scores 0 (beats_table scores it so too).
            items.append(dict(clip=c, X=np.zeros((0, len(d['names']))), F=np.zeros(0), y=-1, rule=-1))
            continue
        X = np.array([x[2:] for x in cands], dtype=float)
        F = np.array([downbeat_f(c['downbeats'], d['beats'], int(x[0]), int(x[1])) for x in cands])
        y = int(np.argmax(F)) if F.max() >= RIGHT_F else -1
        rule = next((i for i, x in enumerate(cands) if int(x[0]) == d['meter'] and int(x[1]) == d['first_downbeat']), -1)
        items.append(dict(clip=c, X=X, F=F, y=y, rule=rule, names=d['names']))
    return items


def picked_f(it, k):
    return float(it['F'][k]) if k >= 0 else 0.0


def per_genre(items, picks):
    rows = {}
    for it, k in zip(items, picks):
        g = it['clip']['genre'] if it['clip'].get('real') else 'synthetic'
        rows.setdefault(g, []).append(picked_f(it, k))
    return rows


def balanced(rows):
    return float(np.mean([np.mean(rows[g]) for g in GENRES if g in rows]))


def balanced_downbeat_f(items, picks):
    return balanced(per_genre(items, picks))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--dump-bin', default=os.path.join(ROOT, 'build', 'choreoseg-bar-candidates'))
    ap.add_argument('--gen', default=os.path.join(ROOT, 'build', 'choreoseg-gen'))
    ap.add_argument('--data', default=os.environ.get('CHOREOSEG_SHARED_DATA', os.path.join(ROOT, '..', 'shared', 'data')))
    ap.add_argument('--synthetic', default=os.path.join(ROOT, 'build', 'beats_cache', 'synthetic'))
    ap.add_argument('--out', default=os.path.join(ROOT, 'build', 'bar_phase'))
    ap.add_argument('--net', default='', help="beat-network weights per fold, e.g. 'build/beatnet/fold{fold}.bin': "
                    'also fit the learned downbeat cue')
    ap.add_argument('--shipped', help='also write the all-folds weights here')
    a = ap.parse_args()
    if not os.path.exists(os.path.join(a.synthetic, 'index.json')):
        subprocess.run([a.gen, 'music-corpus', '--out', a.synthetic], check=True, stdout=subprocess.DEVNULL)
    clips = [c for c in cv_corpus(a.data, a.synthetic) if not c.get('beatless')]
    items = build(clips, dump(a.dump_bin, clips, a.out, a.net))
    names = next(it['names'] for it in items if 'names' in it)
    kind = 'net' if a.net else 'dsp'
    out = os.path.join(a.out, kind)
    os.makedirs(out, exist_ok=True)
    folds = list(range(FOLDS))

    def write_fold(k, l2, w):
        write_model(os.path.join(out, f'fold{k}.txt'), MAGIC, names, w, f'gtzan349+gen-{kind}-without-fold{k}',
                    [f'fitted without fold {k} (L2 {l2}); fit_bar_phase.py at {git_head()}'])

    oof, chosen_l2 = cross_fit(items, FOLDS, L2_GRID, balanced_downbeat_f, write_fold)
    l2_all, _ = select_l2(items, folds, L2_GRID, balanced_downbeat_f)
    w_all = fit(items, l2_all)
    infold = [choose(it, w_all) for it in items]
    rule = [it['rule'] for it in items]
    oracle = [int(np.argmax(it['F'])) if len(it['F']) else -1 for it in items]
    A, B, C, O = (per_genre(items, p) for p in (oof, infold, rule, oracle))
    print(f'\n### Bar-phase choice, downbeat F ({kind} cues)\n')
    rule_name = 'hand rule with the net cue at weight 1' if a.net else 'hand rule'
    print(f'| group | n | learned, out of fold | learned, in fold | {rule_name} | best reading (ceiling) |')
    print('|---|---:|---|---|---|---|')
    n_real = sum(len(A[g]) for g in GENRES if g in A)
    print(f'| **balanced** | {n_real} | **{balanced(A):.3f}** | {balanced(B):.3f} | {balanced(C):.3f} | {balanced(O):.3f} |')
    pool = lambda R: np.mean([v for g in GENRES if g in R for v in R[g]])
    print(f'| pooled | {n_real} | {pool(A):.3f} | {pool(B):.3f} | {pool(C):.3f} | {pool(O):.3f} |')
    for g in GENRES + ['synthetic']:
        if g in A:
            print(f'| {g} | {len(A[g])} | {np.mean(A[g]):.3f} | {np.mean(B[g]):.3f} | {np.mean(C[g]):.3f} | '
                  f'{np.mean(O[g]):.3f} |')
    print('\nL2 per outer fold: ' + ', '.join(f'fold {k}: {chosen_l2[k]}' for k in folds) + f'; all folds: {l2_all}')
    print('\n| feature | weight (all folds) |\n|---|---|')
    for n, v in zip(names, w_all):
        print(f'| {n} | {v:+.4f} |')
    note = [f'fitted on all folds (L2 {l2_all}); fit_bar_phase.py at {git_head()}',
            'data: gtzan_dev (338) + gtzan_beats/audio16k (11) + the generated corpus (seed 1), '
            '1 / clips of its genre each',
            f'downbeat F of the choice, genre-balanced: out of fold {balanced(A):.3f}, in fold {balanced(B):.3f}, '
            f'hand rule {balanced(C):.3f}']
    name = f'gtzan349+gen-{kind}-l2{l2_all}'
    write_model(os.path.join(out, 'all.txt'), MAGIC, names, w_all, name, note)
    if a.shipped:
        write_model(a.shipped, MAGIC, names, w_all, name, note)


if __name__ == '__main__':
    main()
