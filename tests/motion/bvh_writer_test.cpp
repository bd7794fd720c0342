// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/bvh_writer.h"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

using namespace choreoseg::motion;

namespace {
BvhDocument two_joint_doc() {
    BvhDocument d;
    BvhJoint root;
    root.name = "Hips";
    root.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                     Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
    BvhJoint spine;
    spine.name = "mixamorig:Spine";
    spine.parent = 0;
    spine.offset = {0.0, 10.5, -1e-7};
    spine.channels = {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation};
    spine.has_end_site = true;
    spine.end_site = {0, 5, 0};
    d.joints = {root, spine};
    d.frame_time_s = 1.0 / 120.0;
    d.frames.resize(2, 9);
    d.frames << 1, 2, 3, 4, 5, 6, 7, 8, 9, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 1.23456789e-5;
    return d;
}
}  // namespace

TEST(BvhWriter, WritesHierarchyChannelsAndFrames) {
    std::ostringstream out;
    write_bvh(two_joint_doc(), out);
    const std::string s = out.str();
    EXPECT_NE(s.find("ROOT Hips"), std::string::npos);
    EXPECT_NE(s.find("JOINT mixamorig:Spine"), std::string::npos);
    EXPECT_NE(s.find("CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"), std::string::npos);
    EXPECT_NE(s.find("CHANNELS 3 Zrotation Yrotation Xrotation"), std::string::npos);
    EXPECT_NE(s.find("End Site"), std::string::npos);
    EXPECT_NE(s.find("Frames: 2\n"), std::string::npos);
    EXPECT_NE(s.find("Frame Time: 0.00833333333\n"), std::string::npos);
    EXPECT_NE(s.find("\n0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 1.23456789e-05\n"), std::string::npos);
    // The child is nested inside the root's braces.
    EXPECT_LT(s.find("ROOT Hips"), s.find("JOINT mixamorig:Spine"));
    EXPECT_LT(s.find("JOINT mixamorig:Spine"), s.find("MOTION"));
}

TEST(BvhWriter, RefusesInconsistentDocuments) {
    std::ostringstream out;
    BvhDocument empty;
    EXPECT_THROW(write_bvh(empty, out), std::invalid_argument);
    BvhDocument d = two_joint_doc();
    d.frames.resize(1, 4);
    EXPECT_THROW(write_bvh(d, out), std::invalid_argument);
    d = two_joint_doc();
    d.joints[0].parent = 1;
    EXPECT_THROW(write_bvh(d, out), std::invalid_argument);
    d = two_joint_doc();
    d.frame_time_s = 0.0;
    EXPECT_THROW(write_bvh(d, out), std::invalid_argument);
}

// A document may list joints parent-first but not depth-first (both legs after both arms);
// the file must still pair every column with its joint.
TEST(BvhWriter, WritesColumnsInTheHierarchyOrder) {
    BvhDocument d;
    auto add = [&](const char* name, int parent) {
        BvhJoint j;
        j.name = name;
        j.parent = parent;
        j.channels = {Channel::Xrotation};
        d.joints.push_back(j);
    };
    add("root", -1);
    add("a", 0);
    add("b", 0);
    add("a_child", 1);  // written right after "a", before "b"
    d.frames.resize(1, 4);
    d.frames << 0, 1, 2, 3;
    std::ostringstream out;
    write_bvh(d, out);
    const std::string s = out.str();
    EXPECT_LT(s.find("JOINT a_child"), s.find("JOINT b"));
    EXPECT_NE(s.find("\n0 1 3 2\n"), std::string::npos) << s;
}
