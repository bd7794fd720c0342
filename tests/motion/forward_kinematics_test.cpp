// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/forward_kinematics.h"

#include <gtest/gtest.h>

#include "choreoseg/motion/bvh_reader.h"
#include "reference_fk.h"

using namespace choreoseg::motion;

namespace {
BvhDocument chain(std::vector<Channel> root_channels, std::vector<Channel> child_channels) {
    BvhDocument d;
    BvhJoint root;
    root.name = "root";
    root.channels = std::move(root_channels);
    BvhJoint child;
    child.name = "child";
    child.parent = 0;
    child.offset = {1, 0, 0};
    child.channels = std::move(child_channels);
    BvhJoint tip;
    tip.name = "tip";
    tip.parent = 1;
    tip.offset = {0, 2, 0};
    d.joints = {root, child, tip};
    return d;
}
}  // namespace

// Worked by hand: root at (1,2,3) turned 90 deg about Z; the child 1 along the root's X
// lands at (1,2,3) + Rz(90)(1,0,0) = (1,3,3); the child turns 90 deg about X, so the tip
// 2 along its Y goes to Rz(90) Rx(90) (0,2,0) = Rz(90) (0,0,2) = (0,0,2): (1,3,5).
TEST(ForwardKinematics, MatchesAHandWorkedFrame) {
    BvhDocument d = chain({Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Zrotation},
                          {Channel::Xrotation});
    d.frames.resize(1, 5);
    d.frames << 1, 2, 3, 90, 90;
    const Motion m = forward_kinematics(d);
    ASSERT_EQ(m.joint_count(), 3u);
    EXPECT_TRUE(m.position(0, 0).isApprox(Eigen::Vector3d(1, 2, 3), 1e-12));
    EXPECT_TRUE(m.position(0, 1).isApprox(Eigen::Vector3d(1, 3, 3), 1e-12)) << m.position(0, 1).transpose();
    EXPECT_TRUE(m.position(0, 2).isApprox(Eigen::Vector3d(1, 3, 5), 1e-12)) << m.position(0, 2).transpose();
    EXPECT_EQ(m.parents, (std::vector<int>{-1, 0, 1}));
}

// Rotation order matters: Z then X differs from X then Z, and each must match its own order.
TEST(ForwardKinematics, HonoursTheChannelOrderExactly) {
    const std::vector<std::vector<Channel>> orders = {
        {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation},
        {Channel::Xrotation, Channel::Yrotation, Channel::Zrotation},
        {Channel::Yrotation, Channel::Xrotation, Channel::Zrotation},
        {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation}};
    std::vector<Eigen::Vector3d> tips;
    for (const auto& order : orders) {
        BvhDocument d = chain(order, order);
        d.frames.resize(1, 6);
        d.frames << 30, -50, 70, 10, 80, -20;
        const Motion m = forward_kinematics(d);
        for (std::size_t j = 0; j < 3; ++j)
            EXPECT_TRUE(m.position(0, j).isApprox(choreoseg::test::reference_position(d, j, 0), 1e-12));
        tips.push_back(m.position(0, 2));
    }
    for (std::size_t i = 1; i < tips.size(); ++i) EXPECT_GT((tips[i] - tips[0]).norm(), 0.1);
}

// Mixamo writes each joint's offset into its own position channels: they replace the OFFSET.
TEST(ForwardKinematics, PositionChannelsReplaceTheOffset) {
    BvhDocument d = chain({Channel::Xposition, Channel::Yposition, Channel::Zposition},
                          {Channel::Xposition, Channel::Yposition, Channel::Zposition});
    d.frames.resize(2, 6);
    d.frames << 0, 0, 0, 1, 0, 0,  //
        5, 0, 0, 1.5, 0, 0;  // the child's bone stretches: still read as local
    const Motion m = forward_kinematics(d);
    EXPECT_TRUE(m.position(0, 1).isApprox(Eigen::Vector3d(1, 0, 0)));
    EXPECT_TRUE(m.position(1, 1).isApprox(Eigen::Vector3d(6.5, 0, 0)));
    EXPECT_TRUE(m.position(1, 2).isApprox(Eigen::Vector3d(6.5, 2, 0)));
}

// Some ASF conversions write world positions into non-root position channels; frame 0's
// bone lengths tell which reading the file uses.
TEST(ForwardKinematics, DetectsWorldPositionChannelsByBoneLength) {
    BvhDocument d = chain({Channel::Xposition, Channel::Yposition, Channel::Zposition},
                          {Channel::Xposition, Channel::Yposition, Channel::Zposition});
    d.frames.resize(2, 6);
    d.frames << 40, -50, 30, 41, -50, 30,  // child 1 away from the root in world terms
        42, -50, 30, 43, -50.1, 30;
    const Motion m = forward_kinematics(d);
    EXPECT_TRUE(m.position(0, 1).isApprox(Eigen::Vector3d(41, -50, 30)));
    EXPECT_TRUE(m.position(1, 1).isApprox(Eigen::Vector3d(43, -50.1, 30)));
    EXPECT_TRUE(m.position(1, 2).isApprox(Eigen::Vector3d(43, -48.1, 30)));
}

TEST(ForwardKinematics, EmptyMotionHasNoFrames) {
    BvhDocument d = chain({Channel::Zrotation}, {});
    d.frames.resize(0, 1);
    const Motion m = forward_kinematics(d);
    EXPECT_EQ(m.frame_count(), 0u);
    EXPECT_EQ(m.joint_count(), 3u);
}
