// SPDX-License-Identifier: GPL-3.0-or-later
// Directory input: mocap and audio files paired by stem (x.bvh with x.wav|flac|ogg|mp3).
#pragma once

#include <string>
#include <vector>

#include "choreoseg/batch_item.h"
#include "choreoseg/batch_manifest.h"

namespace choreoseg::cli::batch {

struct PairingResult {
    std::vector<BatchItem> items;       // sorted by id, so every run lists them alike
    std::vector<std::string> warnings;  // one line each, e.g. a song with no dance
};

// Scans `dir` (and its subdirectories with `recursive`); hidden files are ignored.
// The id is the stem; in subdirectories it is the relative path without extension with
// '/' written as '.', so "salsa/take1.bvh" is "salsa.take1".
// Segment mode: one item per mocap file; a mocap file without audio becomes an item that
// fails with a message saying so; audio without mocap is a warning. When a stem has
// several audio files the first of wav, flac, ogg, mp3 is used, with a warning.
// Beats-only mode: one item per audio file (mocap ignored).
// Throws InputError when `dir` is not a readable directory or two files map to one id.
PairingResult pair_directory(const std::string& dir, bool recursive, BatchMode mode);

}  // namespace choreoseg::cli::batch
