// SPDX-License-Identifier: GPL-3.0-or-later
// The one segmentation pipeline behind `segment`, `batch` and `report`: load the take, map
// its body, hear (or build) the beat grid, align the clocks, detect, fuse. Each command only
// fills a SegmentRequest and formats the SegmentRun it gets back.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "choreoseg/audio/beat_grid.h"
#include "choreoseg/fusion/method.h"
#include "choreoseg/fusion/segment_params.h"
#include "choreoseg/motion/body_map.h"
#include "choreoseg/motion/detectors.h"
#include "choreoseg/motion/features.h"
#include "choreoseg/motion/load.h"
#include "choreoseg/motion/motion_beat_grid.h"
#include "segment_json.h"

namespace choreoseg::cli {

// Where the take comes from and how to read its body.
struct MocapSource {
    std::string path;
    std::string format = "auto";  // "auto" or a name from motion::mocap_readers()
    std::optional<double> fps;    // overrides the file's frame rate
    std::vector<std::string> joints;  // ROLE=NAME overrides
    std::string body_profile;         // JSON file or a built-in profile name
};

struct SegmentRequest {
    MocapSource mocap;
    // The beat grid: heard from `audio`, read from `grid_file` (a beats JSON), or built by
    // hand from `bpm` and `first_beat_s` when neither is given.
    std::string audio;
    std::string grid_file;
    std::string tracker = "choreoseg";  // choreoseg or aubio, for `audio`
    std::optional<double> bpm;          // with audio: the tempo to hold; without: the hand grid's
    double first_beat_s = 0.0;          // hand grid: a beat that starts an 8-count
    std::optional<double> first_downbeat_s;
    std::optional<int> meter;  // beats per bar; the hand grid takes 4 when absent
    // Which grid the take is segmented on: "" (the heard or hand-built one when given, else
    // the one seen in the motion), "audio" (the heard one; --audio or --grid required) or
    // "motion" (the dancer's, laid on the audio clock at the offset).
    std::string grid_from;
    // Clocks: the audio time of mocap frame 0, or the centre of its search. offset_set: the
    // caller gave it; otherwise a Dance-with-Melody config.json beside the take gives it.
    double offset_s = 0.0;
    bool offset_set = false;
    bool auto_offset = false;
    double offset_range_s = 30.0;  // a take rarely starts later than that
    std::string method = "okada";
    fusion::SegmentParams params;
    std::string boundary_model_file;  // replaces params.boundary_model when given
    // Prefixes the warnings written to stderr (the audio ends early, ...).
    std::string warning_prefix = "choreoseg segment";
    // When set, receives each warning (without the prefix) instead of stderr: batch collects
    // them for its summary and prints them above its progress bar.
    std::function<void(const std::string&)> on_warning;
};

// The grid the take is segmented on, and what was heard to make it.
struct HeardMusic {
    audio::BeatGrid grid;
    nlohmann::json audio = nullptr;  // the beats JSON's "audio" object; null for a hand grid
    nlohmann::json grid_json;        // the beats JSON
    std::optional<double> duration_s;
    std::vector<float> novelty;  // the tracker's onset novelty (empty for a hand grid, --grid)
    double novelty_rate_hz = 0.0;
};

// Everything the pipeline computed, for commands that show more than the result.
struct SegmentRun {
    motion::LoadedMocap mocap;
    motion::BodyMap body_map;
    motion::MotionFeatures features;
    motion::MotionCandidates candidates;
    HeardMusic music;
    motion::MotionGrid motion_grid;  // the beat seen in the dancer (mocap time)
    SegmentReport report;
};

// Registers the request's options (grid, clocks, mocap reading, method and every tunable) on
// a subcommand, so `segment` and `report` accept exactly the same spellings. `mocap.path`
// (the positional) and the output options stay with each command.
void add_segment_request_options(CLI::App* cmd, SegmentRequest& request);

// Throws CLI::ValidationError for contradictory or missing choices (no grid at all, both
// --audio and --grid, an unknown method) and InputError, naming the file, for inputs that
// cannot be processed.
SegmentRun run_segment_pipeline(const SegmentRequest& request);

// What the JSON outputs say about the take: path, format, frames, fps and where fps came from.
MocapDescription describe_take(const std::string& path, const motion::LoadedMocap& take);

// The take and its body map alone, read the way the pipeline reads them.
motion::LoadedMocap load_take(const MocapSource& source);
motion::BodyMap resolve_take_body_map(const MocapSource& source, const motion::Motion& motion);

}  // namespace choreoseg::cli
