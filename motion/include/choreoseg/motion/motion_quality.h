// SPDX-License-Identifier: GPL-3.0-or-later
// How good a (composed) dance looks, measured: does it move on the beat (the AIST++
// beat-alignment score), does it jump where clips are joined, do planted feet slide.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "choreoseg/motion/body_map.h"
#include "choreoseg/motion/candidates.h"
#include "choreoseg/motion/motion.h"

namespace choreoseg::motion {

struct BeatAlignmentParams {
    // Kinematic beats are local minima of the summed joint speed that are the lowest within
    // this distance either side: AIST++ uses argrelextrema order 10 at 60 fps.
    double beat_half_window_s = 10.0 / 60.0;
    // The Gaussian tolerance of the score: AIST++'s sigma = 3 frames at 60 fps.
    double sigma_s = 3.0 / 60.0;
};

// Times (s, mocap clock) of the kinematic beats: local minima of the sum over joints of the
// frame-to-frame joint speed (strictly lower than every other value within the window).
std::vector<double> kinematic_beats_s(const Motion& m, const BeatAlignmentParams& p = {});

// AIST++ (Li et al. 2021): the mean over motion beats of exp(-d^2 / (2 sigma^2)), d the
// distance to the nearest music beat. 0 when there is no motion beat or no music beat.
double beat_alignment_score(const std::vector<double>& motion_beats_s, const std::vector<double>& music_beats_s,
                            double sigma_s);

// Per step f -> f+1 (frame_count - 1 values): the largest displacement of any joint, source units.
Eigen::VectorXd frame_motion(const Motion& m);

// The largest joint step over the steps that start within `half_window_frames` of the frame
// nearest `time_s` (a teleport at a join shows up there), source units.
double joint_jump_at(const Eigen::VectorXd& steps, double fps, double time_s, std::size_t half_window_frames);

// The largest displacement of any joint, over the steps within `half_window_frames` of the
// frame nearest `time_s`, that is not motion: a step's excess over the mean of the steps either
// side of it (|d(s) - (d(s-1) + d(s+1)) / 2|). Smooth motion, however fast, leaves ~0; a
// teleport leaves the whole jump. Source units.
double joint_discontinuity_at(const Motion& m, double time_s, std::size_t half_window_frames);

// Mean speed along the floor of planted feet: for each contact, the foot's slowest point
// (ankle, toe, heel) moved along the floor frame to frame, source units per second. 0 without contacts.
double foot_sliding_per_s(const Motion& m, const BodyMap& map, const std::vector<ContactInterval>& contacts);

}  // namespace choreoseg::motion
