// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "choreoseg/report_view.h"

namespace choreoseg::report {
namespace {
using motion::Role;

// Four joints: left hip, right hip, left shoulder, right shoulder (y up).
constexpr std::size_t kJoints = 4;

motion::BodyMap four_joint_map() {
    motion::BodyMap map;
    map.joints[static_cast<std::size_t>(Role::LeftHip)] = 0;
    map.joints[static_cast<std::size_t>(Role::RightHip)] = 1;
    map.joints[static_cast<std::size_t>(Role::LeftShoulder)] = 2;
    map.joints[static_cast<std::size_t>(Role::RightShoulder)] = 3;
    return map;
}

// One frame of a dancer at the origin whose forward direction is `heading_rad` from +Z towards
// +X; their left lies at heading + 90 degrees (for heading 0: +X, the BVH convention).
void push_frame(std::vector<float>& p, double heading_rad) {
    const double lx = std::cos(heading_rad), lz = -std::sin(heading_rad);
    const double half_hips = 0.1, half_shoulders = 0.18;
    for (const auto& [half, y] : {std::pair{half_hips, 1.0}, std::pair{half_shoulders, 1.45}}) {
        for (double side : {1.0, -1.0}) {  // left, then right
            p.push_back(static_cast<float>(side * half * lx));
            p.push_back(static_cast<float>(y));
            p.push_back(static_cast<float>(side * half * lz));
        }
    }
}

void expect_axis(const std::array<double, 3>& got, std::array<double, 3> want, const char* what) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-6) << what << " component " << k;
}

TEST(ReportView, ADancerFacingPlusZKeepsTheBvhViews) {
    std::vector<float> p;
    for (int f = 0; f < 10; ++f) push_frame(p, 0.0);
    const ViewAxes v = view_axes(p, kJoints, four_joint_map());
    EXPECT_TRUE(v.from_body);
    expect_axis(v.front, ViewAxes{}.front, "front");
    expect_axis(v.side, ViewAxes{}.side, "side");
}

TEST(ReportView, ADancerFacingPlusXIsSeenFromTheFrontInTheFrontView) {
    std::vector<float> p;
    for (int f = 0; f < 10; ++f) push_frame(p, std::numbers::pi / 2);
    const ViewAxes v = view_axes(p, kJoints, four_joint_map());
    // Facing +X, the dancer's left is -Z: the front view spreads the body along Z, the side
    // view shows forward (+X) towards screen left.
    expect_axis(v.front, {0.0, 0.0, -1.0}, "front");
    expect_axis(v.side, {-1.0, 0.0, 0.0}, "side");
}

TEST(ReportView, TheMeanFacingWinsOverBriefTurns) {
    std::vector<float> p;
    for (int f = 0; f < 8; ++f) push_frame(p, std::numbers::pi / 2);
    for (int f = 0; f < 2; ++f) push_frame(p, -std::numbers::pi / 2);  // a brief turn to the back
    expect_axis(view_axes(p, kJoints, four_joint_map()).front, {0.0, 0.0, -1.0}, "front");
}

TEST(ReportView, ADancerWhoFacesEveryWayEquallyIsDrawnAsInTheFirstFrame) {
    std::vector<float> p;
    const int frames = 36;
    const double first = std::numbers::pi / 2;
    for (int f = 0; f < frames; ++f) push_frame(p, first + 2.0 * std::numbers::pi * f / frames);
    expect_axis(view_axes(p, kJoints, four_joint_map()).front, {0.0, 0.0, -1.0}, "front");
}

TEST(ReportView, WithoutLeftAndRightJointsTheDefaultsStay) {
    std::vector<float> p;
    for (int f = 0; f < 4; ++f) push_frame(p, std::numbers::pi / 2);
    const ViewAxes v = view_axes(p, kJoints, motion::BodyMap{});
    EXPECT_FALSE(v.from_body);
    expect_axis(v.front, ViewAxes{}.front, "front");
    EXPECT_FALSE(view_axes({}, 0, four_joint_map()).from_body);
}

}  // namespace
}  // namespace choreoseg::report
