// SPDX-License-Identifier: GPL-3.0-or-later
#include "segment_params_cli.h"

namespace choreoseg::cli {

namespace {

using SP = fusion::SegmentParams;

// Help order. Each reason is the short form of the member's comment in segment_params.h.
const ParamRow<SP> kSegmentParamRows[] = {
    {"snap-window-beats", "snap_window_beats", "beats", [](SP& p) -> ParamField { return &p.snap_window_beats; },
     {0.0, 0.5}, "A beat within +-this many beats pulls a candidate in", kSnappingMethods},
    {"footstep-interval-tolerance-beats", "footstep_interval_tolerance_beats", "beats",
     [](SP& p) -> ParamField { return &p.footstep_interval_tolerance_beats; }, kZeroOrMore,
     "Footstep intervals this close (beats) count as equal", kFootstepRuleMethods},
    {"footstep-min-equal-intervals", "footstep_min_equal_intervals", "intervals",
     [](SP& p) -> ParamField { return &p.footstep_min_equal_intervals; }, {2, 64},
     "Equal intervals that make one primitive", kFootstepRuleMethods},
    {"footstep-stretch-includes-first-step", "footstep_stretch_includes_first_step", "switch",
     [](SP& p) -> ParamField { return &p.footstep_stretch_includes_first_step; }, kAnySwitch,
     "A stretch of equal steps starts one interval before its first landing", kFootstepRuleMethods},
    {"min-segment-beats", "min_segment_beats", "beats", [](SP& p) -> ParamField { return &p.min_segment_beats; },
     kZeroOrMore, "okada: of two boundaries closer than this, keep the better supported (0 = off)", kOkadaAdditions},
    {"merge-window-beats", "merge_window_beats", "beats", [](SP& p) -> ParamField { return &p.merge_window_beats; },
     kZeroOrMore, "okada: cues this close to an 8-count merge into it (0 = off)", kOkadaAdditions},
    {"downbeat-window-beats", "downbeat_window_beats", "beats",
     [](SP& p) -> ParamField { return &p.downbeat_window_beats; }, kZeroOrMore,
     "okada: cues this close to a downbeat move onto it (0 = off)", kOkadaAdditions},
    {"drop-unsnapped-footsteps", "drop_unsnapped_footsteps", "switch",
     [](SP& p) -> ParamField { return &p.drop_unsnapped_footsteps; }, kAnySwitch,
     "okada: drop footstep boundaries that found no beat, for whole-beat segments", kOkadaAdditions},
    {"min-cues", "min_cues", "cues", [](SP& p) -> ParamField { return &p.min_cues; }, {1, 2},
     "okada: cues (symmetry, footstep) a boundary off the 8-counts needs", kOkadaAdditions},
    {"off-bar-min-cues", "off_bar_min_cues", "cues", [](SP& p) -> ParamField { return &p.off_bar_min_cues; }, {1, 2},
     "okada: cues a boundary off the bar lines (neither 8-count nor downbeat) needs", kOkadaAdditions},
    {"repetition-threshold", "repetition_threshold", "change (0-1)",
     [](SP& p) -> ParamField { return &p.repetition_threshold; }, kZeroOrMore,
     "okada: repetition change (0-1) that makes a bar line a boundary (> 1 = off)", kOkadaAdditions},
    {"repetition-gates-cues", "repetition_gates_cues", "switch",
     [](SP& p) -> ParamField { return &p.repetition_gates_cues; }, kAnySwitch,
     "okada: symmetry/footstep boundaries off the 8-counts need the repetition change too", kOkadaAdditions},
    {"learned-decision", "learned_decision", "switch", [](SP& p) -> ParamField { return &p.learned_decision; },
     kAnySwitch, "okada: decide boundaries with the fitted model (off: the hand-set rules)", kOkadaAdditions},
    {"min-confidence", "min_confidence", "probability", [](SP& p) -> ParamField { return &p.min_confidence; },
     {-1.0, 1.0}, "okada: a boundary needs at least this probability (0-1; < 0: the model's threshold)", kOkadaAdditions},
    {"boundaries", "boundaries", "boundaries", [](SP& p) -> ParamField { return &p.boundaries; }, kZeroOrMore,
     "okada: aim for this many boundaries instead of a confidence threshold (0 = off)", kOkadaAdditions},
    {"repetition-similarity-width", "repetition_similarity_width", "median beat distances",
     [](SP& p) -> ParamField { return &p.repetition.similarity_width; }, kAboveZero,
     "Width of beat similarity, as a fraction of the take's median beat distance", kOkadaAdditions},
    {"repetition-min-lag-beats", "repetition_min_lag_beats", "beats",
     [](SP& p) -> ParamField { return &p.repetition.min_lag_beats; }, {1.0, 1024.0},
     "A repeat lies at least this many beats away", kOkadaAdditions},
    {"repetition-samples-per-beat", "repetition_samples_per_beat", "poses per beat",
     [](SP& p) -> ParamField { return &p.repetition.samples_per_beat; }, {1, 32},
     "Poses sampled per beat to compare beats", kOkadaAdditions},
};

const ParamTable<SP> kSegmentParamTable{
    "Segmentation (`segment`, `report`, `plot`, `batch segments`)",
    "The tunables of the segmentation methods (fusion/include/choreoseg/fusion/segment_params.h). "
    "`okada:` rows are our additions to the paper; `--method okada-paper` replaces them with the paper's values.",
    kSegmentParamRows};

}  // namespace

const ParamTable<fusion::SegmentParams>& segment_param_table() { return kSegmentParamTable; }

bool method_reads(const fusion::MethodInfo& method, SegmentParamReader reader) {
    switch (reader) {
        case kEveryMethod:
            return true;
        case kSnappingMethods:
            return method.snaps;
        case kFootstepRuleMethods:
            return method.footstep_rule;
        case kOkadaAdditions:
            return method.okada_additions;
    }
    return true;
}

void add_segment_param_options(CLI::App* cmd, fusion::SegmentParams& p) {
    add_param_options(cmd, kSegmentParamTable, p);
}

nlohmann::json segment_params_json(const fusion::SegmentParams& p) {
    nlohmann::json j = param_json(kSegmentParamTable, p);
    j["min_confidence"] = p.min_confidence >= 0.0 ? p.min_confidence : p.boundary_model.threshold;
    j["boundary_model"] = p.boundary_model.name;
    j["boundary_decoder"] = p.boundary_model.whole_take ? "whole_take" : "left_to_right";
    return j;
}

}  // namespace choreoseg::cli
