// SPDX-License-Identifier: GPL-3.0-or-later
#include "gen/footwork.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace choreoseg::gen {

namespace {
// sin^2: 0 with zero slope at both ends of the swing, so the foot touches down softly
// and is still from the first contact frame on.
double swing_shape(double u) {
    const double s = std::sin(std::numbers::pi * u);
    return s * s;
}
}  // namespace

const char* foot_joint_name(Foot f) { return f == Foot::left ? "LeftFoot" : "RightFoot"; }

std::vector<Step> plan_steps(const Choreography& c, const std::vector<double>& beat_s,
                             const FootworkParams& p) {
    std::vector<Step> steps;
    Foot next = Foot::left;
    for (const Primitive& prim : c.primitives) {
        if (prim.step_interval <= 0) continue;
        for (int b = prim.start_beat + prim.step_interval; b <= prim.start_beat + prim.beats;
             b += prim.step_interval) {
            const double land = beat_s[static_cast<std::size_t>(b)];
            const double gap = land - beat_s[static_cast<std::size_t>(b - prim.step_interval)];
            const double swing = std::min(p.max_swing_s, p.swing_fraction * gap);
            steps.push_back({next, b, land - swing, land});
            next = next == Foot::left ? Foot::right : Foot::left;
        }
    }
    return steps;
}

Eigen::Vector3d ankle_position(const std::vector<Step>& steps, Foot foot, double t,
                               const FootworkParams& p, double ankle_height_cm) {
    const double side = foot == Foot::left ? 1.0 : -1.0;
    Eigen::Vector3d pos(side * p.stance_half_width_cm, ankle_height_cm, 0.0);
    for (const Step& s : steps) {
        if (s.foot != foot || t <= s.lift_s || t >= s.land_s) continue;
        const double u = swing_shape((t - s.lift_s) / (s.land_s - s.lift_s));
        pos.y() += p.lift_height_cm * u;
        pos.z() += p.lift_forward_cm * u;
    }
    return pos;
}

double hip_sway(const std::vector<Step>& steps, double t, const FootworkParams& p) {
    for (const Step& s : steps) {
        if (t <= s.lift_s || t >= s.land_s) continue;
        // Weight goes over the other foot.
        const double towards = s.foot == Foot::left ? -1.0 : 1.0;
        return towards * p.hip_sway_cm * swing_shape((t - s.lift_s) / (s.land_s - s.lift_s));
    }
    return 0.0;
}

}  // namespace choreoseg::gen
