// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/shape_track.h"

#include <cmath>
#include <vector>

namespace choreoseg::motion {

ShapeTrack body_shape_track(const Motion& motion, const BodyMap& map) {
    ShapeTrack out;
    out.fps = motion.fps;
    std::vector<std::size_t> joints;
    for (std::size_t r = 0; r < kRoleCount; ++r)
        if (auto j = map.joints[r]) joints.push_back(*j);
    const auto n = static_cast<Eigen::Index>(motion.frame_count());
    out.positions.resize(n, static_cast<Eigen::Index>(3 * joints.size()));
    const auto up = static_cast<Eigen::Index>(map.up_axis);
    const Eigen::Index h1 = (up + 1) % 3, h2 = (up + 2) % 3;  // the floor plane
    const double scale = map.height > 0.0 ? 1.0 / map.height : 1.0;
    const std::size_t lhip = map.at(Role::LeftHip), rhip = map.at(Role::RightHip);
    for (Eigen::Index f = 0; f < n; ++f) {
        const auto fi = static_cast<std::size_t>(f);
        const Eigen::Vector3d hips = motion.position(fi, rhip) - motion.position(fi, lhip);
        const double heading = std::atan2(hips[h2], hips[h1]);
        const double c = std::cos(-heading), s = std::sin(-heading);
        // The centroid of the mapped joints, not the root joint: relative to the pelvis, the
        // pelvis itself would never move, and hip action (a rumba's Cuban motion) is a move.
        Eigen::Vector3d origin = Eigen::Vector3d::Zero();
        for (std::size_t j : joints) origin += motion.position(fi, j);
        origin /= static_cast<double>(joints.size());
        for (std::size_t k = 0; k < joints.size(); ++k) {
            const Eigen::Vector3d p = (motion.position(fi, joints[k]) - origin) * scale;
            Eigen::Vector3d q = p;
            q[h1] = c * p[h1] - s * p[h2];
            q[h2] = s * p[h1] + c * p[h2];
            out.positions.block<1, 3>(f, static_cast<Eigen::Index>(3 * k)) = q.cast<float>().transpose();
        }
    }
    return out;
}

}  // namespace choreoseg::motion
