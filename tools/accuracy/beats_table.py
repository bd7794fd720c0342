#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Beat-tracking accuracy of `choreoseg beats` beside `--tracker aubio`, per corpus.

Metrics follow mir_eval (0.7): beat F-measure (+-70 ms), CMLt, AMLt, downbeat F-measure,
all after mir_eval's default trimming (beats before 5 s ignored), and tempo Acc1 (+-4%)
and Acc2 (octave errors x2, x1/2, x3, x1/3 allowed).

Usage: /usr/bin/python3 tools/accuracy/beats_table.py [--bin build/choreoseg]
       [--data DIR (default: ../shared/data beside the checkout)] [--synthetic DIR] [--trackers choreoseg,aubio] [--per-file]
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
import mir_eval


def read_beats(path):
    """Beat file 'time [position]' -> (beats, downbeats or None)."""
    times, pos = [], []
    with open(path) as f:
        for line in f:
            line = line.split('#')[0].strip()
            if not line:
                continue
            parts = line.replace(',', ' ').split()
            times.append(float(parts[0]))
            pos.append(float(parts[1]) if len(parts) > 1 else None)
    beats = np.array(times)
    if any(p is None for p in pos):
        return beats, None
    return beats, np.array([t for t, p in zip(times, pos) if int(p) == 1])


def read_first_number(path):
    with open(path) as f:
        for line in f:
            line = line.split('#')[0].strip()
            if line:
                return float(line.split()[0])
    return None


def corpus_gtzan(data):
    out = []
    for wav in sorted(glob.glob(os.path.join(data, 'gtzan_beats/audio16k/*.wav'))):
        base = wav[:-4]
        beats, downs = read_beats(base + '.beats')
        out.append(dict(name=os.path.basename(base), audio=wav, beats=beats, downbeats=downs,
                        bpm=read_first_number(base + '.bpm')))
    return out


def corpus_misc(data):
    out = []
    m = os.path.join(data, 'madmom_sample')
    if os.path.exists(m):
        beats, downs = read_beats(os.path.join(m, 'sample.beats'))
        out.append(dict(name='madmom sample (2.8 s, no trimming)', audio=os.path.join(m, 'sample.wav'),
                        beats=beats, downbeats=downs, bpm=read_first_number(os.path.join(m, 'sample.tempo')),
                        trim=False))
    b = os.path.join(data, 'beatnet_808/808kick120bpm.mp3')
    if os.path.exists(b):
        # SOURCES.md: kicks every 0.500 s from about 0.05 s; no downbeat annotation.
        out.append(dict(name='beatnet 808 kick', audio=b, beats=0.05 + 0.5 * np.arange(20),
                        downbeats=None, bpm=120.0))
    return out


def corpus_dance(data):
    bpm = {'DANCE_C_2': 126.3, 'DANCE_R_2': 88.0, 'DANCE_W_1': 87.6}  # SOURCES.md, annotation BPM
    out = []
    for d, t in bpm.items():
        p = os.path.join(data, 'dance_with_melody', d, 'audio.mp3')
        if os.path.exists(p):
            out.append(dict(name=d, audio=p, beats=None, downbeats=None, bpm=t))
    return out


def corpus_synthetic(root):
    """Pieces written by `choreoseg-gen music-corpus`: NAME.wav beside NAME.json (truth)."""
    out = []
    for js in sorted(glob.glob(os.path.join(root, '*.json'))):
        if os.path.basename(js) == 'index.json':
            continue
        with open(js) as f:
            t = json.load(f)
        wav = js[:-5] + '.wav'
        if not os.path.exists(wav):
            continue
        item = dict(name=os.path.basename(js[:-5]), audio=wav, bpm=t['tempo']['bpm'] if t.get('tempo') else None)
        if t.get('has_beats', True):
            item.update(beats=np.array(t['beats']), downbeats=np.array(t['downbeats']))
            if t.get('phrase_accent'):
                item['eight_counts'] = np.array(t['eight_counts'])
            # A tempo curve that changes has no single tempo to score.
            curve = t.get('tempo_curve') or {}
            if curve.get('kind', 'constant') != 'constant':
                item['bpm'] = None
        else:
            item.update(beats=None, downbeats=None, beatless=True)
        out.append(item)
    return out


def run_aubiotrack(audio):
    """aubio's own CLI at the file's native rate: beats only; tempo from the median interval."""
    r = subprocess.run(['aubiotrack', '-i', audio], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        sys.stderr.write(f'{audio}: aubiotrack exit {r.returncode}: {r.stderr}')
        return None
    beats = [float(x) for x in r.stdout.split()]
    bpm = 60.0 / float(np.median(np.diff(beats))) if len(beats) > 2 else None
    return dict(beats=beats, downbeats=[], eight_counts=[], tempo=dict(bpm=bpm) if bpm else None)


def run_tracker(binary, audio, tracker):
    if tracker == 'aubiotrack':
        return run_aubiotrack(audio)
    with tempfile.NamedTemporaryFile(suffix='.json') as tmp:
        r = subprocess.run([binary, 'beats', audio, '--tracker', tracker, '-o', tmp.name],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if r.returncode != 0:
            sys.stderr.write(f'{audio}: exit {r.returncode}: {r.stderr}')
            return None
        with open(tmp.name) as f:
            return json.load(f)


def tempo_acc(est, ref):
    if ref is None:
        return None, None
    if est is None:
        return 0.0, 0.0
    ok = lambda r: abs(est - r * ref) <= 0.04 * r * ref
    return float(ok(1)), float(any(ok(r) for r in (1, 2, 0.5, 3, 1 / 3)))


def score(item, pred):
    trim = item.get('trim', True)
    t = (lambda b: mir_eval.beat.trim_beats(b)) if trim else (lambda b: b)
    res = {}
    est = np.array(pred['beats']) if pred else np.array([])
    if item['beats'] is not None:
        ref = t(item['beats'])
        e = t(est)
        res['F'] = mir_eval.beat.f_measure(ref, e)
        _, cmlt, _, amlt = mir_eval.beat.continuity(ref, e) if len(e) > 1 and len(ref) > 1 else (0, 0, 0, 0)
        res['CMLt'], res['AMLt'] = cmlt, amlt
    if item.get('downbeats') is not None and len(item['downbeats']) and pred is not None and 'meter' in pred:
        res['DbF'] = mir_eval.beat.f_measure(t(item['downbeats']), t(np.array(pred['downbeats']) if pred else est))
    if item.get('eight_counts') is not None and len(item['eight_counts']) and pred:
        # 8-count phase right: most predicted 8-count starts fall on true ones (+-70 ms).
        res['8ph'] = float(mir_eval.beat.f_measure(t(item['eight_counts']), t(np.array(pred['eight_counts']))) >= 0.5)
    est_bpm = pred['tempo']['bpm'] if pred and pred.get('tempo') else None
    if item.get('beatless'):
        res['none'] = float(bool(pred) and not pred['beats'] and est_bpm is None)
    a1, a2 = tempo_acc(est_bpm, item['bpm'])
    if a1 is not None:
        res['Acc1'], res['Acc2'] = a1, a2
    res['bpm'] = est_bpm
    return res


COLS = ['F', 'CMLt', 'AMLt', 'DbF', '8ph', 'Acc1', 'Acc2', 'none']


def table(title, items, trackers, binary, per_file):
    print(f'\n### {title} ({len(items)} files)\n')
    print('| tracker | ' + ' | '.join(COLS) + ' |')
    print('|---|' + '---|' * len(COLS))
    rows = {}
    for tr in trackers:
        rows[tr] = [(it, score(it, run_tracker(binary, it['audio'], tr))) for it in items]
        means = []
        for c in COLS:
            v = [r[c] for _, r in rows[tr] if c in r]
            means.append(f'{np.mean(v):.3f}' if v else '–')
        print(f'| {tr} | ' + ' | '.join(means) + ' |')
    if per_file:
        print('\n| file | truth BPM | ' + ' | '.join(f'{tr} F / DbF / BPM' for tr in trackers) + ' |')
        print('|---|---|' + '---|' * len(trackers))
        for k, it in enumerate(items):
            cells = []
            for tr in trackers:
                r = rows[tr][k][1]
                f = lambda c: f'{r[c]:.2f}' if c in r else '–'
                cells.append(f"{f('F')} / {f('DbF')} / {format(r['bpm'], '.2f') if r['bpm'] else 'null'}")
            print(f"| {it['name']} | {it['bpm']} | " + ' | '.join(cells) + ' |')


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--bin', default='build/choreoseg')
    ap.add_argument('--data', default=os.environ.get('CHOREOSEG_SHARED_DATA', os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'shared', 'data')))
    ap.add_argument('--synthetic', help='directory written by choreoseg-gen music-corpus')
    ap.add_argument('--trackers', default='choreoseg,aubio')
    ap.add_argument('--corpora', default='gtzan,misc,dance,synthetic')
    ap.add_argument('--per-file', action='store_true')
    a = ap.parse_args()
    trackers = a.trackers.split(',')
    want = a.corpora.split(',')
    if 'gtzan' in want:
        table('GTZAN, 11 shared clips (16 kHz)', corpus_gtzan(a.data), trackers, a.bin, a.per_file)
    if 'misc' in want:
        table('madmom sample and BeatNet 808 loop', corpus_misc(a.data), trackers, a.bin, a.per_file)
    if 'dance' in want:
        table('Dance with Melody (tempo only)', corpus_dance(a.data), trackers, a.bin, a.per_file)
    if 'synthetic' in want and a.synthetic:
        table('Synthetic (choreoseg-gen music-corpus)', corpus_synthetic(a.synthetic), trackers, a.bin, a.per_file)


if __name__ == '__main__':
    main()
