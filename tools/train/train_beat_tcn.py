#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Trains the beat/downbeat TCN on the exact C++ features (deterministic for a seed).

  /usr/bin/python3 tools/train/train_beat_tcn.py --fold 0 --out build/beatnet/fold0.bin
  /usr/bin/python3 tools/train/train_beat_tcn.py --fold all --out data/models/beat_tcn_v1.bin

--fold k trains on the other four folds (GTZAN clips and synthetic pieces, fold rule in
dataset.py); --fold all on everything. Features come from build/choreoseg-features and are
cached in --cache. Synthetic pieces are read from --corpus/seed*/ (choreoseg-gen music-corpus).
"""
import argparse
import json
import math
import os
import sys
import time

import numpy as np
import torch
import torch.nn.functional as F

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dataset  # noqa: E402
from beat_tcn import BeatTCN  # noqa: E402

CROP_FRAMES = 1000          # 10 s crops: twice the ~5 s receptive field
# Small genres (8-10 clips beside 85-94 of blues, jazz, classical) are repeated up to this
# many times per epoch (sqrt of the size ratio), as the scores are genre-balanced.
MAX_REPEAT = 3
STRETCH_MAX = 1.25          # tempo augmentation: x0.8 .. x1.25, log-uniform
GAIN_DB = 12.0              # +-12 dB level
TILT_DB = 12.0              # +-12 dB spectral tilt across the bands
NOISE_P = 0.3               # share of crops with added noise
NOISE_DB = (-50.0, -25.0)   # noise level re full scale
LOG_GAIN = 1000.0           # the filterbank's log(1 + gain*|X|), see log_filterbank.h


def load_clips(args):
    clips = dataset.gtzan_clips(args.data)[:args.max_clips]
    if args.corpus and os.path.isdir(args.corpus):
        clips += dataset.corpus_clips(args.corpus)
    dataset.dump_features(args.features_bin, clips, args.cache)
    for c in clips:
        c['x'] = np.load(c['features'])
    return clips


def targets(times, n, scale):
    """Frame targets: 1 at the nearest frame, 0.5 on both neighbours (Boeck's widening)."""
    y = np.zeros(n, np.float32)
    for t in times:
        i = int(round(t * scale * dataset.FPS))
        for j, v in ((i - 1, 0.5), (i + 1, 0.5), (i, 1.0)):
            if 0 <= j < n:
                y[j] = max(y[j], v)
    return y


def augment(c, rng):
    """A random crop of CROP_FRAMES frames after a tempo stretch by r, with level, tilt and
    noise changes applied in the linear filterbank domain (exact for gain and tilt)."""
    x = c['x']
    r = math.exp(rng.uniform(-math.log(STRETCH_MAX), math.log(STRETCH_MAX)))
    n_full = int(len(x) * r)
    n = min(CROP_FRAMES, n_full)
    start = int(rng.integers(0, n_full - n + 1))
    src = np.minimum((start + np.arange(n)) / r, len(x) - 1)
    i0 = np.floor(src).astype(int)
    i1 = np.minimum(i0 + 1, len(x) - 1)
    w = (src - i0)[:, None].astype(np.float32)
    lin = np.expm1((1 - w) * x[i0] + w * x[i1])
    b = x.shape[1]
    tilt = rng.uniform(-TILT_DB, TILT_DB) * (np.arange(b) / (b - 1) - 0.5)
    lin = lin * (10 ** ((rng.uniform(-GAIN_DB, GAIN_DB) + tilt) / 20))[None, :]
    if rng.random() < NOISE_P:
        level = LOG_GAIN * 10 ** (rng.uniform(*NOISE_DB) / 20)
        lin = lin + level * np.abs(rng.standard_normal(lin.shape))
    xs = np.log1p(lin).astype(np.float32)
    shift = start / (r * dataset.FPS)  # seconds of source audio before the crop
    yb = targets(c['beats'] - shift, n, r)
    has_down = c['downbeats'] is not None
    yd = targets(c['downbeats'] - shift, n, r) if has_down else np.zeros(n, np.float32)
    return xs, yb, yd, float(has_down)


def batch(items):
    n = max(len(i[0]) for i in items)
    B = items[0][0].shape[1]
    X = np.zeros((len(items), B, n), np.float32)
    Y = np.zeros((len(items), 2, n), np.float32)
    M = np.zeros((len(items), 2, n), np.float32)
    for k, (x, yb, yd, hd) in enumerate(items):
        X[k, :, :len(x)] = x.T
        Y[k, 0, :len(x)], Y[k, 1, :len(x)] = yb, yd
        M[k, 0, :len(x)], M[k, 1, :len(x)] = 1, hd
    return torch.from_numpy(X), torch.from_numpy(Y), torch.from_numpy(M)


def input_stats(train):
    x = np.concatenate([c['x'] for c in train])
    d = np.maximum(np.diff(x, axis=0, prepend=x[:1]), 0)
    z = np.concatenate([x, d], axis=1)
    return torch.from_numpy(z.mean(0)), torch.from_numpy(z.std(0) + 1e-3)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap.add_argument('--data', default=os.path.join(root, '..', 'shared', 'data'))
    ap.add_argument('--features-bin', default=os.path.join(root, 'build', 'choreoseg-features'))
    ap.add_argument('--cache', default=os.path.join(root, 'build', 'beatnet', 'features'))
    ap.add_argument('--corpus', default=os.path.join(root, 'build', 'beatnet', 'corpus'))
    ap.add_argument('--fold', required=True, help='0..4 (train on the other folds) or all')
    ap.add_argument('--epochs', type=int, default=20)
    ap.add_argument('--downbeat-weight', type=float, default=2.0,
                    help='loss weight of the downbeat output (its positives are 3-4x rarer)')
    ap.add_argument('--batch', type=int, default=16)
    ap.add_argument('--lr', type=float, default=3e-3)
    ap.add_argument('--channels', type=int, default=16)
    ap.add_argument('--dilations', default='1,2,4,8,16,32,64')
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--threads', type=int, default=1)
    ap.add_argument('--out', required=True)
    ap.add_argument('--max-clips', type=int, help='smoke test: only the first N clips')
    args = ap.parse_args()

    torch.set_num_threads(args.threads)
    torch.manual_seed(args.seed)
    torch.use_deterministic_algorithms(True)
    rng = np.random.default_rng(args.seed)
    clips = load_clips(args)
    train = [c for c in clips if args.fold == 'all' or c['fold'] != int(args.fold)]
    model = BeatTCN(bands=train[0]['x'].shape[1], channels=args.channels,
                    dilations=[int(d) for d in args.dilations.split(',')])
    sizes = {}
    for c in train:
        sizes[c['genre']] = sizes.get(c['genre'], 0) + 1
    largest = max(sizes.values())
    pool = [i for i, c in enumerate(train)
            for _ in range(min(MAX_REPEAT, max(1, round(math.sqrt(largest / sizes[c['genre']])))))]
    mean, std = input_stats(train)
    model.mean.copy_(mean)
    model.std.copy_(std)
    opt = torch.optim.Adam(model.parameters(), lr=args.lr)
    steps = args.epochs * math.ceil(len(pool) / args.batch)
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, max_lr=args.lr, total_steps=steps)
    t0 = time.process_time()
    for ep in range(args.epochs):
        model.train()
        order = rng.permutation(pool)
        total = 0.0
        for s in range(0, len(order), args.batch):
            X, Y, M = batch([augment(train[i], rng) for i in order[s:s + args.batch]])
            W = M * torch.tensor([1.0, args.downbeat_weight])[None, :, None]
            loss = (F.binary_cross_entropy_with_logits(model(X), Y, reduction='none') * W).sum() / M.sum()
            opt.zero_grad()
            loss.backward()
            opt.step()
            sched.step()
            total += loss.item() * len(X)
        print(f'epoch {ep + 1}/{args.epochs} loss {total / len(pool):.4f} cpu {time.process_time() - t0:.0f} s',
              flush=True)
    model.eval()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    model.save(args.out)
    commit = __import__('subprocess').run(['git', '-C', root, 'rev-parse', 'HEAD'], text=True,
                                          stdout=__import__('subprocess').PIPE).stdout.strip()
    prov = dict(weights=os.path.basename(args.out), code_commit=commit, fold=args.fold, seed=args.seed,
                epochs=args.epochs,
                batch=args.batch, lr=args.lr, downbeat_weight=args.downbeat_weight, channels=args.channels, dilations=args.dilations,
                crop_frames=CROP_FRAMES, max_repeat=MAX_REPEAT, clips_per_epoch=len(pool),
                parameters=sum(p.numel() for p in model.parameters()),
                train_clips=len(train), train_genres=sorted({c['genre'] for c in train}),
                train_ids_sha=__import__('hashlib').sha1(' '.join(c['id'] for c in train).encode()).hexdigest(),
                cpu_s=round(time.process_time() - t0, 1), torch=torch.__version__,
                augmentation=dict(stretch_max=STRETCH_MAX, gain_db=GAIN_DB, tilt_db=TILT_DB,
                                  noise_p=NOISE_P, noise_db=NOISE_DB))
    with open(os.path.splitext(args.out)[0] + '.train.json', 'w') as f:
        json.dump(prov, f, indent=2)
        f.write('\n')


if __name__ == '__main__':
    main()
