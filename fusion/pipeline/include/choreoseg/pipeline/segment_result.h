// SPDX-License-Identifier: GPL-3.0-or-later
// Everything a segmentation run found, as typed values: the take and what was detected in
// it, the grid it was segmented on, how the clocks were joined, the boundaries and segments,
// and the warnings. Writers (the segment JSON, CSV, the report page) read it; nothing here
// is formatted.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "choreoseg/fusion/grid_sync.h"
#include "choreoseg/fusion/method.h"
#include "choreoseg/fusion/offset_estimation.h"
#include "choreoseg/fusion/segment_params.h"
#include "choreoseg/fusion/segmentation.h"
#include "choreoseg/motion/body_map.h"
#include "choreoseg/motion/detectors.h"
#include "choreoseg/motion/features.h"
#include "choreoseg/motion/load.h"
#include "choreoseg/pipeline/grid_for.h"

namespace choreoseg::pipeline {

enum class OffsetSource { Given, Config, Default };  // --offset, a config.json, 0

// What the outputs say about the take.
struct TakeDescription {
    std::string path;
    std::string format;
    std::size_t frames = 0;
    double fps = 0.0;
    // Where fps came from: "file", "--fps" or "config.json" (motion::LoadedMocap).
    std::string fps_source;
    std::string config;  // the Dance-with-Melody config.json read, if any
};

// How --auto-offset decided.
struct OffsetDecision {
    enum class Basis {
        Beats,   // the dancer's grid laid on the heard one, kept only when trusted
        Events,  // the dancer's motion beats and footfalls on a hand-built grid
    };
    Basis basis = Basis::Beats;
    // nullopt: nothing to estimate from (no beat in the motion).
    std::optional<fusion::OffsetEstimate> estimate;
    bool accepted = false;
    // Beats: the bars the estimate had to clear to replace the given offset.
    double min_confidence = 0.0;
    double min_whole_beat_margin = 0.0;
};

// The song as the run heard it, kept whatever grid the take was segmented on (with
// GridChoice::Motion, `music` is the dancer's grid): what a report draws under the timeline.
struct HeardSong {
    audio::AnalysisOptions analysis;  // how it was heard: tracker, tempo range, tunables
    audio::AudioInfo info;
    std::vector<float> novelty;  // the tracker's onset novelty (empty for aubio)
    double novelty_rate_hz = 0.0;
    audio::PeakEnvelope envelope;  // when the request asked for one (hearing.envelope_step_s)
};

// What the dancer changed in the heard grid (SegmentRequest::count_with_dancer).
struct DancerCount {
    // Set when the song was heard again at the dancer's tempo level: the tempo first heard.
    std::optional<double> heard_bpm;
    // Set when the 8-counts were moved to the dancer's count one: by how many beats (later
    // positive; 0 when the heard phase already agreed).
    std::optional<long> moved_beats;
};

struct SegmentResult {
    motion::LoadedMocap take;
    TakeDescription description;
    motion::BodyMap body_map;
    motion::DetectorParams detectors;  // the settings features and candidates were found with
    motion::MotionFeatures features;
    motion::MotionCandidates candidates;
    motion::SymmetryAnalysis symmetry;  // the runs behind the symmetry candidates
    MusicGrid dancer;  // the grid seen in the motion, mocap time (always computed)
    MusicGrid music;   // the grid segmented on, audio time (source Motion: the dancer's, shifted)
    std::optional<HeardSong> song;  // with `audio`
    double offset_s = 0.0;  // audio time of mocap frame 0, as used
    OffsetSource offset_source = OffsetSource::Default;
    std::optional<OffsetDecision> offset_decision;  // with auto_offset and something to align with
    std::optional<fusion::GridSync> sync;           // with a heard grid: does the dancer follow it
    std::optional<DancerCount> dancer_count;        // with audio and count_with_dancer
    fusion::Method method = fusion::Method::Okada;
    fusion::SegmentParams params;  // as applied (the paper's for okada-paper, the model read)
    bool auto_offset = false;
    double offset_range_s = 0.0;
    bool count_with_dancer = false;  // as requested (dancer_count says what it changed)
    fusion::Segmentation segmentation;
    std::vector<std::string> warnings;
};

}  // namespace choreoseg::pipeline
