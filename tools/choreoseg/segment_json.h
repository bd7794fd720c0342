// SPDX-License-Identifier: GPL-3.0-or-later
// The output of `choreoseg segment` (JSON, CSV, Audacity labels) and reading boundaries back.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "choreoseg/audio/beat_grid.h"
#include "choreoseg/fusion/segmentation.h"

namespace choreoseg::cli {

struct MocapDescription {
    std::string path;
    std::string format;
    std::size_t frames = 0;
    double fps = 0.0;
    // Where fps and offset_s came from: "file" / "--fps" / "config.json", and "--offset" /
    // "config.json" / "default"; config: the Dance-with-Melody config.json read, if any.
    std::string fps_source;
    std::string offset_source;
    std::string config;
};

// Everything the segment JSON output contract holds (README, Output).
struct SegmentReport {
    MocapDescription mocap;
    nlohmann::json audio;  // null when the grid was built by hand
    nlohmann::json grid;   // the beats JSON
    double offset_s = 0.0;
    std::optional<nlohmann::json> offset_estimate;  // with --auto-offset
    std::optional<nlohmann::json> sync;             // the motion's grid against the heard one
    std::string grid_source;                        // "audio", "grid", "hand", "motion"
    std::string method;
    nlohmann::json parameters;
    fusion::Segmentation segmentation;
    bool include_candidates = false;  // `boundary_candidates`: the learned decision's features
};

nlohmann::json report_to_json(const SegmentReport& r);
// One segment per row, with a header line.
std::string segments_csv(const SegmentReport& r);
// Audacity region labels (start TAB end TAB label), on the audio timeline.
std::string segments_labels(const SegmentReport& r);

// The beats JSON of a grid built by hand (--bpm): same shape as `choreoseg beats` writes.
nlohmann::json manual_grid_json(const audio::BeatGrid& grid);
// Reads the beats JSON back into a grid (what `eval boundaries` needs for beat tolerances).
std::optional<audio::BeatGrid> grid_from_json(const nlohmann::json& grid_json);

// Boundary times from a file, read by fusion's time-list reader (so its size, line and
// nesting limits apply): our segment JSON (`audio_time_s`, or `time_s` with timeline
// "mocap"), a JSON array of numbers, a list of times (one per line, '#' comments), an
// Audacity label track, or a CSV whose header has `time_s` (or `start_time_s`: segment
// starts, plus the last `end_time_s`). Times come back sorted. Throws InputError naming the
// file (and line).
struct BoundaryFile {
    std::vector<double> times_s;
    std::optional<audio::BeatGrid> grid;  // when the file carries one
};
BoundaryFile read_boundary_file(const std::string& path, const std::string& timeline = "audio");

}  // namespace choreoseg::cli
