// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/shape_track.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

using namespace choreoseg;

namespace {
// Root, hips and one wrist; frame 1 is frame 0 walked 3 m away and turned 90 degrees.
struct Body {
    motion::Motion m;
    motion::BodyMap map;
    Body() {
        m.fps = 30.0;
        m.joint_names = {"root", "lhip", "rhip", "lwrist"};
        const Eigen::Vector3d pose[] = {{0, 1, 0}, {-0.1, 1, 0}, {0.1, 1, 0}, {-0.3, 1.2, 0.25}};
        m.positions.resize(2, 12);
        const Eigen::Matrix3d turn = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
        for (int j = 0; j < 4; ++j) {
            m.positions.block<1, 3>(0, 3 * j) = pose[j].transpose();
            m.positions.block<1, 3>(1, 3 * j) = (turn * pose[j] + Eigen::Vector3d(3, 0, -2)).transpose();
        }
        map.joints[static_cast<std::size_t>(motion::Role::Root)] = 0;
        map.joints[static_cast<std::size_t>(motion::Role::LeftHip)] = 1;
        map.joints[static_cast<std::size_t>(motion::Role::RightHip)] = 2;
        map.joints[static_cast<std::size_t>(motion::Role::LeftWrist)] = 3;
        map.height = 2.0;
    }
};
}  // namespace

TEST(ShapeTrack, WhereTheDancerStandsAndFacesDoesNotChangeTheShape) {
    const Body b;
    const auto t = motion::body_shape_track(b.m, b.map);
    ASSERT_EQ(t.frame_count(), 2u);
    ASSERT_EQ(t.positions.cols(), 12);
    EXPECT_LT((t.positions.row(0) - t.positions.row(1)).cwiseAbs().maxCoeff(), 1e-5f);
    EXPECT_DOUBLE_EQ(t.fps, 30.0);
}

TEST(ShapeTrack, PositionsAreInBodyHeightsAboutTheCentroid) {
    const Body b;
    const auto t = motion::body_shape_track(b.m, b.map);
    // Columns in role order: root, left wrist, left hip, right hip.
    auto point = [&](int k) { return Eigen::Vector3f(t.positions.block<1, 3>(0, 3 * k).transpose()); };
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    for (int k = 0; k < 4; ++k) sum += point(k);
    EXPECT_LT(sum.norm(), 1e-6f);  // about the centroid (-0.075, 1.05, 0.0625)
    const Eigen::Vector3f hips = point(3) - point(2);
    EXPECT_NEAR(hips.norm(), 0.1f, 1e-6f);  // 0.2 apart, halved: the body is 2 units tall
    EXPECT_NEAR(hips.y(), 0.0f, 1e-6f);
    // The wrist: 0.225 towards the left hip from the centroid, 0.15 above it, 0.1875 in front.
    const Eigen::Vector3f w = point(1);
    EXPECT_NEAR(w.dot(hips.normalized()), -0.1125f, 1e-6f);
    EXPECT_NEAR(w.y(), 0.075f, 1e-6f);
    EXPECT_NEAR(std::hypot(w.x(), w.z()) * std::hypot(w.x(), w.z()) - 0.1125f * 0.1125f, 0.09375f * 0.09375f, 1e-6f);
}
