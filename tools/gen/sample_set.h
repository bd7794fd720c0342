// SPDX-License-Identifier: GPL-3.0-or-later
// Many varied samples at once (tempo, frame rate, offset, seed), for batch runs and
// evaluation beyond the one committed sample.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gen/sample.h"

namespace choreoseg::gen {

struct SampleSetOptions {
    std::uint64_t seed = 1;
    int count = 10;
    std::optional<int> eight_counts;  // default: varied 4..8
};

// The options of each sample: bpm 80..160 (0.1 steps), fps from {30, 50, 60, 100, 120},
// offset 0..0.9 s and first beat 0.5..1 s after it (ms steps), 4..8 eight-counts, its own seed.
// Every value prints exactly in sample_command(), so each sample can be remade alone.
std::vector<SampleOptions> sample_set_options(const SampleSetOptions& opt);

// Writes DIR/<NNN>/ (dance.bvh, song.wav, song.beats, truth.json) per sample and
// DIR/index.json ({"seed", "samples": [{"dir", "command", "bpm", "fps", "offset_s"}]}).
void write_sample_set(const std::string& dir, const SampleSetOptions& opt);

}  // namespace choreoseg::gen
