// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/dwm_json_reader.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "choreoseg/motion/body_map.h"
#include "choreoseg/motion/load.h"
#include "support/test_support.h"

using namespace choreoseg::motion;

namespace {

std::string two_frames() {
    nlohmann::json j;
    j["length"] = 2;
    j["center"] = {{100, 90, 50}, {101, 90, 50}};
    nlohmann::json frame = nlohmann::json::array();
    for (int k = 0; k < 23; ++k) frame.push_back({k, 2 * k, -k});
    j["skeletons"] = {frame, frame};
    return j.dump();
}

std::string dwm_error(const std::string& text) {
    try {
        parse_dwm_json(text, "s.json");
    } catch (const ParseError& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST(DwmJsonReader, AddsTheCentreToEveryPoint) {
    const Motion m = parse_dwm_json(two_frames(), "s.json");
    ASSERT_EQ(m.frame_count(), 2u);
    ASSERT_EQ(m.joint_count(), 23u);
    EXPECT_DOUBLE_EQ(m.fps, 25.0);
    EXPECT_EQ(m.units, "cm");
    EXPECT_EQ(m.up_axis, Axis::Y);
    EXPECT_EQ(m.position(0, 5), Eigen::Vector3d(105, 100, 45));
    EXPECT_EQ(m.position(1, 22), Eigen::Vector3d(123, 134, 28));
    EXPECT_DOUBLE_EQ(parse_dwm_json(two_frames(), "s.json", 5.9).fps, 5.9);
}

TEST(DwmJsonReader, RejectsMalformedFiles) {
    EXPECT_EQ(dwm_error("{\n\"center\": [\n1,\n"), "s.json:4: invalid JSON: syntax error while parsing value - unexpected end of input; expected '[', '{', or a literal");
    EXPECT_EQ(dwm_error("[1, 2]"), "s.json:1: not a Dance-with-Melody skeletons file: expected an object with \"center\" and \"skeletons\"");
    std::string s = two_frames();
    EXPECT_EQ(dwm_error(s.replace(s.find("\"length\":2"), 10, "\"length\":3")),
              "s.json:1: \"length\" does not match the 2 frames present");
    nlohmann::json j = nlohmann::json::parse(two_frames());
    j["skeletons"][1].erase(0);
    EXPECT_EQ(dwm_error(j.dump()), "s.json: frame 1 does not hold 23 points");
    j = nlohmann::json::parse(two_frames());
    j["skeletons"][0][4][1] = "x";
    EXPECT_EQ(dwm_error(j.dump()), "s.json: frame 0 point 4 has a non-numeric coordinate");
    j = nlohmann::json::parse(two_frames());
    j["center"].erase(1);
    EXPECT_EQ(dwm_error(j.dump()), "s.json:1: \"skeletons\" has 2 frames but \"center\" has 1");
}

TEST(DwmJsonReader, RealFilesMatchTheJsonReadIndependently) {
    CHOREOSEG_REQUIRE_SHARED_DATA(dir, "dance_with_melody");
    const std::pair<const char*, std::size_t> files[] = {
        {"DANCE_C_2", 2000}, {"DANCE_R_2", 1700}, {"DANCE_W_1", 340}};
    for (const auto& [name, frames] : files) {
        const auto path = dir / name / "skeletons.json";
        const LoadedMocap in = load_mocap(path.string());
        EXPECT_EQ(in.format, "dwm-json");
        EXPECT_FALSE(in.bvh.has_value());
        const Motion& m = in.motion;
        ASSERT_EQ(m.frame_count(), frames) << name;
        ASSERT_EQ(m.joint_count(), 23u);
        const auto j = nlohmann::json::parse(choreoseg::test::read_file(path));
        for (std::size_t f : {std::size_t{0}, frames - 1})
            for (std::size_t p : {std::size_t{0}, std::size_t{13}, std::size_t{22}})
                for (int k = 0; k < 3; ++k)
                    EXPECT_DOUBLE_EQ(m.position(f, p)[k], j["skeletons"][f][p][static_cast<std::size_t>(k)].get<double>() +
                                                               j["center"][f][static_cast<std::size_t>(k)].get<double>());
        const BodyMap b = resolve_body_map(m);
        EXPECT_EQ(*b[Role::LeftElbow], 13u);
        EXPECT_EQ(*b[Role::RightAnkle], 9u);
        EXPECT_EQ(b.found_by[static_cast<std::size_t>(Role::LeftElbow)], "profile");
        EXPECT_EQ(b.up_axis, Axis::Y);
        EXPECT_EQ(b.units, "cm");
    }
}

TEST(LoadMocap, PicksTheFormatByExtensionThenContentAndHonoursFps) {
    choreoseg::test::TempDir tmp;
    const auto json_path = (tmp / "noext").string();
    choreoseg::test::write_file(json_path, two_frames());
    EXPECT_EQ(load_mocap(json_path).format, "dwm-json");
    const LoadedMocap slow = load_mocap(json_path, "dwm-json", 6.0);
    EXPECT_DOUBLE_EQ(slow.motion.fps, 6.0);

    const auto bvh_path = (tmp / "x.txt").string();
    choreoseg::test::write_file(bvh_path,
                                "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Xposition\n}\nMOTION\nFrames: 1\n"
                                "Frame Time: 0.5\n3\n");
    const LoadedMocap b = load_mocap(bvh_path);
    EXPECT_EQ(b.format, "bvh");
    ASSERT_TRUE(b.bvh.has_value());
    EXPECT_DOUBLE_EQ(b.motion.fps, 2.0);
    EXPECT_DOUBLE_EQ(load_mocap(bvh_path, "auto", 50.0).motion.fps, 50.0);

    const auto junk = (tmp / "junk.dat").string();
    choreoseg::test::write_file(junk, "RIFF");
    EXPECT_THROW(load_mocap(junk), ParseError);
    // A forced format reads the file as that format, and reports its own errors.
    try {
        load_mocap(json_path, "bvh");
        FAIL();
    } catch (const ParseError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(json_path + ":1: expected HIERARCHY", 0), 0u) << e.what();
    }
    EXPECT_THROW(load_mocap(json_path, "dwm-json", -1.0), ParseError);
}

// Found by fuzzing (tests/fuzz/regressions/dwm_json/number_overflow): nlohmann reports a
// number beyond double's range as out_of_range, not parse_error; it must still name the file.
TEST(DwmJsonReader, NumberBeyondDoubleRangeIsAParseErrorNamingTheFile) {
    const std::string msg = dwm_error("7e777");
    EXPECT_EQ(msg.rfind("s.json: invalid JSON: number overflow", 0), 0u) << msg;
    EXPECT_EQ(msg.find("[json.exception"), std::string::npos) << msg;
}
