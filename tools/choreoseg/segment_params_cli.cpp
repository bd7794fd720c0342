// SPDX-License-Identifier: GPL-3.0-or-later
#include "segment_params_cli.h"
#include "number_checks.h"

namespace choreoseg::cli {

void add_segment_param_options(CLI::App* cmd, fusion::SegmentParams& p) {
    cmd->add_option("--snap-window-beats", p.snap_window_beats,
                    "A beat within +-this many beats pulls a candidate in")
        ->check(number_in(0.0, 0.5))
        ->capture_default_str();
    cmd->add_option("--footstep-interval-tolerance-beats", p.footstep_interval_tolerance_beats,
                    "Footstep intervals this close (beats) count as equal")
        ->check(non_negative_number())
        ->capture_default_str();
    cmd->add_option("--footstep-min-equal-intervals", p.footstep_min_equal_intervals,
                    "Equal intervals that make one primitive")
        ->check(number_in(2, 64))
        ->capture_default_str();
    cmd->add_option("--footstep-stretch-includes-first-step", p.footstep_stretch_includes_first_step,
                    "A stretch of equal steps starts one interval before its first landing")
        ->capture_default_str();
    cmd->add_option("--min-segment-beats", p.min_segment_beats,
                    "okada: of two boundaries closer than this, keep the better supported (0 = off)")
        ->check(non_negative_number())
        ->capture_default_str();
    cmd->add_option("--merge-window-beats", p.merge_window_beats,
                    "okada: cues this close to an 8-count merge into it (0 = off)")
        ->check(non_negative_number())
        ->capture_default_str();
    cmd->add_option("--downbeat-window-beats", p.downbeat_window_beats,
                    "okada: cues this close to a downbeat move onto it (0 = off)")
        ->check(non_negative_number())
        ->capture_default_str();
    cmd->add_option("--drop-unsnapped-footsteps", p.drop_unsnapped_footsteps,
                    "okada: drop footstep boundaries that found no beat, for whole-beat segments")
        ->capture_default_str();
    cmd->add_option("--min-cues", p.min_cues,
                    "okada: cues (symmetry, footstep) a boundary off the 8-counts needs")
        ->check(number_in(1, 2))
        ->capture_default_str();
    cmd->add_option("--off-bar-min-cues", p.off_bar_min_cues,
                    "okada: cues a boundary off the bar lines (neither 8-count nor downbeat) needs")
        ->check(number_in(1, 2))
        ->capture_default_str();
    cmd->add_option("--repetition-threshold", p.repetition_threshold,
                    "okada: repetition change (0-1) that makes a bar line a boundary (> 1 = off)")
        ->check(non_negative_number())
        ->capture_default_str();
    cmd->add_option("--repetition-gates-cues", p.repetition_gates_cues,
                    "okada: symmetry/footstep boundaries off the 8-counts need the repetition change too")
        ->capture_default_str();
    cmd->add_option("--learned-decision", p.learned_decision,
                    "okada: decide boundaries with the fitted model (false: the hand-set rules)")
        ->capture_default_str();
    cmd->add_option("--min-confidence", p.min_confidence,
                    "okada: a boundary needs at least this probability (0-1; < 0: the model's threshold)")
        ->check(CLI::Range(-1.0, 1.0))
        ->capture_default_str();
    cmd->add_option("--boundaries", p.boundaries,
                    "okada: aim for this many boundaries instead of a confidence threshold (0 = off)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_option("--repetition-similarity-width", p.repetition.similarity_width,
                    "Width of beat similarity, as a fraction of the take's median beat distance")
        ->check(positive_number())
        ->capture_default_str();
    cmd->add_option("--repetition-min-lag-beats", p.repetition.min_lag_beats,
                    "A repeat lies at least this many beats away")
        ->check(number_in(1.0, 1024.0))
        ->capture_default_str();
    cmd->add_option("--repetition-samples-per-beat", p.repetition.samples_per_beat,
                    "Poses sampled per beat to compare beats")
        ->check(number_in(1, 32))
        ->capture_default_str();
}

nlohmann::json segment_params_json(const fusion::SegmentParams& p) {
    return {{"snap_window_beats", p.snap_window_beats},
            {"footstep_interval_tolerance_beats", p.footstep_interval_tolerance_beats},
            {"footstep_min_equal_intervals", p.footstep_min_equal_intervals},
            {"footstep_stretch_includes_first_step", p.footstep_stretch_includes_first_step},
            {"min_segment_beats", p.min_segment_beats},
            {"merge_window_beats", p.merge_window_beats},
            {"downbeat_window_beats", p.downbeat_window_beats},
            {"drop_unsnapped_footsteps", p.drop_unsnapped_footsteps},
            {"min_cues", p.min_cues},
            {"off_bar_min_cues", p.off_bar_min_cues},
            {"repetition_threshold", p.repetition_threshold},
            {"repetition_gates_cues", p.repetition_gates_cues},
            {"repetition_similarity_width", p.repetition.similarity_width},
            {"repetition_min_lag_beats", p.repetition.min_lag_beats},
            {"repetition_samples_per_beat", p.repetition.samples_per_beat},
            {"learned_decision", p.learned_decision},
            {"min_confidence", p.min_confidence >= 0.0 ? p.min_confidence : p.boundary_model.threshold},
            {"boundaries", p.boundaries},
            {"boundary_model", p.boundary_model.name}};
}

}  // namespace choreoseg::cli
