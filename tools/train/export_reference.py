#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes torch's output of a weights file on a fixed synthetic input, the fixture
tests/audio/beat_activation_test.cpp compares the Eigen inference with.

  /usr/bin/python3 tools/train/export_reference.py data/models/beat_tcn_v1.bin \
      tests/audio/data/beat_tcn_v1_reference.txt
"""
import math
import os
import sys

import numpy as np
import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from beat_tcn import BeatTCN  # noqa: E402

FRAMES = 400  # longer than twice the largest dilation's reach, so padding and interior both count


def reference_input(frames, bands):
    """x[t, b]: a slow spectral sweep plus a broadband pulse every 37 frames (computed in
    double, rounded to float32: the test computes the same formula)."""
    x = np.zeros((frames, bands), np.float32)
    for t in range(frames):
        pulse = 3.0 if t % 37 < 2 else 0.0
        for b in range(bands):
            x[t, b] = np.float32(2.0 + math.sin(0.05 * t * (1.0 + b / bands)) +
                                 pulse * math.exp(-b / 32.0))
    return x


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    model = BeatTCN.load(sys.argv[1]).eval()
    x = reference_input(FRAMES, model.bands)
    with torch.no_grad():
        y = torch.sigmoid(model(torch.from_numpy(x.T.copy())[None]))[0].numpy()
    with open(sys.argv[2], 'w') as f:
        f.write(f'# torch {torch.__version__} output of {os.path.basename(sys.argv[1])} on '
                f'export_reference.py\'s input ({FRAMES} frames): beat downbeat per frame\n')
        for t in range(FRAMES):
            f.write(f'{y[0, t]:.8g} {y[1, t]:.8g}\n')


if __name__ == '__main__':
    main()
