// SPDX-License-Identifier: GPL-3.0-or-later
// The output of `choreoseg segment` (JSON, CSV, Audacity labels) written from the pipeline's
// result, and reading boundaries back.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "choreoseg/core/beat_grid.h"
#include "choreoseg/fusion/segmentation.h"
#include "choreoseg/pipeline/beats_json_reader.h"
#include "choreoseg/pipeline/segment_result.h"
#include "grid_json.h"

namespace choreoseg::cli {

// What the JSON outputs say about a take (path, format, frames, fps, where fps came from).
using MocapDescription = pipeline::TakeDescription;

// The segment JSON output contract (README, Output) of a run. include_candidates adds
// `boundary_candidates`: every candidate the learned decision weighed, with its features.
nlohmann::json segment_result_json(const pipeline::SegmentResult& r, bool include_candidates = false);
// One segment per row, with a header line.
std::string segments_csv(const pipeline::SegmentResult& r);
// Audacity region labels (start TAB end TAB label), on the audio timeline.
std::string segments_labels(const pipeline::SegmentResult& r);

// Reads the beats JSON back into a grid (what `eval boundaries` needs for beat tolerances).
using pipeline::grid_from_json;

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
