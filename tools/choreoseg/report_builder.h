// SPDX-License-Identifier: GPL-3.0-or-later
// Fills a ReportData from the real pipeline: its result (or the JSON `choreoseg segment` wrote
// from one: boundaries, segments, grid, offset), the mocap with its features and detector
// output, the soundtrack, the truth. Nothing here segments: it only moves results onto the
// audio clock.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "choreoseg/motion/body_map.h"
#include "choreoseg/motion/detectors.h"
#include "choreoseg/motion/features.h"
#include "choreoseg/motion/motion.h"
#include "choreoseg/pipeline/segment_result.h"
#include "choreoseg/report_audio.h"
#include "choreoseg/report_data.h"

namespace choreoseg::report {

// Boundaries, segments, the beat grid (with counts 1-8), offset, method and tempo from a
// segment JSON contract (README, Output). `source` names the JSON in error messages.
void fill_from_segmentation(ReportData& d, const nlohmann::json& segment_json, const std::string& source);

// The same from the pipeline's result, with the take's lanes from what it detected (nothing
// is computed again).
void fill_from_result(ReportData& d, const pipeline::SegmentResult& result);

// What the detectors found in the take (pipeline::detect_take or a run), with the symmetry
// threshold they were found with.
struct DetectedMotion {
    const motion::MotionFeatures& features;
    const motion::MotionCandidates& candidates;
    const motion::SymmetryAnalysis& symmetry;
    double symmetry_threshold_deg;
};
// The skeleton (turned Y-up), the elbow-angle difference with its threshold and symmetric
// runs, and the feet's contacts and touch-downs, all on the audio clock (uses d.offset_s).
void fill_from_motion(ReportData& d, const motion::Motion& motion, const motion::BodyMap& map,
                      const DetectedMotion& detected);

void fill_from_audio(ReportData& d, const AudioTrack& track);

// The truth lane: matches one to one within tolerance_beats local beat periods (the grid in
// d), scored by fusion::score_boundaries. Needs a grid of two beats or more.
void fill_truth(ReportData& d, const std::vector<double>& truth_audio_s, double tolerance_beats);

// Positions of a Motion as the page wants them: frame-major floats, Y up.
std::vector<float> y_up_positions(const motion::Motion& motion, const motion::BodyMap& map);

}  // namespace choreoseg::report
