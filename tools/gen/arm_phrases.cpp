// SPDX-License-Identifier: GPL-3.0-or-later
#include "gen/arm_phrases.h"

#include <cmath>
#include <numbers>

#include "gen/smooth_bump.h"

namespace choreoseg::gen {

namespace {

ArmAngles rest() { return {}; }
// Sideways raise over a 4-beat cycle.
ArmAngles raise(double s) { return {10.0 + 140.0 * s, 5.0, 15.0 + 50.0 * s}; }
// Elbow pump over a 2-beat cycle: forearm comes up hard.
ArmAngles pump(double s) { return {10.0 + 20.0 * s, 5.0 + 45.0 * s, 15.0 + 95.0 * s}; }
// Forward reach over a 4-beat cycle.
ArmAngles reach(double s) { return {10.0 + 10.0 * s, 5.0 + 80.0 * s, 15.0 + 30.0 * s}; }
}  // namespace

ArmsPose arms_pose(ArmPhrase phrase, double b) {
    const double s4 = bump(b / 4.0);
    const double s2 = bump(b / 2.0);
    switch (phrase) {
        case ArmPhrase::rest:
            return {rest(), rest()};
        case ArmPhrase::sym_raise:
            return {raise(s4), raise(s4)};
        case ArmPhrase::sym_pump:
            return {pump(s2), pump(s2)};
        case ArmPhrase::sym_reach:
            return {reach(s4), reach(s4)};
        case ArmPhrase::left_raise:
            return {raise(s4), rest()};
        case ArmPhrase::right_pump:
            return {rest(), pump(s2)};
        case ArmPhrase::contrast:
            return {raise(s4), pump(s2)};
        case ArmPhrase::alternate_pump: {
            const double in_cycle = std::fmod(b, 4.0);
            if (in_cycle < 2.0) return {pump(bump(in_cycle / 2.0)), rest()};
            return {rest(), pump(bump((in_cycle - 2.0) / 2.0))};
        }
    }
    return {rest(), rest()};
}

ArmRotations arm_rotations(const ArmAngles& a, bool left) {
    // Left arm at zero rotation points along +X; abduct in the frontal plane, then swing forward.
    const Eigen::Matrix3d upper = rot_x_deg(-a.forward_deg) * rot_z_deg(a.abduct_deg - 90.0);
    // The elbow hinges about the upper arm's own Y axis; negative brings the forearm forward.
    const Eigen::Matrix3d fore = rot_y_deg(-a.elbow_deg);
    if (left) return {euler_zxy(upper), euler_zxy(fore)};
    return {euler_zxy(mirror_x(upper)), euler_zxy(mirror_x(fore))};
}

}  // namespace choreoseg::gen
