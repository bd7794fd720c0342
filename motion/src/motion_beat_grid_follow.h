// SPDX-License-Identifier: GPL-3.0-or-later
// Beats that follow the dancer. The motion grid's tempo and phase come from the whole danced
// part; a take whose tempo wanders, or whose frames were resampled unevenly (frames inserted
// between units), drifts against one constant grid by up to a beat. The follower measures the
// beat phase again in a window around each beat of that grid, by the same rule as the global
// phase (the same component of the same signal, the same constant after its peak), and moves
// the beat there.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace choreoseg::motion {

// How a beat is found from a periodic component of the phase signal.
struct BeatPhaseRule {
    // The component's rate in beats: 1 = the beat itself, 1/3 = the bar of a waltz.
    double cycles_per_beat = 1.0;
    // Beats sit this many beats after the component's peak (modulo one beat).
    double after_peak_beats = 0.5;
};

// signal: one value per frame (weight effort), frames [first, last] danced. grid: the constant
// grid's beats (mocap seconds), sorted, period_s apart. Each beat is moved to where the rule puts
// the nearest beat inside a Hann window of +-half_window_beats around it; the moves are unwrapped
// from the middle of the take outward (a drift past half a beat keeps counting, it does not
// fold back) and a window holding less than one period of danced frames keeps its neighbour's.
// Returns the moved beats, sorted (same count as grid).
std::vector<double> follow_beats(const Eigen::VectorXd& signal, double fps, Eigen::Index first, Eigen::Index last,
                                 const std::vector<double>& grid, double period_s, const BeatPhaseRule& rule,
                                 double half_window_beats);

}  // namespace choreoseg::motion
