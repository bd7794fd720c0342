// SPDX-License-Identifier: GPL-3.0-or-later
// Per-frame body features the detectors read: elbow angles and their difference (Okada et
// al. 4.2), foot speed / acceleration / height (4.3), and weight effort (Shiratori et al. 2004).
#pragma once

#include <Eigen/Core>

#include "choreoseg/motion/body_map.h"
#include "choreoseg/motion/candidates.h"
#include "choreoseg/motion/motion.h"
#include "choreoseg/motion/shape_track.h"

namespace choreoseg::motion {

struct FeatureParams {
    // Moving-average window applied to positions before differentiating: mocap markers
    // jitter by a few millimetres per frame, which at 120 fps is a large speed.
    double smoothing_s = 0.05;
    // The floor under frame f is this quantile of the lowest foot point within floor_window_s
    // either side, not its minimum, so a few glitched frames cannot sink it; local, because
    // capture volumes are not level (the Dance-with-Melody takes travel across a floor whose
    // height drifts by about 10 cm).
    double floor_quantile = 0.05;
    double floor_window_s = 2.0;
};

struct FootTrack {
    Eigen::VectorXd speed;   // source units / s: the slowest of the foot's points (ankle, toe, heel)
    Eigen::VectorXd accel;   // source units / s^2: d(speed)/dt, positive when the foot speeds up
    Eigen::VectorXd height;  // source units above the local floor: the lowest foot point
};

struct MotionFeatures {
    double fps = 30.0;
    Eigen::VectorXd elbow_left_deg;   // interior angle at the elbow: 180 = arm straight
    Eigen::VectorXd elbow_right_deg;
    Eigen::VectorXd theta_dif_deg;    // |theta_R - theta_L| (the paper's eq. 1)
    FootTrack left_foot;
    FootTrack right_foot;
    // Sum over the body's main bones (upper arms, forearms, thighs, shins, feet, torso, the
    // shoulder and hip lines) of the bone's angular speed, rad/s. Computed from positions, so
    // it is the same for BVH and position-only input.
    Eigen::VectorXd weight_effort;
    Eigen::VectorXd floor;  // per frame: up coordinate (times up_sign) of the local floor, source units
    ShapeTrack shape;         // root-relative, heading-free joint positions (body_shape_track)

    std::size_t frame_count() const { return static_cast<std::size_t>(theta_dif_deg.size()); }
};

MotionFeatures compute_features(const Motion& motion, const BodyMap& map, const FeatureParams& params = {});

// Interior angle at `elbow` between the upper arm and the forearm, degrees, per frame.
Eigen::VectorXd elbow_angle_deg(const Motion& motion, std::size_t shoulder, std::size_t elbow, std::size_t wrist);

}  // namespace choreoseg::motion
