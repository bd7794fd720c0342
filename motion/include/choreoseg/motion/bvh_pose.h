// SPDX-License-Identifier: GPL-3.0-or-later
// A BVH frame as rotations: one quaternion per joint (its CHANNELS composed in file order)
// and one local translation (the OFFSET with its position channels substituted), so frames
// can be interpolated and blended; and back to channel values in the joint's own order.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "choreoseg/motion/bvh_document.h"

namespace choreoseg::motion {

struct BvhPose {
    std::vector<Eigen::Quaterniond> rotations;  // per joint, local (relative to its parent)
    std::vector<Eigen::Vector3d> translations;  // per joint, local; the root's is its world position
};

// Thrown for a skeleton whose rotations cannot be written back exactly: a joint with 1, 2 or
// repeated rotation axes (any rotation cannot be expressed in them).
class UnsupportedChannelsError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Converts between a document's channel rows and poses. Rotations compose exactly as
// forward_kinematics does (R = R1 * R2 * R3 for "CHANNELS ... R1 R2 R3").
class BvhPoseCodec {
public:
    // Throws UnsupportedChannelsError naming the joint when a joint has rotation channels that
    // are not exactly three distinct axes.
    explicit BvhPoseCodec(const BvhDocument& doc);

    BvhPose decode(const BvhDocument& doc, std::size_t frame) const;
    // Channel values for `pose`. Of the Euler angles that give each rotation, takes those
    // nearest to `reference` (the previous written frame, when given) so angles do not wrap
    // or flip between frames; without one, the angles nearest zero.
    Eigen::RowVectorXd encode(const BvhPose& pose, const Eigen::RowVectorXd* reference = nullptr) const;

    std::size_t joint_count() const { return joints_.size(); }

private:
    struct JointLayout {
        std::size_t first_column = 0;
        Eigen::Vector3d offset = Eigen::Vector3d::Zero();
        std::vector<std::pair<std::size_t, int>> positions;  // (column, axis)
        std::vector<std::pair<std::size_t, int>> rotations;  // (column, axis), in order
    };
    std::vector<JointLayout> joints_;
    std::size_t channel_count_ = 0;
};

// The rotation a sequence of axis rotations (degrees, composed left to right) makes.
Eigen::Quaterniond compose_rotations(const int* axes, const double* degrees, std::size_t count);

// Euler angles (degrees) about three distinct axes, R = R(a0) R(a1) R(a2), nearest to
// `reference_deg` modulo 360 among the two solutions.
Eigen::Vector3d decompose_rotation(const Eigen::Quaterniond& q, const int axes[3], const Eigen::Vector3d& reference_deg);

}  // namespace choreoseg::motion
