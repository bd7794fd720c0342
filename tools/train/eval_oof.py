#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Out-of-fold accuracy of `choreoseg beats --tracker net` (each clip decoded with the
weights of the fold model that never saw it) beside the DSP tracker, on the GTZAN clips.

  /usr/bin/python3 tools/train/eval_oof.py --models build/beatnet/fold{k}.bin \
      [--in-fold data/models/beat_tcn_v1.bin] [--dsp] [--per-clip FILE.tsv]

Metrics as tools/accuracy/beats_table.py (mir_eval 0.7): beat F (+-70 ms), downbeat F, both
after mir_eval's trimming (beats before 5 s ignored); tempo Acc1 (+-4 %) and Acc2 (x2, x1/2,
x3, x1/3 allowed); "no beat" = share of clips given no beats. Classical clips that hold the
first 15.05 s are scored against annotations inside their audio only. Genre-balanced =
mean over the genres of the per-genre mean.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
import mir_eval

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dataset  # noqa: E402

COLS = ['F', 'DbF', 'Acc1', 'Acc2', 'nobeat']


def run(binary, audio, extra):
    with tempfile.NamedTemporaryFile(suffix='.json') as tmp:
        r = subprocess.run(['nice', '-n', '10', binary, 'beats', audio, '-o', tmp.name] + extra,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if r.returncode != 0:
            sys.exit(f'{audio}: exit {r.returncode}: {r.stderr}')
        with open(tmp.name) as f:
            return json.load(f)


def score(clip, pred):
    t = mir_eval.beat.trim_beats
    ref = clip['beats'][clip['beats'] < clip['end_s']]
    est = np.array(pred['beats'])
    res = dict(F=mir_eval.beat.f_measure(t(ref), t(est)), nobeat=float(len(est) == 0))
    if clip['downbeats'] is not None:
        rd = clip['downbeats'][clip['downbeats'] < clip['end_s']]
        res['DbF'] = mir_eval.beat.f_measure(t(rd), t(np.array(pred['downbeats'])))
    bpm = pred['tempo']['bpm'] if pred.get('tempo') else None
    ok = lambda r: bpm is not None and abs(bpm - r * clip['bpm']) <= 0.04 * r * clip['bpm']
    res['Acc1'], res['Acc2'] = float(ok(1)), float(any(ok(r) for r in (1, 2, 0.5, 3, 1 / 3)))
    res['bpm'] = bpm
    return res


def summary(rows):
    genres = sorted({r['genre'] for r in rows})
    per = {g: {c: np.mean([r[c] for r in rows if r['genre'] == g and c in r]) for c in COLS} for g in genres}
    bal = {c: np.mean([per[g][c] for g in genres]) for c in COLS}
    pooled = {c: np.mean([r[c] for r in rows if c in r]) for c in COLS}
    return per, bal, pooled


def print_table(name_rows):
    print('| tracker | ' + ' | '.join(f'{c} bal.' for c in COLS) + ' | ' + ' | '.join(f'{c} pooled' for c in COLS[:2]) + ' |')
    print('|---|' + '---|' * (len(COLS) + 2))
    sums = {}
    for name, rows in name_rows:
        per, bal, pooled = summary(rows)
        sums[name] = per
        print(f'| {name} | ' + ' | '.join(f'{bal[c]:.3f}' for c in COLS) + ' | ' +
              ' | '.join(f'{pooled[c]:.3f}' for c in COLS[:2]) + ' |')
    genres = sorted(next(iter(sums.values())).keys())
    print('\n| genre (clips) | ' + ' | '.join(f'{n} F / DbF / Acc1 / Acc2' for n, _ in name_rows) + ' |')
    print('|---|' + '---|' * len(name_rows))
    count = {g: sum(1 for r in name_rows[0][1] if r['genre'] == g) for g in genres}
    for g in genres:
        cells = [' / '.join(f'{sums[n][g][c]:.2f}' for c in COLS[:4]) for n, _ in name_rows]
        print(f'| {g} ({count[g]}) | ' + ' | '.join(cells) + ' |')


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap.add_argument('--bin', default=os.path.join(root, 'build', 'choreoseg'))
    ap.add_argument('--data', default=os.path.join(root, '..', 'shared', 'data'))
    ap.add_argument('--models', default='build/beatnet/fold{k}.bin', help='pattern with {k}, e.g. build/beatnet/fold{k}.bin')
    ap.add_argument('--in-fold', help='final model trained on all folds: scored on the same clips')
    ap.add_argument('--dsp', action='store_true', help='also score --tracker choreoseg')
    ap.add_argument('--per-clip', help='write per-clip results (TSV) here')
    ap.add_argument('--folds', default='0,1,2,3,4', help='score only the clips of these folds')
    ap.add_argument('--per-fold-genre', type=int,
                    help='score only the first N clips (ids ascending) of each genre in each fold')
    ap.add_argument('--no-net', action='store_true', help='skip the out-of-fold net run')
    ap.add_argument('--summarize', nargs='+', metavar='TSV',
                    help='only print the tables of earlier --per-clip files (merged)')
    args = ap.parse_args()
    if args.summarize:
        return print_table(read_tsv(args.summarize))
    folds = {int(k) for k in args.folds.split(',')}
    clips = [c for c in dataset.gtzan_clips(args.data) if c['fold'] in folds]
    if args.per_fold_genre:
        rank = {}
        keep = []
        for c in clips:  # sorted by id, so ranks follow the ids
            k = (c['genre'], c['fold'])
            rank[k] = rank.get(k, 0) + 1
            if rank[k] <= args.per_fold_genre:
                keep.append(c)
        clips = keep
    runs = [] if args.no_net else [
        ('net (out of fold)', lambda c: ['--tracker', 'net', '--beat-model', args.models.format(k=c['fold'])])]
    if args.in_fold:
        runs.append(('net (in fold)', lambda c: ['--tracker', 'net', '--beat-model', args.in_fold]))
    if args.dsp:
        runs.append(('dsp (choreoseg)', lambda c: ['--tracker', 'choreoseg']))
    results = []
    out = open(args.per_clip, 'w') if args.per_clip else None
    if out:
        out.write('tracker\tid\tgenre\tfold\tF\tDbF\tAcc1\tAcc2\tnobeat\tbpm\tref_bpm\n')
    for name, extra in runs:
        rows = []
        for c in clips:
            r = score(c, run(args.bin, c['audio'], extra(c)))
            r.update(id=c['id'], genre=c['genre'], fold=c['fold'], ref_bpm=c['bpm'])
            rows.append(r)
            if out:
                out.write(f"{name}\t{r['id']}\t{r['genre']}\t{r['fold']}\t{r['F']:.4f}\t"
                          f"{r.get('DbF', float('nan')):.4f}\t{r['Acc1']:.0f}\t{r['Acc2']:.0f}\t"
                          f"{r['nobeat']:.0f}\t{r['bpm']}\t{r['ref_bpm']}\n")
                out.flush()
        results.append((name, rows))
    print_table(results)


def read_tsv(paths):
    """Per-clip rows of earlier runs, grouped by tracker in first-seen order."""
    by = {}
    for p in paths:
        with open(p) as f:
            head = f.readline().rstrip('\n').split('\t')
            for line in f:
                r = dict(zip(head, line.rstrip('\n').split('\t')))
                row = dict(genre=r['genre'], id=r['id'])
                for c in COLS:
                    if r[c] != 'nan':
                        row[c] = float(r[c])
                by.setdefault(r['tracker'], []).append(row)
    return list(by.items())

if __name__ == '__main__':
    main()
