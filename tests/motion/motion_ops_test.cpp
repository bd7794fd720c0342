// SPDX-License-Identifier: GPL-3.0-or-later
// The motion-only operations synth is made of: channels <-> quaternions, slerp blends, the
// beat-to-beat time warp, root alignment.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "choreoseg/motion/bvh_pose.h"
#include "choreoseg/motion/bvh_reader.h"
#include "choreoseg/motion/forward_kinematics.h"
#include "choreoseg/motion/quaternion_blend.h"
#include "choreoseg/motion/root_alignment.h"
#include "choreoseg/motion/time_warp.h"

namespace choreoseg::motion {
namespace {


// A two-joint BVH whose child rotates in `order`, with the given frames.
BvhDocument two_joints(const std::string& order, const std::vector<std::vector<double>>& frames) {
    std::string text = "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition " +
                       std::string("Zrotation Xrotation Yrotation\n JOINT Arm\n {\n  OFFSET 0 10 0\n  CHANNELS 3 ");
    for (char c : order) text += std::string(1, c) + "rotation ";
    text += "\n  End Site\n  {\n   OFFSET 5 0 0\n  }\n }\n}\nMOTION\nFrames: " + std::to_string(frames.size()) +
            "\nFrame Time: 0.1\n";
    for (const auto& f : frames) {
        for (double v : f) text += std::to_string(v) + " ";
        text += "\n";
    }
    return parse_bvh(text, "two_joints.bvh");
}

TEST(BvhPoseCodec, EncodeDecodeKeepsEveryJointWhereItWasInAllSixOrders) {
    for (std::string order : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}) {
        const BvhDocument doc = two_joints(order, {{1, 2, 3, 30, -40, 75, 100, -60, 170}, {0, 0, 0, -170, 85, 10, 5, 89, -95}});
        const BvhPoseCodec codec(doc);
        BvhDocument copy = doc;
        for (std::size_t f = 0; f < 2; ++f) copy.frames.row(static_cast<Eigen::Index>(f)) = codec.encode(codec.decode(doc, f));
        const Motion a = forward_kinematics(doc), b = forward_kinematics(copy);
        EXPECT_LT((a.positions - b.positions).cwiseAbs().maxCoeff(), 1e-9) << order;
    }
}

TEST(BvhPoseCodec, EulerAnglesStayNearThePreviousFrameInsteadOfWrapping) {
    const int axes[3] = {2, 0, 1};
    const double deg[3] = {179.0, 10.0, 20.0};
    const auto q = compose_rotations(axes, deg, 3);
    // Near +181: the same rotation written as 179 would jump by 358 degrees between frames.
    const Eigen::Vector3d e = decompose_rotation(q, axes, Eigen::Vector3d(181.0, 10.0, 20.0));
    EXPECT_NEAR(e[0], 179.0, 1e-9);
    const Eigen::Vector3d wrapped = decompose_rotation(q, axes, Eigen::Vector3d(530.0, 10.0, 20.0));
    EXPECT_NEAR(wrapped[0], 539.0, 1e-9);
    EXPECT_NEAR(wrapped[1], 10.0, 1e-9);
}

TEST(BvhPoseCodec, RefusesAJointWithTwoRotationAxes) {
    const std::string text =
        "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 2 Zrotation Xrotation\n End Site\n {\n  OFFSET 0 1 0\n }\n}\n"
        "MOTION\nFrames: 1\nFrame Time: 0.1\n0 0\n";
    const BvhDocument doc = parse_bvh(text, "two_axes.bvh");
    EXPECT_THROW(BvhPoseCodec{doc}, UnsupportedChannelsError);
}

TEST(QuaternionBlend, HalfwayIsHalfTheAngleTheShortWayRound) {
    BvhPose a, b;
    a.rotations = {Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()))};
    // The same 1.0 rad rotation with the opposite sign: slerp must not go the long way.
    b.rotations = {Eigen::Quaterniond(-Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitY())).coeffs())};
    a.translations = {Eigen::Vector3d(0, 0, 0)};
    b.translations = {Eigen::Vector3d(2, 4, 6)};
    const BvhPose m = blend_poses(a, b, 0.5);
    EXPECT_NEAR(Eigen::AngleAxisd(m.rotations[0]).angle(), 0.6, 1e-9);
    EXPECT_TRUE(m.translations[0].isApprox(Eigen::Vector3d(1, 2, 3)));
    EXPECT_DOUBLE_EQ(smoothstep(0.0), 0.0);
    EXPECT_DOUBLE_EQ(smoothstep(1.0), 1.0);
    EXPECT_DOUBLE_EQ(smoothstep(0.5), 0.5);
}

TEST(BeatWarp, BeatsMapOntoBeatsAndLinearlyBetween) {
    const BeatWarp w({10.0, 11.0, 13.0}, {0.0, 0.5, 1.0});
    EXPECT_DOUBLE_EQ(w.source_time(10.0), 0.0);
    EXPECT_DOUBLE_EQ(w.source_time(11.0), 0.5);
    EXPECT_DOUBLE_EQ(w.source_time(13.0), 1.0);
    EXPECT_DOUBLE_EQ(w.source_time(12.0), 0.75);
    EXPECT_DOUBLE_EQ(w.source_time(9.0), -0.5);   // the first interval's rate continues
    EXPECT_DOUBLE_EQ(w.source_time(15.0), 1.5);   // and the last one's
    EXPECT_DOUBLE_EQ(w.target_time(0.75), 12.0);
    EXPECT_THROW(BeatWarp({1.0, 1.0}, {0.0, 1.0}), std::invalid_argument);
    EXPECT_THROW(BeatWarp({1.0}, {0.0}), std::invalid_argument);
}

TEST(PoseTrack, SamplesBetweenFramesAndHoldsOutsideTheTake) {
    const BvhDocument doc = two_joints("ZXY", {{0, 0, 0, 0, 0, 0, 0, 0, 0}, {10, 0, 0, 0, 0, 0, 40, 0, 0}});
    const BvhPoseCodec codec(doc);
    const PoseTrack track(doc, codec);
    const BvhPose mid = track.sample(0.05);  // halfway between frame 0 (t = 0) and frame 1 (t = 0.1)
    EXPECT_NEAR(mid.translations[0].x(), 5.0, 1e-9);
    EXPECT_NEAR(Eigen::AngleAxisd(mid.rotations[1]).angle(), 20.0 * std::numbers::pi / 180.0, 1e-9);
    EXPECT_NEAR(track.sample(7.0).translations[0].x(), 10.0, 1e-12);
    EXPECT_NEAR(track.sample(-1.0).translations[0].x(), 0.0, 1e-12);
    const auto frames = retime(track, BeatWarp({0.0, 1.0}, {0.0, 0.1}), 0.0, 3, 2.0);
    ASSERT_EQ(frames.size(), 3u);
    EXPECT_NEAR(frames[1].translations[0].x(), 5.0, 1e-9);  // target 0.5 s is source 0.05 s
}

TEST(RootAlignment, HeadingIsTheTurnAboutUpEvenWhenTilted) {
    const Eigen::Vector3d up = Eigen::Vector3d::UnitY();
    const Eigen::Quaterniond yaw(Eigen::AngleAxisd(0.7, up));
    EXPECT_NEAR(heading_rad(yaw, up), 0.7, 1e-12);
    const Eigen::Quaterniond tilted = yaw * Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()));
    EXPECT_NEAR(heading_rad(tilted, up), 0.7, 1e-3);
    EXPECT_NEAR(heading_rad(Eigen::Quaterniond(Eigen::AngleAxisd(-3.0, up)), up), -3.0, 1e-12);
}

TEST(RootAlignment, NextStartsWhereAndFacingTheWayPreviousEnded) {
    const Eigen::Vector3d up = Eigen::Vector3d::UnitY();
    BvhPose prev, next;
    prev.rotations = {Eigen::Quaterniond(Eigen::AngleAxisd(1.2, up))};
    prev.translations = {Eigen::Vector3d(50, 90, -20)};
    next.rotations = {Eigen::Quaterniond(Eigen::AngleAxisd(-0.4, up)) *
                      Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()))};
    next.translations = {Eigen::Vector3d(-5, 85, 7)};
    const RootTransform t = align_root(prev, next, 0, up);
    BvhPose moved = next;
    apply_root_transform(t, {-1}, moved);
    EXPECT_NEAR(moved.translations[0].x(), 50.0, 1e-9);
    EXPECT_NEAR(moved.translations[0].z(), -20.0, 1e-9);
    EXPECT_NEAR(moved.translations[0].y(), 85.0, 1e-9);  // its own height: that is posture
    EXPECT_NEAR(heading_rad(moved.rotations[0], up), 1.2, 1e-3);
    // Composition: applying a then b equals b.after(a).
    const RootTransform a = t, b = align_root(next, prev, 0, up);
    const Eigen::Vector3d p(3, 4, 5);
    EXPECT_TRUE(b.after(a).apply_point(p).isApprox(b.apply_point(a.apply_point(p))));
}

}  // namespace
}  // namespace choreoseg::motion
