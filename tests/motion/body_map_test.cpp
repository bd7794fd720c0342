// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/body_map.h"

#include <gtest/gtest.h>

#include <map>

#include "choreoseg/motion/load.h"
#include "procedural_dancer.h"
#include "support/test_support.h"

using namespace choreoseg::motion;
using choreoseg::test::build_dancer;
using choreoseg::test::DancerScript;

namespace {

// The dancer's 17 joints renamed; `extra` adds joints (e.g. clavicles) under the chest.
Motion renamed(const std::vector<std::string>& names, const std::vector<std::string>& extra = {}) {
    Motion m = build_dancer(DancerScript{});
    m.joint_names = names;
    for (const auto& e : extra) {
        m.joint_names.push_back(e);
        m.parents.push_back(1);
        m.positions.conservativeResize(Eigen::NoChange, m.positions.cols() + 3);
        m.positions.rightCols(3) = m.positions.middleCols(3, 3);  // at the chest
    }
    return m;
}

std::string mapped(const Motion& m, const BodyMap& b, Role r) { return b[r] ? m.joint_names[*b[r]] : "-"; }

struct Convention {
    const char* name;
    std::vector<std::string> joints;  // in the dancer's order (see procedural_dancer.h)
    std::vector<std::string> extra;
};

// dancer order: root chest head | L shoulder elbow wrist | R shoulder elbow wrist |
//               L hip knee ankle toe | R hip knee ankle toe
const Convention kConventions[] = {
    {"perfume", choreoseg::test::dancer_joint_names(), {"LeftCollar", "RightCollar"}},
    {"cmu_cgspeed",
     {"Hips", "Chest", "Head", "LeftShoulder", "LeftElbow", "LeftWrist", "RightShoulder", "RightElbow", "RightWrist",
      "LeftHip", "LeftKnee", "LeftAnkle", "LeftToe", "RightHip", "RightKnee", "RightAnkle", "RightToe"},
     {"LHipJoint", "RHipJoint", "LeftCollar", "RightCollar"}},
    {"cmu_mixamo_style",
     {"Hips", "Spine", "Head", "LeftArm", "LeftForeArm", "LeftHand", "RightArm", "RightForeArm", "RightHand",
      "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase"},
     {"LeftShoulder", "RightShoulder"}},
    {"mixamo_prefixed",
     {"mixamorig:Hips", "mixamorig:Spine", "mixamorig:Head", "mixamorig:LeftArm", "mixamorig:LeftForeArm",
      "mixamorig:LeftHand", "mixamorig:RightArm", "mixamorig:RightForeArm", "mixamorig:RightHand",
      "mixamorig:LeftUpLeg", "mixamorig:LeftLeg", "mixamorig:LeftFoot", "mixamorig:LeftToeBase",
      "mixamorig:RightUpLeg", "mixamorig:RightLeg", "mixamorig:RightFoot", "mixamorig:RightToeBase"},
     {"mixamorig:LeftShoulder", "mixamorig:RightShoulder"}},
    {"asf",
     {"root", "thorax", "head", "lhumerus", "lradius", "lwrist", "rhumerus", "rradius", "rwrist", "lfemur", "ltibia",
      "lfoot", "ltoes", "rfemur", "rtibia", "rfoot", "rtoes"},
     {"lclavicle", "rclavicle", "lhand", "rhand", "lowerback"}},
    {"rokoko_studio",
     {"Hips", "Spine", "Head", "LeftUpperArm", "LeftLowerArm", "LeftHand", "RightUpperArm", "RightLowerArm",
      "RightHand", "LeftThigh", "LeftShin", "LeftFoot", "LeftToe", "RightThigh", "RightShin", "RightFoot", "RightToe"},
     {"LeftShoulder", "RightShoulder"}},
    {"lafan",
     {"Hips", "Spine", "Head", "LeftArm", "LeftForeArm", "LeftHand", "RightArm", "RightForeArm", "RightHand",
      "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToe", "RightUpLeg", "RightLeg", "RightFoot", "RightToe"},
     {"LeftShoulder", "RightShoulder"}},
    {"unreal",
     {"pelvis", "spine_01", "head", "upperarm_l", "lowerarm_l", "hand_l", "upperarm_r", "lowerarm_r", "hand_r",
      "thigh_l", "calf_l", "foot_l", "ball_l", "thigh_r", "calf_r", "foot_r", "ball_r"},
     {"clavicle_l", "clavicle_r"}},
};

// Dancer index of each role.
const std::map<Role, std::size_t> kDancerIndex = {
    {Role::Root, 0},       {Role::LeftShoulder, 3}, {Role::LeftElbow, 4},  {Role::LeftWrist, 5},
    {Role::RightShoulder, 6}, {Role::RightElbow, 7}, {Role::RightWrist, 8}, {Role::LeftHip, 9},
    {Role::LeftKnee, 10},  {Role::LeftAnkle, 11},   {Role::LeftToe, 12},   {Role::RightHip, 13},
    {Role::RightKnee, 14}, {Role::RightAnkle, 15},  {Role::RightToe, 16}};

class BodyMapConvention : public ::testing::TestWithParam<Convention> {};

}  // namespace

TEST_P(BodyMapConvention, ResolvesEveryRoleByName) {
    const Convention& c = GetParam();
    const Motion m = renamed(c.joints, c.extra);
    const BodyMap b = resolve_body_map(m);
    for (const auto& [role, index] : kDancerIndex) {
        EXPECT_EQ(mapped(m, b, role), c.joints[index]) << c.name << ": " << role_name(role);
        EXPECT_EQ(b.found_by[static_cast<std::size_t>(role)], "name") << role_name(role);
    }
    EXPECT_FALSE(b.has(Role::LeftHeel));
}

INSTANTIATE_TEST_SUITE_P(Conventions, BodyMapConvention, ::testing::ValuesIn(kConventions),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(BodyMap, TopologyFillsRolesNamesDoNotGive) {
    std::vector<std::string> names = choreoseg::test::dancer_joint_names();
    names[4] = "Bone_07";   // left elbow: parent of LeftWrist
    names[8] = "Bone_11";   // right wrist: only child of RightElbow
    names[12] = "Bone_15";  // left toe: only child of LeftAnkle
    const Motion m = renamed(names);
    const BodyMap b = resolve_body_map(m);
    EXPECT_EQ(mapped(m, b, Role::LeftElbow), "Bone_07");
    EXPECT_EQ(b.found_by[static_cast<std::size_t>(Role::LeftElbow)], "topology");
    EXPECT_EQ(mapped(m, b, Role::RightWrist), "Bone_11");
    EXPECT_EQ(mapped(m, b, Role::LeftToe), "Bone_15");
}

TEST(BodyMap, OverridesWinByNameOrIndex) {
    const Motion m = renamed(choreoseg::test::dancer_joint_names());
    BodyMapOverrides o;
    add_joint_override(o, "left_elbow=RightElbow");
    add_joint_override(o, "right_toe=15");
    const BodyMap b = resolve_body_map(m, o);
    EXPECT_EQ(mapped(m, b, Role::LeftElbow), "RightElbow");
    EXPECT_EQ(b.found_by[static_cast<std::size_t>(Role::LeftElbow)], "override");
    EXPECT_EQ(mapped(m, b, Role::RightToe), "RightAnkle");
    EXPECT_EQ(mapped(m, b, Role::RightElbow), "RightElbow");  // the rest still by name
}

TEST(BodyMap, BadOverridesAreClearErrors) {
    BodyMapOverrides o;
    EXPECT_THROW(add_joint_override(o, "left_elbow"), std::invalid_argument);
    EXPECT_THROW(add_joint_override(o, "left_pinky=X"), std::invalid_argument);
    add_joint_override(o, "left_elbow=NoSuchJoint");
    try {
        resolve_body_map(renamed(choreoseg::test::dancer_joint_names()), o);
        FAIL();
    } catch (const BodyMapError& e) {
        EXPECT_EQ(std::string(e.what()), "no joint named 'NoSuchJoint' for left_elbow (from --joint)");
    }
}

TEST(BodyMap, ProfileFileOverrides) {
    choreoseg::test::TempDir tmp;
    const auto p = (tmp / "profile.json").string();
    choreoseg::test::write_file(p, R"({"joints": {"left_wrist": "RightWrist", "right_wrist": 5}})");
    const BodyMapOverrides o = read_body_profile(p);
    const Motion m = renamed(choreoseg::test::dancer_joint_names());
    const BodyMap b = resolve_body_map(m, o);
    EXPECT_EQ(mapped(m, b, Role::LeftWrist), "RightWrist");
    EXPECT_EQ(mapped(m, b, Role::RightWrist), "LeftWrist");

    choreoseg::test::write_file(p, "{\n  \"left_wrist\": \"A\",\n  oops\n}");
    try {
        read_body_profile(p);
        FAIL();
    } catch (const ParseError& e) {
        EXPECT_EQ(std::string(e.what()), p + ":3: invalid JSON body profile");
    }
    choreoseg::test::write_file(p, R"({"left_pinky": "A"})");
    EXPECT_THROW(read_body_profile(p), ParseError);
}

TEST(BodyMap, MissingRolesListWhatWasFoundAndHowToOverride) {
    Motion m = renamed({"j0", "j1", "j2", "j3", "j4", "j5", "j6", "j7", "j8", "j9", "j10", "j11", "j12", "j13", "j14",
                        "j15", "j16"});
    m.parents.clear();  // no topology to fall back on either
    try {
        resolve_body_map(m);
        FAIL();
    } catch (const BodyMapError& e) {
        const std::string w = e.what();
        EXPECT_NE(w.find("left_shoulder, right_shoulder, left_elbow"), std::string::npos) << w;
        EXPECT_NE(w.find("[j0 j1 j2"), std::string::npos) << w;
        EXPECT_NE(w.find("--joint ROLE=JOINT"), std::string::npos) << w;
        EXPECT_NE(w.find("--profile FILE"), std::string::npos) << w;
        EXPECT_EQ(w.find('\n'), std::string::npos);
    }
}

TEST(BodyScale, EstimatesHeightUnitsAndUpAxis) {
    DancerScript s;
    Motion m = build_dancer(s);
    BodyMap b = resolve_body_map(m);
    EXPECT_EQ(b.up_axis, Axis::Y);
    EXPECT_EQ(b.up_sign, 1.0);
    EXPECT_NEAR(b.height, 158.0, 1e-9);  // head joint at 160, toes at 2
    EXPECT_EQ(b.units, "cm");

    s.scale = 0.01;
    b = resolve_body_map(build_dancer(s));
    EXPECT_NEAR(b.height, 1.58, 1e-9);
    EXPECT_EQ(b.units, "m");

    // Z up (ASF-style), and a skeleton standing on its head along -Y.
    Motion z = build_dancer(DancerScript{});
    Motion flipped = z;
    for (Eigen::Index j = 0; j < z.positions.cols(); j += 3) {
        z.positions.col(j + 1).swap(z.positions.col(j + 2));
        flipped.positions.col(j + 1) *= -1.0;
    }
    b = resolve_body_map(z);
    EXPECT_EQ(b.up_axis, Axis::Z);
    b = resolve_body_map(flipped);
    EXPECT_EQ(b.up_axis, Axis::Y);
    EXPECT_EQ(b.up_sign, -1.0);
}

// Real skeletons, one per convention in shared/data.
TEST(BodyMapRealFiles, ResolvesEveryShippedSkeleton) {
    CHOREOSEG_REQUIRE_SHARED_DATA(dir, "bvh_variety");
    struct Case {
        const char* file;
        const char* left_shoulder;
        const char* left_elbow;
        const char* right_wrist;
        const char* left_toe;  // "-" when the skeleton has none
        Axis up;
    };
    const Case cases[] = {
        {"bvh_variety/cmu_01_01.bvh", "LeftShoulder", "LeftElbow", "RightWrist", "LeftToe", Axis::Y},
        {"bvh_variety/Hip_Hop_Dancing_mixamo.com.bvh", "LeftArm", "LeftForeArm", "RightHand", "LeftToeBase", Axis::Y},
        {"bvh_variety/test_freebvh.bvh", "mixamorig:LeftArm", "mixamorig:LeftForeArm", "mixamorig:RightHand",
         "mixamorig:LeftToeBase", Axis::Y},
        {"bvh_variety/Indian_Dance_Odissi005.bvh", "lhumerus", "lradius", "rhand", "ltoes", Axis::Z},
        {"bvh_variety/rokoko_jesse_dance.bvh", "LeftArm", "LeftForeArm", "RightHand", "LeftToeBase", Axis::Y},
        {"bvh_variety/fair1_dab.bvh", "LeftArm", "LeftForeArm", "RightHand", "LeftToeBase", Axis::Z},
        {"bvh_variety/test_mocapbank.bvh", "LeftShoulder", "LeftElbow", "RightWrist", "-", Axis::Y},
        {"perfume/aachan.bvh", "LeftShoulder", "LeftElbow", "RightWrist", "LeftToe", Axis::Y},
    };
    for (const Case& c : cases) {
        const auto root = *choreoseg::test::shared_data_dir();
        if (!std::filesystem::exists(root / c.file)) continue;
        const LoadedMocap in = load_mocap((root / c.file).string());
        const BodyMap b = resolve_body_map(in.motion);
        EXPECT_EQ(mapped(in.motion, b, Role::LeftShoulder), c.left_shoulder) << c.file;
        EXPECT_EQ(mapped(in.motion, b, Role::LeftElbow), c.left_elbow) << c.file;
        EXPECT_EQ(mapped(in.motion, b, Role::RightWrist), c.right_wrist) << c.file;
        EXPECT_EQ(mapped(in.motion, b, Role::LeftToe), c.left_toe) << c.file;
        EXPECT_EQ(b.up_axis, c.up) << c.file;
    }
}

TEST(BodyMapRealFiles, PerfumeIsAboutOneAndAHalfMetresInCentimetres) {
    CHOREOSEG_REQUIRE_SHARED_DATA(path, "perfume/aachan.bvh");
    const BodyMap b = resolve_body_map(load_mocap(path.string()).motion);
    // Hips at 83.3 cm in frame 0 (SOURCES.md): a head joint near 140 cm fits; 70 or 280 would not.
    EXPECT_GT(b.height, 125.0);
    EXPECT_LT(b.height, 160.0);
    EXPECT_EQ(b.units, "cm");
}

TEST(BodyMap, SideSuffixAndPrefixSpellings) {
    std::vector<std::string> names = {"Root",     "Spine",   "Head",    "UpperArm.L", "Elbow.L",  "Wrist.L",
                                      "r_shoulder", "r_elbow", "r_wrist", "Thigh_L",    "Knee_L",   "Ankle_L",
                                      "Toe_L",    "HipRight", "KneeRight", "AnkleRight", "ToeRight"};
    const Motion m = renamed(names);
    const BodyMap b = resolve_body_map(m);
    EXPECT_EQ(mapped(m, b, Role::Root), "Root");
    EXPECT_EQ(mapped(m, b, Role::LeftShoulder), "UpperArm.L");
    EXPECT_EQ(mapped(m, b, Role::LeftElbow), "Elbow.L");
    EXPECT_EQ(mapped(m, b, Role::RightShoulder), "r_shoulder");
    EXPECT_EQ(mapped(m, b, Role::RightWrist), "r_wrist");
    EXPECT_EQ(mapped(m, b, Role::LeftHip), "Thigh_L");
    EXPECT_EQ(mapped(m, b, Role::RightKnee), "KneeRight");
    EXPECT_EQ(mapped(m, b, Role::RightToe), "ToeRight");
}
