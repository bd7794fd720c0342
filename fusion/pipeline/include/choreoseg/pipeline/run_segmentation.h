// SPDX-License-Identifier: GPL-3.0-or-later
// The one segmentation pipeline: load the take, map its body, detect its candidates and its
// own beat, get the beat grid (grid_for.h), join the clocks, check they overlap, segment.
#pragma once

#include "choreoseg/motion/body_map.h"
#include "choreoseg/motion/load.h"
#include "choreoseg/pipeline/segment_request.h"
#include "choreoseg/pipeline/segment_result.h"

namespace choreoseg::pipeline {

// Throws UsageError for contradictory or missing choices (no grid at all, both a song and a
// grid file) and InputError, naming the file, for inputs that cannot be processed.
SegmentResult run_segmentation(const SegmentRequest& request);

// The take and its body map alone, read the way the pipeline reads them (inspect, beats
// --mocap, report --segments).
motion::LoadedMocap load_take(const MocapSource& source);
motion::BodyMap resolve_take_body_map(const MocapSource& source, const motion::Motion& motion);
TakeDescription describe_take(const std::string& path, const motion::LoadedMocap& take);

}  // namespace choreoseg::pipeline
