// SPDX-License-Identifier: GPL-3.0-or-later
// A second, deliberately naive forward-kinematics implementation for the tests: 4x4 affine
// transforms from Eigen::AngleAxis, recomputed from the root for every joint. It shares no
// code with motion/src/forward_kinematics.cpp.
#pragma once

#include <Eigen/Geometry>

#include "choreoseg/motion/bvh_document.h"

namespace choreoseg::test {

inline Eigen::Affine3d reference_local(const motion::BvhDocument& d, std::size_t joint, Eigen::Index frame) {
    std::size_t col = 0;
    for (std::size_t j = 0; j < joint; ++j) col += d.joints[j].channels.size();
    Eigen::Vector3d t = d.joints[joint].offset;
    Eigen::Affine3d rot = Eigen::Affine3d::Identity();
    for (std::size_t c = 0; c < d.joints[joint].channels.size(); ++c) {
        const double v = d.frames(frame, static_cast<Eigen::Index>(col + c));
        switch (d.joints[joint].channels[c]) {
            case motion::Channel::Xposition: t.x() = v; break;
            case motion::Channel::Yposition: t.y() = v; break;
            case motion::Channel::Zposition: t.z() = v; break;
            case motion::Channel::Xrotation: rot = rot * Eigen::AngleAxisd(v * M_PI / 180.0, Eigen::Vector3d::UnitX()); break;
            case motion::Channel::Yrotation: rot = rot * Eigen::AngleAxisd(v * M_PI / 180.0, Eigen::Vector3d::UnitY()); break;
            case motion::Channel::Zrotation: rot = rot * Eigen::AngleAxisd(v * M_PI / 180.0, Eigen::Vector3d::UnitZ()); break;
        }
    }
    return Eigen::Translation3d(t) * rot;
}

inline Eigen::Vector3d reference_position(const motion::BvhDocument& d, std::size_t joint, Eigen::Index frame) {
    Eigen::Affine3d world = Eigen::Affine3d::Identity();
    std::vector<std::size_t> chain;
    for (int j = static_cast<int>(joint); j >= 0; j = d.joints[static_cast<std::size_t>(j)].parent)
        chain.push_back(static_cast<std::size_t>(j));
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) world = world * reference_local(d, *it, frame);
    return world.translation();
}

}  // namespace choreoseg::test
