// SPDX-License-Identifier: GPL-3.0-or-later
// A small BVH reader and forward kinematics, written for the tests alone, so the
// generator's claims are checked against the file as written and not against its own maths.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace choreoseg::gen::test {

struct FkJoint {
    std::string name;
    int parent = -1;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    std::vector<std::string> channels;
};

struct FkTake {
    std::vector<FkJoint> joints;
    double frame_time_s = 0.0;
    std::vector<std::vector<double>> frames;

    int index(const std::string& name) const;
    // World positions of every joint at a frame.
    std::vector<Eigen::Vector3d> positions(std::size_t frame) const;
};

// Parses BVH text; throws std::runtime_error on anything unexpected.
FkTake parse_bvh(const std::string& text);

}  // namespace choreoseg::gen::test
