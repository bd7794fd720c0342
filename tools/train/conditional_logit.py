# SPDX-License-Identifier: GPL-3.0-or-later
"""The conditional logit both learned choices of `choreoseg beats` are fitted with (the tempo
level, fit_tempo_level.py, and the bar phase, fit_bar_phase.py): p(candidate) = softmax over a
clip's candidates of w . x, fitted by L2-regularised maximum likelihood (L-BFGS from zero,
deterministic) with every clip weighted by 1 / (clips of its genre), the L2 strength chosen by
leave-one-fold-out over the folds a fit sees, and the weights written as the text files
audio/src/linear_weights.h reads.

An item is a dict with 'clip' (its 'genre' and 'fold'), 'X' (one row of features per
candidate) and 'y' (the right candidate, or -1 when none is: not learned from).
"""
import os
import subprocess

import numpy as np
from scipy.optimize import minimize

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..'))


def genre_weights(items):
    n = {}
    for it in items:
        n[it['clip']['genre']] = n.get(it['clip']['genre'], 0) + 1
    return np.array([1.0 / n[it['clip']['genre']] for it in items])


def fit(items, l2):
    """Weights on raw features (standardisation folded in) of the L2 conditional logit."""
    train = [it for it in items if it['y'] >= 0 and len(it['X']) > 1]
    allx = np.vstack([it['X'] for it in train])
    mu, sd = allx.mean(0), allx.std(0)
    sd[sd < 1e-9] = 1.0
    Xs = [(it['X'] - mu) / sd for it in train]
    ys = [it['y'] for it in train]
    g = genre_weights(train)
    g = g / g.sum()

    def f(w):
        loss, grad = 0.5 * l2 * w @ w, l2 * w
        for X, y, gi in zip(Xs, ys, g):
            s = X @ w
            s = s - s.max()
            p = np.exp(s)
            p /= p.sum()
            loss -= gi * np.log(p[y] + 1e-300)
            grad = grad - gi * (X[y] - p @ X)
        return loss, grad

    r = minimize(f, np.zeros(allx.shape[1]), jac=True, method='L-BFGS-B',
                 options=dict(maxiter=2000, gtol=1e-9))
    return r.x / sd


def choose(it, w):
    """The candidate the weights pick, or -1 for a clip with none."""
    return int(np.argmax(it['X'] @ w)) if len(it['X']) else -1


def select_l2(items, folds, l2_grid, score):
    """The L2 strength in `l2_grid` whose leave-one-fold-out choice over `folds` scores best
    (ties: the stronger); score(held_items, picks) -> a number, higher is better."""
    best, best_l2 = -1.0, l2_grid[-1]
    for l2 in l2_grid:
        held, picks = [], []
        for k in folds:
            w = fit([it for it in items if it['clip']['fold'] in folds and it['clip']['fold'] != k], l2)
            for it in items:
                if it['clip']['fold'] == k:
                    held.append(it)
                    picks.append(choose(it, w))
        v = score(held, picks)
        if v >= best - 1e-9:
            best, best_l2 = v, l2
    return best_l2, best


def cross_fit(items, n_folds, l2_grid, score, write_fold):
    """Out-of-fold picks: for each fold k, the L2 chosen over the other folds (nested), weights
    fitted without fold k (write_fold(k, l2, w) saves them), fold k's clips chosen with them.
    Returns (picks in item order, the L2 chosen per fold)."""
    folds = list(range(n_folds))
    oof = [None] * len(items)
    chosen_l2 = {}
    for k in folds:
        l2, _ = select_l2(items, [f for f in folds if f != k], l2_grid, score)
        chosen_l2[k] = l2
        w = fit([it for it in items if it['clip']['fold'] != k], l2)
        write_fold(k, l2, w)
        for i, it in enumerate(items):
            if it['clip']['fold'] == k:
                oof[i] = choose(it, w)
    return oof, chosen_l2


def write_model(path, magic, names, w, name, notes):
    """The weights file: the magic line ("choreoseg-tempo-level 1"), a '#' line per note, the
    model's name, then one 'feature weight' line each; written whole or not at all."""
    with open(path + '.tmp', 'w') as f:
        f.write(magic + '\n')
        for line in notes:
            f.write(f'# {line}\n')
        f.write(f'name {name}\n')
        for n, v in zip(names, w):
            f.write(f'{n} {v:.9g}\n')
    os.replace(path + '.tmp', path)


def git_head():
    r = subprocess.run(['git', '-C', ROOT, 'rev-parse', '--short', 'HEAD'], stdout=subprocess.PIPE, text=True)
    return r.stdout.strip() or 'unknown'
