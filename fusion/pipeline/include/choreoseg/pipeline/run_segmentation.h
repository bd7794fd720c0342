// SPDX-License-Identifier: GPL-3.0-or-later
// The one segmentation pipeline: load the take, map its body, detect its candidates and its
// own beat, get the beat grid (grid_for.h), join the clocks, check they overlap, segment.
#pragma once

#include "choreoseg/motion/body_map.h"
#include "choreoseg/motion/detectors.h"
#include "choreoseg/motion/features.h"
#include "choreoseg/motion/load.h"
#include "choreoseg/pipeline/segment_request.h"
#include "choreoseg/pipeline/segment_result.h"

namespace choreoseg::pipeline {

// Throws UsageError for contradictory or missing choices (no grid at all, both a song and a
// grid file) and InputError, naming the file, for inputs that cannot be processed.
SegmentResult run_segmentation(const SegmentRequest& request);

// A take read the way the pipeline reads it: loaded, its body mapped, its features found.
struct ReadTake {
    motion::LoadedMocap take;
    TakeDescription description;
    motion::BodyMap body_map;
    motion::MotionFeatures features;
};
ReadTake read_take(const MocapSource& source, const motion::FeatureParams& features = {});

// A take read and searched the way a run searches it before any grid is known: read_take,
// then the detectors' candidates and symmetry runs (`segment`, `report --segments`, `inspect`).
struct DetectedTake {
    ReadTake read;
    motion::DetectorParams detectors;  // the settings used
    motion::MotionCandidates candidates;
    motion::SymmetryAnalysis symmetry;
};
DetectedTake detect_take(const MocapSource& source, const motion::DetectorParams& detectors);

// The steps of read_take alone.
motion::LoadedMocap load_take(const MocapSource& source);
motion::BodyMap resolve_take_body_map(const MocapSource& source, const motion::Motion& motion);
TakeDescription describe_take(const std::string& path, const motion::LoadedMocap& take);

}  // namespace choreoseg::pipeline
