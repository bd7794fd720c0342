// SPDX-License-Identifier: GPL-3.0-or-later
// Footwork: when each foot lifts and lands, and where the ankle is in between. Feet
// alternate; a landing falls exactly on a beat.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "gen/choreography.h"

namespace choreoseg::gen {

enum class Foot { left, right };
const char* foot_joint_name(Foot f);

struct Step {
    Foot foot = Foot::left;
    int beat = 0;         // dance beat of the landing
    double lift_s = 0.0;  // mocap time the foot leaves the floor
    double land_s = 0.0;  // mocap time it is flat on the floor again (the footfall)
};

struct FootworkParams {
    double lift_height_cm = 12.0;
    double lift_forward_cm = 4.0;  // the knee brings the foot a little forward mid-swing
    double max_swing_s = 0.4;      // a real step's swing lasts a few tenths of a second
    double swing_fraction =
        0.6;  // of the time between footfalls, so both feet share the floor a while
    double stance_half_width_cm = 10.0;
    double hip_sway_cm = 2.5;  // pelvis shifts over the supporting foot during a swing
};

// Steps of a choreography; `beat_s` are the mocap times of the dance beats (0..total_beats).
std::vector<Step> plan_steps(const Choreography& c, const std::vector<double>& beat_s,
                             const FootworkParams& p);

// Ankle position (world, cm) of `foot` at mocap time t, and the pelvis sideways sway (cm).
Eigen::Vector3d ankle_position(const std::vector<Step>& steps, Foot foot, double t,
                               const FootworkParams& p, double ankle_height_cm);
double hip_sway(const std::vector<Step>& steps, double t, const FootworkParams& p);

}  // namespace choreoseg::gen
