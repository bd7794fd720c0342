// SPDX-License-Identifier: GPL-3.0-or-later
// The segmentation methods: the paper's (with and without our additions) and the baselines.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "choreoseg/core/beat_grid.h"
#include "choreoseg/fusion/refiner.h"
#include "choreoseg/fusion/segment_params.h"
#include "choreoseg/fusion/segmentation.h"
#include "choreoseg/fusion/timeline.h"
#include "choreoseg/motion/candidates.h"

namespace choreoseg::fusion {

enum class Method {
    Okada,       // the paper's rules plus min_segment_beats (the default)
    OkadaPaper,  // sections 4.1-4.4 exactly
    Beats8,      // every 8-count start
    Beats4,      // every 4 beats (Kim et al. 2007, Fan et al. 2012)
    Symmetry,    // symmetry candidates alone, snapped (unsnappable ones dropped)
    Footsteps,   // footstep candidates alone, snapped, with the footstep-interval rule
    Shiratori,   // weight-effort minima snapped to beats (Shiratori et al. 2004)
};

// What a method decides from. Grid times are audio time, candidate frames mocap frames;
// the timeline joins them.
struct MethodInput {
    const audio::BeatGrid& grid;
    const motion::MotionCandidates& candidates;
    const Timeline& timeline;
    const SegmentParams& params;  // as applied (applied_params in segmenter.h)
};

// A method's decision: the boundaries it keeps, before segment() turns them into Boundary
// values and segments. It may leave its evidence in `out` (the learned decision's
// candidates, the repetition change per beat).
using MethodRun = std::vector<Candidate> (*)(const MethodInput& in, Segmentation& out);

// The table of methods: one entry each, in help order, and the one place a method is
// registered. Names, the --method values, the dispatch of segment() and the rules that refuse
// a tunable a method would ignore all read it.
struct MethodInfo {
    Method method;
    const char* name;        // the command-line spelling: "okada", "okada-paper", ...
    MethodRun run;           // the implementation (fusion/src/method_*.cpp)
    bool paper_values;       // runs with the paper's parameters (paper_params), whatever is given
    bool okada_additions;    // reads our additions' tunables (min_segment_beats, repetition, ...)
    bool footstep_rule;      // reads the footstep-interval rule's tunables
    bool snaps;              // snaps candidates to beats (snap_window_beats)
};
const std::vector<MethodInfo>& method_table();
const MethodInfo& method_info(Method m);

// The command-line spelling: "okada", "okada-paper", "beats8", ...
const char* method_name(Method m);
std::optional<Method> parse_method(std::string_view name);
const std::vector<Method>& all_methods();

}  // namespace choreoseg::fusion
