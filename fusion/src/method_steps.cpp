// SPDX-License-Identifier: GPL-3.0-or-later
#include "method_steps.h"

namespace choreoseg::fusion {

std::vector<Candidate> eight_count_candidates(const audio::BeatGrid& grid) {
    std::vector<Candidate> out;
    for (std::size_t i : grid.eight_count_indices) out.push_back({grid.beats[i], i, {BoundarySource::EightCount}});
    return out;
}

std::vector<Candidate> refined_footsteps(const audio::BeatGrid& grid, const motion::MotionCandidates& mc,
                                         const Timeline& tl, const SegmentParams& p) {
    return merge_candidates(snap_candidates(grid, event_audio_times(mc.footsteps, tl), BoundarySource::Footstep,
                                            p.snap_window_beats, Unsnapped::Keep));
}

void apply_footstep_interval_rule(std::vector<Candidate>& c, const audio::BeatGrid& grid,
                                  const std::vector<Candidate>& footsteps, const SegmentParams& p) {
    std::vector<double> times;
    for (const Candidate& f : footsteps) times.push_back(f.audio_time_s);
    const auto stretches = equal_interval_stretches(grid, times, p.footstep_interval_tolerance_beats,
                                                    p.footstep_min_equal_intervals,
                                                    p.footstep_stretch_includes_first_step);
    std::vector<double> starts;
    for (const auto& s : stretches)
        if (s.starts_with_lift) starts.push_back(s.start_s);
    append_candidates(c, snap_candidates(grid, starts, BoundarySource::Footstep, p.snap_window_beats, Unsnapped::Keep));
    c = merge_candidates(std::move(c));
    remove_inside_stretches(c, stretches);
}

}  // namespace choreoseg::fusion
