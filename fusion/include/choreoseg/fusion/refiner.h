// SPDX-License-Identifier: GPL-3.0-or-later
// Refinement of candidates with the musical beats (paper 4.4): snapping, the footstep-interval
// rule, and the one-count rule (our addition).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "choreoseg/core/beat_grid.h"
#include "choreoseg/fusion/boundary.h"
#include "choreoseg/fusion/timeline.h"

namespace choreoseg::fusion {

// A candidate boundary on the audio timeline, before it becomes a Boundary.
struct Candidate {
    double audio_time_s = 0.0;
    std::optional<std::size_t> beat;  // grid beat it sits on, if any
    std::vector<BoundarySource> sources;
};

// The beat within +-window_beats (in local beat periods) of t, nearest first; nullopt if none.
std::optional<std::size_t> snap_beat(const audio::BeatGrid& grid, double audio_time_s,
                                     double window_beats);

enum class Unsnapped { Drop, Keep };

// Snaps each time to its beat; one that finds none is dropped or kept where it is.
std::vector<Candidate> snap_candidates(const audio::BeatGrid& grid,
                                       const std::vector<double>& audio_times_s,
                                       BoundarySource source, double window_beats,
                                       Unsnapped unsnapped);

// Footsteps whose consecutive intervals are equal: one primitive, spanning [start_s, end_s].
struct EqualIntervalStretch {
    double start_s = 0.0;          // where the primitive starts (see starts_with_lift)
    double end_s = 0.0;            // the last landing
    double first_landing_s = 0.0;  // the first landing of the run
    double interval_s = 0.0;       // the first interval of the run
    std::size_t intervals = 0;
    // Footstep candidates are landings, so the run's first step began one interval before its
    // first landing: the primitive starts there, unless that landing also ends the stretch before
    // (then it is the previous primitive's last step and the new one starts on it).
    bool starts_with_lift = false;
};

// Maximal runs of at least `min_intervals` consecutive intervals that each differ from the
// previous by at most tolerance_beats local beat periods (times sorted, audio time). With
// include_first_step the primitive takes in the step that lands first (start_s moves back one
// interval, see EqualIntervalStretch); without, it starts at the first landing.
std::vector<EqualIntervalStretch> equal_interval_stretches(
    const audio::BeatGrid& grid, const std::vector<double>& footstep_times_s,
    double tolerance_beats, int min_intervals, bool include_first_step = false);

// Removes every candidate strictly inside a stretch, except 8-count boundaries.
void remove_inside_stretches(std::vector<Candidate>& candidates,
                             const std::vector<EqualIntervalStretch>& stretches);

// Sorts by time and merges candidates on the same beat (or at the same time), joining sources.
std::vector<Candidate> merge_candidates(std::vector<Candidate> candidates);

// Merges symmetry/footstep candidates within window_beats of an 8-count start into it.
void merge_into_eight_counts(std::vector<Candidate>& candidates, const audio::BeatGrid& grid,
                             double window_beats);

// Moves each candidate within window_beats of a downbeat onto it (our addition: primitives
// start on bar lines). Then merges candidates that meet there.
void move_to_downbeats(std::vector<Candidate>& candidates, const audio::BeatGrid& grid,
                       double window_beats);

// Whether `s` is among the candidate's sources.
bool has_source(const Candidate& c, BoundarySource s);

// How strongly a candidate is supported: an 8-count start beats everything, then the number
// of cues that agree, then being on a beat.
int support(const Candidate& c);

// Of two consecutive candidates closer than min_beats, keeps the better supported one (the
// earlier on a tie: the paper's false detections were "one count later"). Sorted input.
void enforce_min_segment(std::vector<Candidate>& candidates, const audio::BeatGrid& grid,
                         double min_beats);

// Candidates (sorted, merged) inside the take become Boundaries.
std::vector<Boundary> to_boundaries(const std::vector<Candidate>& candidates,
                                    const Timeline& timeline);

}  // namespace choreoseg::fusion
