// SPDX-License-Identifier: GPL-3.0-or-later
// How far apart two postures are once place and facing are taken out: what a join between
// two clips costs (the end of one against the start of the next).
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "choreoseg/motion/motion.h"

namespace choreoseg::motion {

// A posture at one instant, in body heights, relative to the point on the floor under the
// root and turned so the root's heading is zero; velocities in body heights per beat (so a
// posture compares alike at any tempo the clip is later retimed to).
struct PoseFeature {
    Eigen::MatrixX3d positions;   // joints x 3
    Eigen::MatrixX3d velocities;  // joints x 3
};

struct PoseFeatureSpec {
    std::size_t root = 0;
    Eigen::Vector3d up = Eigen::Vector3d::UnitY();
    double height = 1.0;          // body height, source units
    double beat_period_s = 0.5;   // of the clip's own music around that instant
    double velocity_window_s = 0.05;  // velocities are central differences over this span
};

// Joint positions at a fractional time (linear between frames, clamped to the take).
Eigen::MatrixX3d positions_at(const Motion& m, double time_s);

// Velocities are central differences: at a cut the take goes on either side, so the end of
// one primitive and the start of the one that followed it in the take match exactly.
PoseFeature pose_feature(const Motion& m, double time_s, double heading_rad, const PoseFeatureSpec& spec);

// Root-mean-square over joints of the position difference, body heights.
double pose_distance_h(const PoseFeature& a, const PoseFeature& b);
// Root-mean-square over joints of the velocity difference, body heights per beat.
double velocity_mismatch_h_per_beat(const PoseFeature& a, const PoseFeature& b);

}  // namespace choreoseg::motion
