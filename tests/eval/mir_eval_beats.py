#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Reference scores from mir_eval for the beat-metric tests.

Reads {"cases": [{"name", "reference", "estimated", "trim_s"}]} (JSON) from argv[1] and
writes {"scores": {name: {metric: value}}} to stdout. Instead of a list, "reference" or
"estimated" may be {"file": PATH}: a whitespace-separated text file whose first column holds
the times (one time per line, or GTZAN's "time position"), read here with numpy. Exit 3 when mir_eval is not importable, so the
C++ test can skip with a message instead of failing.
"""
import json
import sys
import warnings

try:
    import numpy as np
    import mir_eval
except ImportError as e:  # pragma: no cover
    print(f"mir_eval not available: {e}", file=sys.stderr)
    sys.exit(3)


def scores(ref, est, trim_s):
    ref = mir_eval.beat.trim_beats(np.asarray(ref, dtype=float), trim_s)
    est = mir_eval.beat.trim_beats(np.asarray(est, dtype=float), trim_s)
    b = mir_eval.beat
    cemgil, cemgil_best = b.cemgil(ref, est)
    cmlc, cmlt, amlc, amlt = b.continuity(ref, est)
    return {
        "f_measure": b.f_measure(ref, est),
        "cemgil": cemgil,
        "cemgil_best_metric_level": cemgil_best,
        "p_score": b.p_score(ref, est),
        "cmlc": cmlc, "cmlt": cmlt, "amlc": amlc, "amlt": amlt,
        "information_gain": b.information_gain(ref, est),
    }


def times(spec):
    if isinstance(spec, dict):
        return np.loadtxt(spec["file"], ndmin=2, comments="#")[:, 0]
    return spec


def main():
    with open(sys.argv[1]) as f:
        cases = json.load(f)["cases"]
    out = {"mir_eval_version": mir_eval.__version__, "scores": {}}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # mir_eval warns on empty lists; the scores are defined
        for c in cases:
            s = scores(times(c["reference"]), times(c["estimated"]), c["trim_s"])
            out["scores"][c["name"]] = {k: float(v) for k, v in s.items()}
    json.dump(out, sys.stdout)


if __name__ == "__main__":
    main()
