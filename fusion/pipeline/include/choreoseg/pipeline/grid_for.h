// SPDX-License-Identifier: GPL-3.0-or-later
// The beat grid a command works on, wherever it comes from: heard in a song, built by hand
// from a tempo, read from a beats JSON, or seen in the dancer. `segment`, `batch`, `synth`
// and `beats` all get theirs from grid_for().
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "choreoseg/audio/analyze.h"
#include "choreoseg/core/beat_grid.h"
#include "choreoseg/audio/bpm_check.h"
#include "choreoseg/motion/body_map.h"
#include "choreoseg/motion/features.h"
#include "choreoseg/motion/motion.h"
#include "choreoseg/motion/motion_beat_grid.h"

namespace choreoseg::pipeline {

// Heard in a song by the tracker the options name.
struct GridFromAudio {
    std::string path;
    audio::AnalysisOptions analysis;
};

// Built from a tempo. first_beat_s is a beat that starts an 8-count (and, without
// first_downbeat_s, its count one); the grid covers [from_s, to_s], reaching before
// first_beat_s by whole 8-counts so that the phase holds.
struct GridByHand {
    double bpm = 120.0;
    int meter = 4;
    double first_beat_s = 0.0;
    std::optional<double> first_downbeat_s;
    double from_s = 0.0;
    double to_s = 0.0;
};

// Read from a beats JSON (what `choreoseg beats` writes); first_downbeat_s re-pins its
// 8-counts on the beat nearest it, the beats stay.
struct GridFromFile {
    std::string path;
    std::optional<double> first_downbeat_s;
};

// Seen in the dancer, on the mocap clock. The take, its body map and its features must
// outlive the call.
struct GridFromMotion {
    const motion::Motion* motion = nullptr;
    const motion::BodyMap* body_map = nullptr;
    const motion::MotionFeatures* features = nullptr;
    motion::MotionGridParams params;
    std::optional<double> first_downbeat_s;
};

using GridSpec = std::variant<GridFromAudio, GridByHand, GridFromFile, GridFromMotion>;

enum class GridSource { Audio, Hand, File, Motion };

struct MusicGrid {
    GridSource source = GridSource::Hand;
    audio::BeatGrid grid;
    // Who made the beats: a tracker's name (trackers.h), "manual", "motion", or what a beats
    // file says (empty when it says nothing).
    std::string tracker;
    // The song heard: for Audio, and for a beats file that records it.
    std::optional<audio::AudioInfo> audio;
    // Audio only: the tracker's onset novelty (frame k at k / novelty_rate_hz seconds; empty
    // for aubio) and what its no-beat gate judged.
    std::vector<float> novelty;
    double novelty_rate_hz = 0.0;
    std::optional<audio::BeatEvidence> evidence;
    // Audio only, when the analysis options asked for it: the song's peak envelope.
    audio::PeakEnvelope envelope;
    // Audio only: the tempo levels the tempo-level model weighs (the chosen one among them),
    // which `--check-bpm` accepts; empty for aubio and a held --bpm.
    std::vector<audio::TempoLevel> tempo_levels;
    // Motion only: the whole analysis (meter confidence, danced span, why no beat).
    std::optional<motion::MotionGrid> motion;
    // What the tracker had to say ("no beat found", ...), in order; the caller shows them.
    std::vector<std::string> warnings;
};

// Throws InputError (pipeline_error.h) naming the file for a song that cannot be decoded or
// a beats file that is not one, UsageError for hand-grid or analysis settings that cannot be
// met. A song without beats is no error here: the grid comes back with fewer than 2 beats
// and a warning, and each command says what that means for it.
MusicGrid grid_for(const GridSpec& spec);

}  // namespace choreoseg::pipeline
