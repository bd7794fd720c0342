// SPDX-License-Identifier: GPL-3.0-or-later
// The quality measures: AIST++ beat alignment, kinematic beats, joint jumps, foot sliding.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "choreoseg/core/median.h"
#include "choreoseg/motion/motion_quality.h"

namespace choreoseg::motion {
namespace {


TEST(BeatAlignment, IsOneOnTheBeatAndFallsAsAGaussianOfTheDistance) {
    const std::vector<double> music{0.5, 1.0, 1.5, 2.0};
    EXPECT_DOUBLE_EQ(beat_alignment_score({0.5, 1.5}, music, 0.05), 1.0);
    EXPECT_NEAR(beat_alignment_score({0.55, 1.45}, music, 0.05), std::exp(-0.5), 1e-12);
    // Each motion beat counts against its nearest music beat only.
    EXPECT_NEAR(beat_alignment_score({1.0, 1.25}, music, 0.05), (1.0 + std::exp(-12.5)) / 2.0, 1e-12);
    EXPECT_DOUBLE_EQ(beat_alignment_score({}, music, 0.05), 0.0);
}

// One joint moving along x with speed |sin(pi t / period)|: it stops every period.
Motion pulsing(double fps, double period, double seconds) {
    Motion m;
    m.fps = fps;
    m.joint_names = {"a"};
    m.parents = {-1};
    const auto n = static_cast<Eigen::Index>(seconds * fps) + 1;
    m.positions = Eigen::MatrixXd::Zero(n, 3);
    double x = 0.0;
    for (Eigen::Index f = 1; f < n; ++f) {
        const double t = static_cast<double>(f) / fps;
        x += std::fabs(std::sin(std::numbers::pi * t / period)) / fps;
        m.positions(f, 0) = x;
    }
    return m;
}

TEST(KinematicBeats, AreTheStopsOfTheMotion) {
    const auto beats = kinematic_beats_s(pulsing(60.0, 0.5, 3.0));
    ASSERT_EQ(beats.size(), 5u);  // 0.5 .. 2.5 s; the ends have no window either side
    for (std::size_t i = 0; i < beats.size(); ++i) EXPECT_NEAR(beats[i], 0.5 * static_cast<double>(i + 1), 1.0 / 60.0);
    EXPECT_GT(beat_alignment_score(beats, {0.5, 1.0, 1.5, 2.0, 2.5}, 0.05), 0.9);
}

TEST(JointJump, FindsTheTeleportAndNotTheOrdinarySteps) {
    Motion m;
    m.fps = 10.0;
    m.joint_names = {"a", "b"};
    m.parents = {-1, 0};
    m.positions = Eigen::MatrixXd::Zero(21, 6);
    for (Eigen::Index f = 0; f < 21; ++f) {
        m.positions(f, 0) = 0.1 * static_cast<double>(f);
        m.positions(f, 3) = 0.2 * static_cast<double>(f) + (f >= 10 ? 3.0 : 0.0);  // b jumps between 9 and 10
    }
    const Eigen::VectorXd steps = frame_motion(m);
    ASSERT_EQ(steps.size(), 20);
    EXPECT_NEAR(median(std::vector<double>(steps.data(), steps.data() + steps.size())), 0.2, 1e-12);
    EXPECT_NEAR(joint_jump_at(steps, m.fps, 1.0, 1), 3.2, 1e-12);
    EXPECT_NEAR(joint_jump_at(steps, m.fps, 0.5, 1), 0.2, 1e-12);
    // Of the 3.2 step, 3.0 is not motion; steady motion elsewhere leaves nothing.
    EXPECT_NEAR(joint_discontinuity_at(m, 1.0, 1), 3.0, 1e-9);
    EXPECT_NEAR(joint_discontinuity_at(m, 0.5, 1), 0.0, 1e-9);
}

TEST(FootSliding, IsTheSpeedAlongTheFloorOfAPlantedFoot) {
    Motion m;
    m.fps = 50.0;
    m.joint_names = {"hips", "ankle"};
    m.parents = {-1, 0};
    m.positions = Eigen::MatrixXd::Zero(51, 6);
    for (Eigen::Index f = 0; f < 51; ++f) {
        m.positions(f, 3) = 4.0 * static_cast<double>(f) / 50.0;  // slides 4 units/s along x
        m.positions(f, 4) = 0.3 * static_cast<double>(f);         // and rises: not sliding
    }
    BodyMap map;
    map.joints[static_cast<std::size_t>(Role::LeftAnkle)] = 1;
    map.up_axis = Axis::Y;
    EXPECT_NEAR(foot_sliding_per_s(m, map, {{10, 30, Side::Left}}), 4.0, 1e-9);
    EXPECT_DOUBLE_EQ(foot_sliding_per_s(m, map, {}), 0.0);
}

}  // namespace
}  // namespace choreoseg::motion
