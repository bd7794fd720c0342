// SPDX-License-Identifier: GPL-3.0-or-later
// The real per-item analyses: a beat grid (--beats-only) or a segmentation.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "choreoseg/batch_item.h"
#include "choreoseg/audio/analyze.h"
#include "choreoseg/batch_manifest.h"
#include "choreoseg/fusion/segment_params.h"
#include "choreoseg/motion/detectors.h"

namespace choreoseg::cli::batch {

struct KindOptions {
    std::string method = "okada";       // segment mode: as `segment --method`
    double bpm_tolerance_pct = 2.0;     // as `beats --bpm-tolerance`: a manual BPM within 2% agrees
    double truth_tolerance_beats = 0.5; // as `eval boundaries`: one count off is wrong, a frame off is not
    bool auto_offset = false;           // as `segment --auto-offset`, around each item's offset_s
    double offset_range_s = 30.0;       // as `segment --offset-range`
    bool count_with_dancer = true;      // as `segment --count-with-dancer`
    fusion::SegmentParams params;       // as `segment`'s tunables
    motion::DetectorParams detectors;   // as `segment`'s detector tunables
    std::optional<double> fps;          // as `segment --fps`: overrides every take's frame rate
    std::vector<std::string> joints;    // as `segment --joint ROLE=NAME`
    std::string tracker = "choreoseg";  // as `segment --tracker`
    audio::AnalysisOptions hearing;     // as `segment`'s tracker tunables (--min-bpm, ...)
    std::optional<int> meter;           // beats per bar for rows without a meter column
    std::string clips_dir;              // as `segment --clips`, one folder per item: DIR/<id>/
};

// <id>.beats.json: the `choreoseg beats` JSON (with "check_bpm" when the item has one).
ItemKind beats_kind(const KindOptions& options);

// <id>.segments.json: the `choreoseg segment` JSON, its grid carrying "check_bpm" when the
// item has one; P/R/F1 against the item's truth file on the audio timeline.
ItemKind segments_kind(const KindOptions& options);

ItemKind make_item_kind(BatchMode mode, const KindOptions& options);

}  // namespace choreoseg::cli::batch
