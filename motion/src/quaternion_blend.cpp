// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/quaternion_blend.h"

#include <algorithm>
#include <stdexcept>

namespace choreoseg::motion {

BvhPose blend_poses(const BvhPose& a, const BvhPose& b, double w) {
    if (a.rotations.size() != b.rotations.size() || a.translations.size() != b.translations.size())
        throw std::invalid_argument("blend_poses: poses of different skeletons");
    BvhPose out;
    out.rotations.resize(a.rotations.size());
    out.translations.resize(a.translations.size());
    for (std::size_t j = 0; j < a.rotations.size(); ++j) {
        // Eigen's slerp flips the sign of one end when needed, so it takes the short way round.
        out.rotations[j] = a.rotations[j].slerp(w, b.rotations[j]).normalized();
        out.translations[j] = (1.0 - w) * a.translations[j] + w * b.translations[j];
    }
    return out;
}

double smoothstep(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
}

}  // namespace choreoseg::motion
