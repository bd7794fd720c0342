#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The five fold models (each trained without its fold) and the shipped model (all folds),
# one after the other, then the inference fixture of the shipped model. Run from the checkout:
#   nice -n 10 sh tools/train/train_all.sh
set -e
py=/usr/bin/python3
for k in 0 1 2 3 4; do
  $py tools/train/train_beat_tcn.py --fold $k --out build/beatnet/fold$k.bin "$@"
done
$py tools/train/train_beat_tcn.py --fold all --out data/models/beat_tcn_v1.bin "$@"
$py tools/train/export_reference.py data/models/beat_tcn_v1.bin tests/audio/data/beat_tcn_v1_reference.txt
