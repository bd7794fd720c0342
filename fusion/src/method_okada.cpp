// SPDX-License-Identifier: GPL-3.0-or-later
// okada (and okada-paper, the same steps on the paper's values): 8-count starts, snapped
// symmetry switches and footsteps, the footstep-interval rule (paper 4.1-4.4), then our
// additions: the move onto downbeats, the repetition cue and the learned decision.
#include <algorithm>
#include <optional>

#include "choreoseg/fusion/boundary_features.h"
#include "choreoseg/fusion/boundary_model.h"
#include "choreoseg/fusion/repetition_cue.h"
#include "method_runs.h"
#include "method_steps.h"

namespace choreoseg::fusion {

namespace {
// The learned decision labels a bar line it accepted with the repetition cue as its reason when
// the change there reaches this: the hand-set rule's threshold, for output that reads alike.
constexpr double kRepetitionReasonMin = 0.35;

// Where a single cue at (time, beat) ends up after okada's move onto a bar line.
std::optional<std::size_t> moved_beat(const audio::BeatGrid& grid, double audio_time_s,
                                      std::optional<std::size_t> beat, const SegmentParams& p) {
    std::vector<Candidate> one{{audio_time_s, beat, {BoundarySource::Symmetry}}};
    move_to_downbeats(one, grid, p.downbeat_window_beats);
    return one.front().beat;
}

// The learned decision (boundary_model.h) over okada's refined cues `c`.
std::vector<Candidate> learned_decision(const audio::BeatGrid& grid, const motion::MotionCandidates& mc,
                                        const Timeline& tl, const SegmentParams& p,
                                        const std::vector<Candidate>& c,
                                        const std::vector<Candidate>& footsteps, Segmentation& out) {
    BoundaryEvidence ev;
    ev.cues = c;
    for (const auto& s : mc.symmetry) {
        const double t = tl.audio_time_s(s.frame);
        const auto b = snap_beat(grid, t, p.snap_window_beats);
        if (!b) continue;  // as okada drops it
        if (const auto m = moved_beat(grid, grid.beats[*b], b, p)) ev.symmetry.emplace_back(*m, s.theta_dif_deg);
    }
    std::vector<double> times;
    for (const Candidate& f : footsteps) times.push_back(f.audio_time_s);
    for (const auto& s : equal_interval_stretches(grid, times, p.footstep_interval_tolerance_beats,
                                                  p.footstep_min_equal_intervals,
                                                  p.footstep_stretch_includes_first_step)) {
        if (!s.starts_with_lift) continue;
        const auto b = snap_beat(grid, s.start_s, p.snap_window_beats);
        if (const auto m = moved_beat(grid, b ? grid.beats[*b] : s.start_s, b, p)) ev.stretch_start_beats.push_back(*m);
    }
    if (mc.shape.frame_count() >= 2) {
        ev.repetition = repetition_by_beat(grid, mc.shape, tl, p.repetition);
        out.repetition_change = ev.repetition;
    }
    out.candidates = boundary_candidates(grid, tl, mc.shape, ev);
    const std::size_t eight_count_origin = grid.eight_count_indices.empty() ? 0 : grid.eight_count_indices.front();
    decide_boundaries(out.candidates, p.boundary_model,
                      {p.min_confidence, p.boundaries, p.min_segment_beats, grid.meter, eight_count_origin});
    std::vector<Candidate> kept;
    for (const BoundaryCandidate& x : out.candidates) {
        if (!x.accepted) continue;
        Candidate k{x.audio_time_s, x.beat, x.sources};
        const double rep = x.features[static_cast<std::size_t>(BoundaryFeature::Repetition)];
        if (rep >= kRepetitionReasonMin && !has_source(k, BoundarySource::EightCount))
            k.sources.push_back(BoundarySource::Repetition);
        if (k.sources.empty()) k.sources.push_back(BoundarySource::BarLine);
        kept.push_back(std::move(k));
    }
    return kept;
}

// `out` receives the repetition cue's evidence per grid beat when it runs, and the learned
// decision's candidates.
std::vector<Candidate> okada_decision(const audio::BeatGrid& grid, const motion::MotionCandidates& mc,
                                      const Timeline& tl, const SegmentParams& p, Segmentation& out) {
    std::vector<double>& repetition_change = out.repetition_change;
    std::vector<Candidate> c = eight_count_candidates(grid);
    append_candidates(c, snap_candidates(grid, event_audio_times(mc.symmetry, tl), BoundarySource::Symmetry,
                              p.snap_window_beats, Unsnapped::Drop));
    const auto footsteps = refined_footsteps(grid, mc, tl, p);
    append_candidates(c, footsteps);
    c = merge_candidates(std::move(c));
    apply_footstep_interval_rule(c, grid, footsteps, p);
    move_to_downbeats(c, grid, p.downbeat_window_beats);
    if (p.drop_unsnapped_footsteps) std::erase_if(c, [](const Candidate& x) { return !x.beat; });
    if (p.learned_decision) return learned_decision(grid, mc, tl, p, c, footsteps, out);
    if (p.repetition_threshold <= 1.0 && mc.shape.frame_count() >= 2) {
        repetition_change = repetition_by_beat(grid, mc.shape, tl, p.repetition);
        apply_repetition_cue(c, grid, repetition_change, p.repetition_threshold, p.repetition_gates_cues);
    }
    if (p.min_cues > 1)
        std::erase_if(c, [&](const Candidate& x) {
            const bool eight = has_source(x, BoundarySource::EightCount);
            return !eight && static_cast<int>(x.sources.size()) < p.min_cues;
        });
    if (p.off_bar_min_cues > 1)
        std::erase_if(c, [&](const Candidate& x) {
            const bool eight = has_source(x, BoundarySource::EightCount);
            const bool bar_line =
                x.beat && std::binary_search(grid.downbeat_indices.begin(),
                                             grid.downbeat_indices.end(), *x.beat);
            return !eight && !bar_line && static_cast<int>(x.sources.size()) < p.off_bar_min_cues;
        });
    merge_into_eight_counts(c, grid, p.merge_window_beats);
    enforce_min_segment(c, grid, p.min_segment_beats);
    return c;
}
}  // namespace

std::vector<Candidate> run_okada(const MethodInput& in, Segmentation& out) {
    return okada_decision(in.grid, in.candidates, in.timeline, in.params, out);
}

}  // namespace choreoseg::fusion
