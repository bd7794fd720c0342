#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Beat-tracking accuracy of `choreoseg beats` beside `--tracker aubio`, per corpus.

Metrics follow mir_eval (0.7): beat F-measure (+-70 ms), CMLt, AMLt, downbeat F-measure,
all after mir_eval's default trimming (beats before 5 s ignored), and tempo Acc1 (+-4%)
and Acc2 (octave errors x2, x1/2, x3, x1/3 allowed).

Usage: /usr/bin/python3 tools/accuracy/beats_table.py [--bin build/choreoseg]
       [--data DIR (default: ../shared/data beside the checkout)] [--synthetic DIR] [--trackers choreoseg,aubio] [--per-file]

Cross-validation over the development clips (gtzan_dev, gtzan_beats/audio16k and the
generated corpus), with the fold rule of docs/beat-accuracy.md:
       /usr/bin/python3 tools/accuracy/beats_table.py --cv 5 [--grid SPEC] [--gate-grid LIST]
       [--diagnose] [--bpm-obey] [--jobs 2]
--grid 'tempo-prior-center-bpm=110,130;tempo-prior-width-octaves=0.6,0.9' runs every
combination (each a `choreoseg beats` option); --gate-grid 0.02,0.05,0.12 applies the no-beat
gate (--min-periodicity) to runs made with the gate open, from the periodicity each run
reports, which is exactly what the tracker would do. Tracker outputs are cached per binary,
setting and clip under build/beats_cache, so a second selection costs no tracker run.
"""
import argparse
import concurrent.futures
import csv
import glob
import hashlib
import itertools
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


POP909_SONGS = 40  # the first 40 qualifying songs by id: about 3 CPU-minutes to render once


def corpus_pop909(data, cache):
    """POP909 piano arrangements rendered with fluidsynth (soundtrack_table.py's selection of
    constant-tempo 4/4 songs, the first POP909_SONGS by id); never used to choose a default."""
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from soundtrack_table import pop909_songs, render_pop909
    root = os.path.join(data, 'pop909')
    if not os.path.isdir(root):
        return []
    return [dict(name='pop909 ' + sid, audio=render_pop909(root, sid, cache), beats=beats, downbeats=down,
                 bpm=round(bpm, 2))
            for sid, bpm, beats, down in pop909_songs(root)[:POP909_SONGS]]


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
    ap.add_argument('--corpora', default='gtzan,misc,dance,synthetic',
                    help='comma-separated; also pop909 (rendered POP909 songs, held out: never tuned on)')
    ap.add_argument('--cache', default=os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'build',
                                                    'soundtrack_cache'), help='where pop909 renders are kept')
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
    if 'pop909' in want:
        table(f'POP909 rendered with fluidsynth (first {POP909_SONGS} constant-tempo 4/4 songs; held out)',
              corpus_pop909(a.data, a.cache), trackers, a.bin, a.per_file)
    if 'synthetic' in want and a.synthetic:
        table('Synthetic (choreoseg-gen music-corpus)', corpus_synthetic(a.synthetic), trackers, a.bin, a.per_file)


# ---------------------------------------------------------------------------------------------
# --cv: out-of-fold accuracy over the development clips, with nested selection of settings.

GENRES = ['blues', 'classical', 'country', 'disco', 'hiphop', 'jazz', 'metal', 'pop', 'reggae', 'rock']
METRICS = ['F', 'DbF', 'Acc1', 'Acc2', 'nobeat', 'check']


def cv_corpus(data, synthetic):
    """Every development clip with its genre and fold (the fold rule in docs/beat-accuracy.md)."""
    ann = os.path.join(data, 'gtzan_beats', 'annotations')
    clips = []
    dev = os.path.join(data, 'gtzan_dev')
    with open(os.path.join(dev, 'manifest.csv')) as f:
        for row in csv.DictReader(f):
            limit = float(row['duration_s']) if row['source_kind'].endswith('first15s') else None
            clips.append(dict(name=row['id'], genre=row['genre'], audio=os.path.join(dev, row['audio']),
                              limit=limit))
    for wav in sorted(glob.glob(os.path.join(data, 'gtzan_beats/audio16k/*.wav'))):
        name = os.path.basename(wav)[:-4]
        clips.append(dict(name=name, genre=name.split('.')[0], audio=wav, limit=None))
    for c in clips:
        g, i = c['name'].split('.')
        beats, downs = read_beats(os.path.join(ann, 'beats', f'gtzan_{g}_{i}.beats'))
        if c['limit'] is not None:  # a copy holding only the first seconds: score inside it
            if downs is not None:
                downs = downs[downs < c['limit']]
            beats = beats[beats < c['limit']]
        c.update(beats=beats, downbeats=downs, bpm=read_first_number(os.path.join(ann, 'tempo', f'gtzan_{g}_{i}.bpm')),
                 real=True)
    by_genre = {}
    for c in clips:
        by_genre.setdefault(c['genre'], []).append(c)
    for g, cs in by_genre.items():
        for k, c in enumerate(sorted(cs, key=lambda c: c['name'])):
            c['fold'] = k % 5
    if synthetic:
        with open(os.path.join(synthetic, 'index.json')) as f:
            order = [p['name'] for p in json.load(f)['pieces']]
        syn = {it['name']: it for it in corpus_synthetic(synthetic)}
        for k, name in enumerate(order):
            it = syn[name]
            it.update(genre='synthetic', fold=k % 5, real=False, limit=None)
            clips.append(it)
    return clips


def binary_hash(binary):
    h = hashlib.sha1()
    with open(binary, 'rb') as f:
        for block in iter(lambda: f.read(1 << 20), b''):
            h.update(block)
    return h.hexdigest()[:12]


def setting_key(flags):
    return ','.join(f'{k}={v}' for k, v in sorted(flags.items())) or 'defaults'


def file_hash(path):
    with open(path, 'rb') as f:
        return hashlib.sha1(f.read()).hexdigest()[:12]


def run_cached(binary, cache, clip, flags, extra=()):
    """One `choreoseg beats` run (JSON, or {'exit': code, 'stderr': ...} on failure), cached."""
    # A per-clip --bpm is "the annotated tempo": one cache folder for all clips.
    key = setting_key(flags) + ('--bpm=annotated' if '--bpm' in extra else ''.join(extra))
    for model in ('tempo-model', 'bar-model', 'beat-model'):  # the weights file's content, not only its name
        if model in flags:
            key += f' {model}-sha1=' + file_hash(flags[model])
    d = os.path.join(cache, hashlib.sha1(key.encode()).hexdigest()[:16])
    path = os.path.join(d, clip['name'] + '.json')
    if os.path.exists(path):
        with open(path) as f:
            return json.load(f)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, 'SETTING'), 'w') as f:
        f.write(key + '\n')
    args = [binary, 'beats', clip['audio']]  # run the script itself under nice
    for k, v in sorted(flags.items()):
        args += [f'--{k}', str(v)]
    if clip.get('bpm') and '--bpm' not in extra:
        args += ['--check-bpm', f"{clip['bpm']:.4f}"]
    args += list(extra)
    with tempfile.NamedTemporaryFile(suffix='.json') as tmp:
        r = subprocess.run(args + ['-o', tmp.name], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if r.returncode in (0, 3):
            with open(tmp.name) as f:
                out = json.load(f)
        else:
            out = {}
        out['exit'] = r.returncode
        out['stderr'] = r.stderr
    with open(path + '.tmp', 'w') as f:
        json.dump(out, f)
    os.replace(path + '.tmp', path)
    return out


# The no-beat gate: option -> (evidence field, value that never rejects). A run made with the
# gate open reports the evidence; applying a threshold to it afterwards is what the tracker does.
GATE = {'min-onset-flux': ('onset_flux', 0), 'min-flux-peakiness': ('flux_peakiness', 0),
        'min-periodicity': ('periodicity', -1)}


def apply_gate(pred, gate):
    """The tracker's no-beat gate (dict option -> threshold) applied to a run made with it open."""
    if not gate or not pred or not pred.get('beats'):
        return pred
    ev = pred.get('evidence') or {}
    for opt, thr in gate.items():
        v = ev.get(GATE[opt][0])
        if v is not None and v < thr:
            return dict(pred, beats=[], downbeats=[], eight_counts=[], tempo=None, check_bpm=None)
    return pred


def tempo_relation(est, ref, tol=0.04):
    if not est:
        return 'no beat'
    for name, r in (('ok', 1.0), ('octave x2', 2.0), ('octave x1/2', 0.5), ('3:2', 1.5), ('2:3', 2 / 3),
                    ('4:3', 4 / 3), ('3:4', 0.75), ('x3', 3.0), ('x1/3', 1 / 3)):
        if abs(est / (r * ref) - 1) <= tol:
            return name
    return 'other tempo'


def cv_score(clip, pred):
    """Per-clip figures (mir_eval) and the failure kind."""
    t = mir_eval.beat.trim_beats
    res = {}
    beats = np.array(pred.get('beats') or []) if pred else np.array([])
    bpm = (pred.get('tempo') or {}).get('bpm') if pred else None
    if clip.get('beatless'):
        res['none'] = float(len(beats) == 0 and bpm is None)
        res['kind'] = 'ok' if res['none'] else 'beats in no-beat audio'
        return res
    ref = t(clip['beats'])
    e = t(beats)
    res['F'] = mir_eval.beat.f_measure(ref, e) if len(ref) else 0.0
    if clip.get('downbeats') is not None and len(clip['downbeats']):
        res['DbF'] = mir_eval.beat.f_measure(t(clip['downbeats']), t(np.array(pred.get('downbeats') or [])))
    if clip.get('bpm'):
        a1, a2 = tempo_acc(bpm, clip['bpm'])
        res['Acc1'], res['Acc2'] = a1, a2
        chk = pred.get('check_bpm') if pred else None
        if chk is not None:
            res['check'] = float(chk.get('relation') == 'same')
        elif not len(beats):
            res['check'] = 0.0
    if clip.get('real'):
        res['nobeat'] = float(len(beats) == 0)
    kind = tempo_relation(bpm, clip['bpm']) if clip.get('bpm') else ('no beat' if not len(beats) else 'ok')
    if kind == 'ok' and res['F'] < 0.5 and len(ref) > 2:
        off = 0.5 * (ref[1:] + ref[:-1])
        kind = 'off-beat' if mir_eval.beat.f_measure(off, e) >= 0.5 else 'drift'
    res['kind'] = kind
    return res


def aggregate(clips, scores):
    """{group: {metric: mean}} for every genre, 'balanced' (mean of the ten genre means),
    'pooled' (all real clips) and 'synthetic'."""
    out = {}
    groups = {}
    for c, s in zip(clips, scores):
        groups.setdefault(c['genre'], []).append(s)
    for g, ss in groups.items():
        out[g] = {m: float(np.mean([s[m] for s in ss if m in s])) for m in METRICS + ['none']
                  if any(m in s for s in ss)}
        out[g]['n'] = len(ss)
    out['balanced'] = {m: float(np.mean([out[g][m] for g in GENRES if g in out and m in out[g]]))
                       for m in METRICS if any(g in out and m in out[g] for g in GENRES)}
    real = [s for c, s in zip(clips, scores) if c.get('real')]
    out['pooled'] = {m: float(np.mean([s[m] for s in real if m in s])) for m in METRICS if any(m in s for s in real)}
    out['pooled']['n'] = len(real)
    out['balanced']['n'] = len(real)
    return out


def objective(clips, scores, metrics):
    """Selection criterion: genre-balanced mean of the chosen metrics over the real clips; a
    setting that gives beats to a beatless generated piece is never chosen."""
    if any(s.get('none') == 0.0 for c, s in zip(clips, scores) if c.get('beatless')):
        return -1.0
    a = aggregate(clips, scores)['balanced']
    return float(np.mean([a.get(m, 0.0) for m in metrics]))


def select(settings, score):
    """The best setting; a tie (a flat stretch of the grid) goes to the middle of the tied
    settings in grid order: the largest margin to both sides of a threshold."""
    vals = [score(s) for s in settings]
    best = max(vals)
    tied = [s for s, v in zip(settings, vals) if v >= best - 1e-9]
    return tied[(len(tied) - 1) // 2]


def parse_grid(spec):
    if not spec:
        return [{}]
    axes = []
    for part in spec.split(';'):
        k, vs = part.split('=')
        axes.append([(k.strip(), v.strip()) for v in vs.split(',')])
    return [dict(c) for c in itertools.product(*axes)]


def fmt_row(label, a, cols):
    return f'| {label} | ' + ' | '.join(f'{a[c]:.3f}' if c in a else '–' for c in cols) + f" | {a.get('n', '')} |"


def cv_main(argv):
    ap = argparse.ArgumentParser(prog='beats_table.py --cv', description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--cv', type=int, default=5, help='number of folds (the fold rule fixes 5)')
    ap.add_argument('--bin', default='build/choreoseg')
    ap.add_argument('--gen', default='build/choreoseg-gen', help='writes the generated corpus')
    ap.add_argument('--data', default=os.environ.get('CHOREOSEG_SHARED_DATA', os.path.join(
        os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'shared', 'data')))
    ap.add_argument('--synthetic', help='generated corpus directory (default: written under the cache)')
    ap.add_argument('--no-synthetic', action='store_true')
    ap.add_argument('--cache', default='build/beats_cache')
    ap.add_argument('--grid', default='', help="settings to select among, e.g. 'tempo-prior-center-bpm=110,130'")
    ap.add_argument('--gate-grid', default='', help="no-beat gate thresholds to select among, e.g. "
                    "'min-periodicity=-1,0;min-flux-peakiness=1.4,1.5' (the runs are made with the gate open)")
    ap.add_argument('--objective', default='F,DbF,Acc1', help='metrics whose genre-balanced mean is maximised')
    ap.add_argument('--genres', default='', help='only these genres (quick looks; not for reporting)')
    ap.add_argument('--diagnose', action='store_true', help='failure kinds per genre and per clip')
    ap.add_argument('--downbeat-diagnose', action='store_true', help='what the downbeat errors are, on the '
                    'clips whose beats are right (beat F > 0.8)')
    ap.add_argument('--bpm-obey', action='store_true', help='also run --bpm <annotated> with the shipped setting')
    ap.add_argument('--bpm-obey-only', action='store_true', help='only the --bpm measurement, with the first '
                    'setting of the grids (no cross-validation)')
    ap.add_argument('--check-levels', action='store_true', help='choose the --check-bpm level floor out of fold')
    ap.add_argument('--per-fold', default='', help="an option whose value depends on the clip's fold, "
                    "e.g. 'tempo-model=build/tempo_level/dsp/fold{fold}.txt' (a model fitted without that "
                    "fold): the out-of-fold figures run with it, the in-fold ones with the shipped default")
    ap.add_argument('--jobs', type=int, default=2)
    a = ap.parse_args(argv)
    if a.cv != 5:
        sys.exit('beats_table.py: the fold rule is five folds by genre (--cv 5)')
    cache = os.path.join(a.cache, binary_hash(a.bin))
    synthetic = None
    if not a.no_synthetic:
        synthetic = a.synthetic or os.path.join(a.cache, 'synthetic')
        if not os.path.exists(os.path.join(synthetic, 'index.json')):
            subprocess.run([a.gen, 'music-corpus', '--out', synthetic], check=True, stdout=subprocess.DEVNULL)
    clips = cv_corpus(a.data, synthetic)
    if a.genres:
        keep = set(a.genres.split(',')) | {'synthetic'}
        clips = [c for c in clips if c['genre'] in keep]
    runs = parse_grid(a.grid)
    gates = parse_grid(a.gate_grid)
    for g in gates[0]:
        for r in runs:
            r[g] = GATE[g][1]
    gates = [{k: float(v) for k, v in g.items()} for g in gates]
    if a.bpm_obey_only:
        flags = dict(runs[0])
        flags.update({k: float(v) for k, v in gates[0].items()})
        return bpm_obey(a, cache, clips, flags)
    # Every tracker run, in parallel (cached).
    preds, preds_oof = {}, {}
    per_fold = dict(p.split('=', 1) for p in a.per_fold.split(';')) if a.per_fold else {}

    def fold_flags(r, c):
        return dict(r, **{k: v.format(fold=c['fold']) for k, v in per_fold.items()})

    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        futs = {(ri, ci): pool.submit(run_cached, a.bin, cache, c, r) for ri, r in enumerate(runs)
                for ci, c in enumerate(clips)}
        futs_oof = {(ri, ci): pool.submit(run_cached, a.bin, cache, c, fold_flags(r, c))
                    for ri, r in enumerate(runs) for ci, c in enumerate(clips)} if per_fold else {}
        for (ri, ci), fu in futs.items():
            preds[ri, ci] = fu.result()
        for (ri, ci), fu in futs_oof.items():
            preds_oof[ri, ci] = fu.result()
    if not per_fold:
        preds_oof = preds
    settings = [(ri, gi) for ri in range(len(runs)) for gi in range(len(gates))]

    def label(s):
        ri, gi = s
        g = gates[gi]
        d = dict(runs[ri])
        d.update(g)
        return setting_key(d)

    scores = {s: [cv_score(c, apply_gate(preds[s[0], ci], gates[s[1]])) for ci, c in enumerate(clips)] for s in settings}
    scores_oof = scores if not per_fold else {
        s: [cv_score(c, apply_gate(preds_oof[s[0], ci], gates[s[1]])) for ci, c in enumerate(clips)]
        for s in settings}
    metrics = a.objective.split(',')
    folds = sorted({c['fold'] for c in clips})
    # Nested: each fold's setting is chosen on the other folds, then scored on the fold.
    chosen = {}
    for k in folds:
        idx = [i for i, c in enumerate(clips) if c['fold'] != k]
        chosen[k] = select(settings, lambda s: objective([clips[i] for i in idx], [scores_oof[s][i] for i in idx], metrics))
    shipped = select(settings, lambda s: objective(clips, scores[s], metrics))
    oof = [scores_oof[chosen[c['fold']]][i] for i, c in enumerate(clips)]
    infold = scores[shipped]
    A, B = aggregate(clips, oof), aggregate(clips, infold)
    cols = METRICS
    print(f'\n### Out of fold ({len(clips)} clips, 5 folds by genre; objective: balanced mean of {a.objective})\n')
    print('| group | ' + ' | '.join(cols) + ' | n |')
    print('|---|' + '---|' * (len(cols) + 1))
    for g in ['balanced', 'pooled'] + GENRES + ['synthetic']:
        if g in A:
            row = dict(A[g])
            if g == 'synthetic' and 'none' in row:
                row['nobeat'] = row['none']
            print(fmt_row(g, row, cols))
    print('\n(synthetic: the nobeat column is the share of beatless pieces given no beat)')
    print(f'\n### In fold (the shipped setting, chosen on all clips: {label(shipped)})\n')
    print('| group | ' + ' | '.join(cols) + ' | n |')
    print('|---|' + '---|' * (len(cols) + 1))
    for g in ['balanced', 'pooled'] + GENRES + ['synthetic']:
        if g in B:
            print(fmt_row(g, B[g], cols))
    print('\n### Setting chosen per fold\n')
    for k in folds:
        print(f'- fold {k}: {label(chosen[k])}')
    if len(settings) > 1:
        print('\n### Every setting on all clips (balanced)\n')
        print('| setting | objective | ' + ' | '.join(cols) + ' |')
        print('|---|---|' + '---|' * len(cols))
        for s in settings:
            b = aggregate(clips, scores[s])['balanced']
            print(f'| {label(s)} | {objective(clips, scores[s], metrics):.3f} | ' +
                  ' | '.join(f'{b[c]:.3f}' if c in b else '–' for c in cols) + ' |')
    if a.diagnose:
        kinds = ['ok', 'octave x2', 'octave x1/2', '3:2', '2:3', '4:3', '3:4', 'x3', 'x1/3', 'off-beat', 'drift',
                 'no beat', 'other tempo']
        print('\n### Failure kinds, out of fold (clips per kind)\n')
        print('| genre | ' + ' | '.join(kinds) + ' |')
        print('|---|' + '---|' * len(kinds))
        for g in GENRES + ['all real']:
            ks = [s['kind'] for c, s in zip(clips, oof) if c.get('real') and (g == 'all real' or c['genre'] == g)]
            print(f'| {g} | ' + ' | '.join(str(ks.count(k)) for k in kinds) + ' |')
        print('\n| clip | fold | truth BPM | heard BPM | F | DbF | kind |')
        print('|---|---|---|---|---|---|---|')
        for c, s, ci in zip(clips, oof, range(len(clips))):
            if s.get('kind') != 'ok':
                p = apply_gate(preds_oof[chosen[c['fold']][0], ci], gates[chosen[c['fold']][1]])
                bpm = (p.get('tempo') or {}).get('bpm') if p else None
                bpm = f'{bpm:.2f}' if bpm else 'null'
                print(f"| {c['name']} | {c['fold']} | {c.get('bpm') or '–'} | {bpm} | "
                      f"{s.get('F', float('nan')):.2f} | {s.get('DbF', float('nan')):.2f} | {s['kind']} |")
    if a.downbeat_diagnose:
        downbeat_diagnose(clips, oof, [apply_gate(preds_oof[chosen[c['fold']][0], ci], gates[chosen[c['fold']][1]])
                                       for ci, c in enumerate(clips)])
    if a.check_levels:
        check_levels(clips, preds_oof, lambda c: chosen[c['fold']][0])
    if a.bpm_obey:
        flags = dict(runs[shipped[0]])
        flags.update(gates[shipped[1]])
        bpm_obey(a, cache, clips, flags)


DOWNBEAT_BEATS_RIGHT_F = 0.8  # only clips whose beats are right tell about the bar decision
DOWNBEAT_RIGHT_F = 0.5        # a shifted bar phase that scores this explains the error


def annotated_meter(clip):
    """The commonest number of annotated beats from one downbeat to the next."""
    b, d = clip['beats'], clip.get('downbeats')
    if d is None or len(d) < 2:
        return None
    idx = [int(np.argmin(np.abs(b - t))) for t in d]
    gaps = np.diff(idx)
    gaps = gaps[gaps > 0]
    return int(np.bincount(gaps).argmax()) if len(gaps) else None


def downbeat_kind(clip, pred):
    """'ok', 'meter M for N', 'phase +k beats' (the heard bars k beats late would be right) or
    'other' (no shift of the heard bars scores)."""
    t = mir_eval.beat.trim_beats
    beats = np.array(pred.get('beats') or [])
    downs = np.array(pred.get('downbeats') or [])
    ref = t(clip['downbeats'])
    m_ref, m = annotated_meter(clip), pred.get('meter')
    if not len(beats) or not len(downs) or not m:
        return 'other'
    idx = np.array([int(np.argmin(np.abs(beats - x))) for x in downs])
    f = {k: mir_eval.beat.f_measure(ref, t(beats[idx[idx + k < len(beats)] + k])) for k in range(m)}
    if m_ref and m != m_ref:
        return f'meter {m} for {m_ref}'
    if f[0] >= DOWNBEAT_RIGHT_F:
        return 'ok'
    k = max(f, key=f.get)
    return f'phase +{k} beats' if f[k] >= DOWNBEAT_RIGHT_F else 'other'


def downbeat_diagnose(clips, scores, preds):
    """Downbeat failure kinds on the real clips whose beats are right."""
    rows = {}
    for c, s, p in zip(clips, scores, preds):
        if not c.get('real') or c.get('downbeats') is None or len(c['downbeats']) < 2:
            continue
        if s.get('F', 0) <= DOWNBEAT_BEATS_RIGHT_F or not p:
            continue
        rows.setdefault(c['genre'], []).append((downbeat_kind(c, p), s.get('DbF', 0.0)))
    kinds = sorted({k for r in rows.values() for k, _ in r}, key=lambda k: (k != 'ok', k))
    print(f'\n### Downbeat errors, out of fold, on the clips with beat F > {DOWNBEAT_BEATS_RIGHT_F} (clips per kind)\n')
    print('| genre | clips | downbeat F | ' + ' | '.join(kinds) + ' |')
    print('|---|---|---|' + '---|' * len(kinds))
    for g in GENRES + ['all']:
        r = [x for gg in GENRES for x in rows.get(gg, []) if g in ('all', gg)]
        if not r:
            continue
        print(f'| {g} | {len(r)} | {np.mean([d for _, d in r]):.3f} | ' +
              ' | '.join(str(sum(1 for k, _ in r if k == kk)) for kk in kinds) + ' |')


CHECK_TOLERANCE = 0.02  # --bpm-tolerance's default
LEVEL_PROBABILITIES = [0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 1.01]  # 1.01: the heard tempo only


def check_agrees(pred, given, min_prob, tol=CHECK_TOLERANCE):
    """audio::check_bpm on a run's JSON: the heard tempo, or a level at least min_prob probable,
    within tol of the given BPM."""
    t = (pred or {}).get('tempo') or {}
    if t.get('bpm') and abs(t['bpm'] / given - 1) <= tol:
        return True
    return any(lv['probability'] >= min_prob and abs(lv['bpm'] / given - 1) <= tol for lv in t.get('levels', []))


def check_levels(clips, preds, chosen_run):
    """--check-bpm with the level floor (audio::kMinLevelProbability) chosen out of fold: right
    when the annotated BPM agrees and its 3:2 and 2:3 (never the same beat) do not."""
    real = [(i, c) for i, c in enumerate(clips) if c.get('real') and c.get('bpm')]

    def figures(pmin, idx):
        per = {}
        for i, c in idx:
            p = preds[chosen_run(c), i]
            b = c['bpm']
            r = per.setdefault(c['genre'], dict(same=[], odd=[], octave=[]))
            r['same'].append(float(check_agrees(p, b, pmin)))
            r['odd'].append(np.mean([check_agrees(p, b * k, pmin) for k in (1.5, 2 / 3)]))
            r['octave'].append(np.mean([check_agrees(p, b * k, pmin) for k in (2, 0.5)]))
        return {m: float(np.mean([np.mean(per[g][m]) for g in GENRES if g in per])) for m in ('same', 'odd', 'octave')}

    obj = lambda f: 0.5 * (f['same'] + 1 - f['odd'])
    chosen = {}
    for k in sorted({c['fold'] for _, c in real}):
        train = [(i, c) for i, c in real if c['fold'] != k]
        vals = [obj(figures(pm, train)) for pm in LEVEL_PROBABILITIES]
        chosen[k] = LEVEL_PROBABILITIES[int(np.argmax(vals))]
    per = {}
    for i, c in real:
        f = figures(chosen[c['fold']], [(i, c)])
        r = per.setdefault(c['genre'], dict(same=[], odd=[], octave=[]))
        for m in r:
            r[m].append(f[m])
    oof = {m: float(np.mean([np.mean(per[g][m]) for g in GENRES if g in per])) for m in ('same', 'odd', 'octave')}
    print('\n### --check-bpm with other probable levels (genre-balanced; given = annotated BPM, or x3/2 and x2/3 '
          'of it, or x2 and x1/2)\n')
    print('| level floor | annotated agrees | x3/2, x2/3 agree | x2, x1/2 agree | objective |')
    print('|---|---|---|---|---|')
    for pm in LEVEL_PROBABILITIES:
        f = figures(pm, real)
        label = 'heard tempo only' if pm > 1 else f'{pm}'
        print(f"| {label} | {f['same']:.3f} | {f['odd']:.3f} | {f['octave']:.3f} | {obj(f):.3f} |")
    print(f"| **out of fold** | **{oof['same']:.3f}** | {oof['odd']:.3f} | {oof['octave']:.3f} | {obj(oof):.3f} |")
    best = LEVEL_PROBABILITIES[int(np.argmax([obj(figures(pm, real)) for pm in LEVEL_PROBABILITIES]))]
    print('\nFloor chosen per fold: ' + ', '.join(f'fold {k}: {v}' for k, v in chosen.items()) +
          f'; on all clips (audio::kMinLevelProbability): {best}')


def bpm_obey(a, cache, clips, flags):
    """`beats --bpm <annotated BPM>` on every clip with a tempo: the median beat interval."""
    real = [c for c in clips if c.get('bpm')]
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        outs = list(pool.map(lambda c: run_cached(a.bin, cache, c, flags, ('--bpm', f"{c['bpm']:.4f}")), real))
    within, nobeat, fails, worst = 0, 0, [], (0.0, '')
    for c, o in zip(real, outs):
        b = np.array(o.get('beats') or [])
        if o['exit'] != 0 or len(b) < 2:
            nobeat += 1
            fails.append(f"{c['name']} (exit {o['exit']}, {len(b)} beats)")
            continue
        ibi = 60.0 / float(np.median(np.diff(b)))
        dev = abs(ibi / c['bpm'] - 1)
        within += dev <= 0.02
        if dev > worst[0]:
            worst = (dev, c['name'])
        if dev > 0.02:
            fails.append(f"{c['name']} (median interval {ibi:.2f} BPM for {c['bpm']:.2f})")
    print(f'\n### --bpm <annotated BPM>: {within}/{len(real)} clips with the median beat interval within 2%;'
          f' {nobeat} without beats or with a non-zero exit; worst {100 * worst[0]:.2f}% ({worst[1]})\n')
    for f in fails[:40]:
        print(f'- {f}')


if __name__ == '__main__':
    if '--cv' in sys.argv:
        cv_main(sys.argv[1:])
    else:
        main()
