// SPDX-License-Identifier: GPL-3.0-or-later
// The bundled sample: a procedural dance (BVH), its song (WAV) in sync, and the exact
// truth (grid, boundaries with reasons, symmetric runs, footfalls) in truth.json.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "gen/choreography.h"
#include "gen/dancer.h"
#include "gen/music_synth.h"

namespace choreoseg::gen {

struct SampleOptions {
    double bpm = 120.0;
    double fps = 60.0;
    std::uint64_t seed = 1;
    double offset_s = 0.25;     // audio time of mocap frame 0
    double first_beat_s = 1.0;  // audio time of the first beat (the dance starts on it)
    int eight_counts = 8;
    int sample_rate = 22050;  // the committed song is small: 22.05 kHz mono 16-bit
    double end_hold_s = 1.0;  // the dancer stands this long after the final beat
};

struct Sample {
    SampleOptions options;
    Choreography choreography;
    RenderedMusic song;
    DanceTake dance;
    nlohmann::json truth;
};

// Builds everything in memory; deterministic for the options.
// Throws std::invalid_argument for options out of range (fps, bpm, offset after the first beat).
Sample make_sample(const SampleOptions& opt);

// Writes dance.bvh, song.wav, song.beats and truth.json into dir (created), each atomically.
void write_sample(const std::string& dir, const Sample& s);

// The command line that makes exactly this sample (without --out).
std::string sample_command(const SampleOptions& opt);

}  // namespace choreoseg::gen
