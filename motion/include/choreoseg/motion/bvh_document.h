// SPDX-License-Identifier: GPL-3.0-or-later
// A BVH file as it is written: the joint hierarchy with its channels, and the raw
// per-frame channel values. Forward kinematics turns it into a Motion.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace choreoseg::motion {

enum class Channel { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

const char* channel_name(Channel c);

struct BvhJoint {
    std::string name;
    int parent = -1;  // index into BvhDocument::joints; -1 for a ROOT
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    std::vector<Channel> channels;  // in file order; rotations apply in this order
    bool has_end_site = false;
    Eigen::Vector3d end_site = Eigen::Vector3d::Zero();
};

struct BvhDocument {
    std::vector<BvhJoint> joints;  // depth-first, in file order; a parent precedes its children
    double frame_time_s = 1.0 / 30.0;
    // frames x total channel count, channels laid out joint by joint in file order.
    Eigen::MatrixXd frames;

    std::size_t channel_count() const;
    // Column of the first channel of each joint in `frames`.
    std::vector<std::size_t> channel_offsets() const;
    double fps() const { return 1.0 / frame_time_s; }
};

}  // namespace choreoseg::motion
