// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/report_joint_sides.h"

#include <gtest/gtest.h>

namespace choreoseg::report {
namespace {
using motion::Role;

void map_role(motion::BodyMap& m, Role r, std::size_t joint) {
    m.joints[static_cast<std::size_t>(r)] = joint;
}

// 0 hips (root), 1 spine, 2 left clavicle, 3 left shoulder, 4 left elbow, 5 left wrist,
// 6 left finger, 7 right clavicle, 8 right shoulder, 9 right elbow, 10 right wrist, 11 neck,
// 12 head, 13 left hip, 14 left knee, 15 left ankle, 16 right hip, 17 right knee, 18 right ankle.
const std::vector<int> kParents{-1, 0, 1, 2, 3, 4, 5, 1, 7, 8, 9, 1, 11, 0, 13, 14, 0, 16, 17};

motion::BodyMap numbered_map() {
    motion::BodyMap m;
    map_role(m, Role::Root, 0);
    map_role(m, Role::LeftShoulder, 3), map_role(m, Role::LeftElbow, 4),
        map_role(m, Role::LeftWrist, 5);
    map_role(m, Role::RightShoulder, 8), map_role(m, Role::RightElbow, 9),
        map_role(m, Role::RightWrist, 10);
    map_role(m, Role::LeftHip, 13), map_role(m, Role::LeftKnee, 14),
        map_role(m, Role::LeftAnkle, 15);
    map_role(m, Role::RightHip, 16), map_role(m, Role::RightKnee, 17),
        map_role(m, Role::RightAnkle, 18);
    return m;
}

TEST(ReportJointSides, SidesComeFromTheBodyMapNotFromNames) {
    // No joint has a name at all: only the map and the hierarchy say which side it is on.
    EXPECT_EQ(joint_sides(kParents, kParents.size(), numbered_map()), "CCLLLLLRRRRCCLLLRRR");
}

TEST(ReportJointSides, AMapThatSwapsTheLimbsSwapsTheColours) {
    // A take whose markers were labelled from the audience: the map's left is joint 8's arm.
    motion::BodyMap m = numbered_map();
    map_role(m, Role::LeftShoulder, 8), map_role(m, Role::LeftElbow, 9),
        map_role(m, Role::LeftWrist, 10);
    map_role(m, Role::RightShoulder, 3), map_role(m, Role::RightElbow, 4),
        map_role(m, Role::RightWrist, 5);
    EXPECT_EQ(joint_sides(kParents, kParents.size(), m).substr(2, 9), "RRRRRLLLL");
}

TEST(ReportJointSides, WithoutAHierarchyOnlyMappedJointsHaveASide) {
    EXPECT_EQ(joint_sides({}, kParents.size(), numbered_map()), "CCCLLLCCRRRCCLLLRRR");
}

TEST(ReportJointSides, ACyclicOrOutOfRangeHierarchyEnds) {
    motion::BodyMap m;
    map_role(m, Role::LeftWrist, 0);
    EXPECT_EQ(joint_sides({1, 0, 7}, 3, m), "LLC");  // 0 and 1 are each other's parent
}

}  // namespace
}  // namespace choreoseg::report
