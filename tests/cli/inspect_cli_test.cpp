// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg inspect` end to end, on BVH files the test writes itself.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "choreoseg/motion/bvh_writer.h"
#include "support/test_support.h"

using choreoseg::test::run_cli;
using choreoseg::test::TempDir;
using namespace choreoseg::motion;

namespace {

constexpr double kFps = 40.0;

// A Perfume-named skeleton, 6 s at 40 fps, standing still except the right elbow, which
// bends 60 deg during [2, 4) s: two symmetry switches, at frames 80 and 160.
BvhDocument bending_dancer() {
    BvhDocument d;
    auto add = [&](const std::string& name, int parent, Eigen::Vector3d offset) {
        BvhJoint j;
        j.name = name;
        j.parent = parent;
        j.offset = offset;
        j.channels = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
        d.joints.push_back(j);
        return static_cast<int>(d.joints.size()) - 1;
    };
    const int hips = add("Hips", -1, {0, 0, 0});
    d.joints[0].channels.insert(d.joints[0].channels.begin(), {Channel::Xposition, Channel::Yposition, Channel::Zposition});
    const int chest = add("Chest", hips, {0, 30, 0});
    add("Head", chest, {0, 35, 0});
    for (int side : {1, -1}) {
        const std::string s = side > 0 ? "Left" : "Right";
        const int sh = add(s + "Shoulder", chest, {18.0 * side, 15, 0});
        const int el = add(s + "Elbow", sh, {0, -28, 0});
        add(s + "Wrist", el, {0, -25, 0});
        const int hip = add(s + "Hip", hips, {10.0 * side, -5, 0});
        const int knee = add(s + "Knee", hip, {0, -41, 0});
        const int ankle = add(s + "Ankle", knee, {0, -41, 0});
        add(s + "Toe", ankle, {0, -6, 14});
    }
    const auto frames = static_cast<Eigen::Index>(6 * kFps);
    d.frame_time_s = 1.0 / kFps;
    d.frames = Eigen::MatrixXd::Zero(frames, static_cast<Eigen::Index>(d.channel_count()));
    const auto cols = d.channel_offsets();
    std::size_t right_elbow = 0;
    for (std::size_t j = 0; j < d.joints.size(); ++j)
        if (d.joints[j].name == "RightElbow") right_elbow = j;
    for (Eigen::Index f = 0; f < frames; ++f) {
        d.frames(f, 1) = 90.0;  // hips 90 high: toes on the floor at 3
        d.frames(f, 7) = 30.0 * std::sin(static_cast<double>(f) / kFps);  // the chest sways (Xrotation)
        if (f >= 80 && f < 160) d.frames(f, static_cast<Eigen::Index>(cols[right_elbow] + 1)) = 60.0;  // Xrotation
    }
    return d;
}

std::string write_dancer(const TempDir& tmp, const std::string& name) {
    const auto path = (tmp / name).string();
    std::ofstream out(path);
    write_bvh(bending_dancer(), out);
    return path;
}

void expect_one_line_error(const choreoseg::test::CliResult& r, const std::string& must_start_with) {
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(r.err.rfind("choreoseg inspect: " + must_start_with, 0), 0u) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
}

}  // namespace

TEST(InspectCli, PrintsTheSkeletonBodyMapAndCandidates) {
    TempDir tmp;
    const auto path = write_dancer(tmp, "dancer.bvh");
    const auto r = run_cli({"inspect", path});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["format"], "bvh");
    EXPECT_EQ(j["frames"], 240);
    EXPECT_DOUBLE_EQ(j["fps"].get<double>(), 40.0);
    EXPECT_DOUBLE_EQ(j["duration_s"].get<double>(), 5.975);
    EXPECT_EQ(j["joint_count"], 17);
    EXPECT_EQ(j["joints"][0], "Hips");
    EXPECT_EQ(j["body_map"]["left_elbow"], "LeftElbow");
    EXPECT_EQ(j["body_map"]["right_toe"], "RightToe");
    EXPECT_EQ(j["body_map"]["root"], "Hips");
    EXPECT_EQ(j["up_axis"], "y");
    EXPECT_EQ(j["units"], "cm");
    const auto& sym = j["detectors"]["symmetry"]["candidates"];
    ASSERT_EQ(sym.size(), 2u) << sym.dump();
    EXPECT_EQ(sym[0]["frame"], 80);
    EXPECT_EQ(sym[0]["becomes"], "asymmetric");
    EXPECT_NEAR(sym[0]["theta_dif_deg"].get<double>(), 60.0, 0.01);
    EXPECT_DOUBLE_EQ(sym[0]["time_s"].get<double>(), 2.0);
    EXPECT_EQ(sym[1]["frame"], 160);
    EXPECT_EQ(sym[1]["becomes"], "symmetric");
    EXPECT_EQ(j["detectors"]["symmetry"]["runs"].size(), 3u);
    // Feet never move: each is planted from frame 0 to the end, with no touch-down.
    EXPECT_TRUE(j["detectors"]["footsteps"]["candidates"].empty());
    ASSERT_EQ(j["detectors"]["footsteps"]["contacts"]["left"].size(), 1u);
    EXPECT_EQ(j["detectors"]["footsteps"]["contacts"]["left"][0]["end_frame"], 239);
    EXPECT_TRUE(j["detectors"]["motion_beats"].contains("candidates"));
    EXPECT_TRUE(j["warnings"].empty()) << j["warnings"].dump();
}

TEST(InspectCli, WritesToAFileAndHonoursFpsAndJointOverrides) {
    TempDir tmp;
    const auto path = write_dancer(tmp, "dancer.bvh");
    const auto out = (tmp / "inspect.json").string();
    const auto r = run_cli({"inspect", path, "--fps", "80", "--joint", "left_elbow=RightElbow", "-o", out});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.out.empty());
    const auto j = nlohmann::json::parse(choreoseg::test::read_file(out));
    EXPECT_DOUBLE_EQ(j["fps"].get<double>(), 80.0);
    EXPECT_EQ(j["body_map"]["left_elbow"], "RightElbow");
    EXPECT_EQ(j["body_map_found_by"]["left_elbow"], "override");
}

TEST(InspectCli, MalformedBvhIsOneLineNamingFileAndLine) {
    TempDir tmp;
    const auto path = write_dancer(tmp, "bad.bvh");
    std::string text = choreoseg::test::read_file(path);
    const auto last = text.rfind('\n', text.size() - 2);
    text.resize(last + 10);  // cut the last frame short
    choreoseg::test::write_file(path, text);
    const auto out = (tmp / "never.json").string();
    const auto r = run_cli({"inspect", path, "-o", out});
    const auto lines = std::count(text.begin(), text.end(), '\n') + 1;
    expect_one_line_error(r, path + ":" + std::to_string(lines) + ": frame 239 has ");
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(InspectCli, UnmappableSkeletonSaysHowToOverride) {
    TempDir tmp;
    BvhDocument d = bending_dancer();
    for (std::size_t j = 0; j < d.joints.size(); ++j) d.joints[j].name = "bone" + std::to_string(j);
    const auto path = (tmp / "anon.bvh").string();
    std::ofstream(path) << [&] {
        std::ostringstream s;
        write_bvh(d, s);
        return s.str();
    }();
    const auto r = run_cli({"inspect", path});
    expect_one_line_error(r, path + ": cannot find the body role(s) ");
    EXPECT_NE(r.err.find("--joint"), std::string::npos);
}

TEST(InspectCli, BadOptionsAreUsageErrors) {
    TempDir tmp;
    const auto path = write_dancer(tmp, "dancer.bvh");
    EXPECT_EQ(run_cli({"inspect", path, "--mocap-format", "fbx"}).exit_code, 2);
    EXPECT_EQ(run_cli({"inspect", path, "--fps", "0"}).exit_code, 2);
    EXPECT_EQ(run_cli({"inspect", path, "--joint", "left_pinky=Hips"}).exit_code, 2);
    EXPECT_EQ(run_cli({"inspect", path, "--joint", "nonsense"}).exit_code, 2);
}

TEST(InspectCli, ForcedFormatReadsThatFormat) {
    TempDir tmp;
    const auto path = write_dancer(tmp, "dancer.bvh");
    const auto r = run_cli({"inspect", path, "--mocap-format", "dwm-json"});
    expect_one_line_error(r, path + ":1: invalid JSON");
}

TEST(InspectCli, DanceWithMelodyWaltzWarnsAboutTheFrameRate) {
    CHOREOSEG_REQUIRE_SHARED_DATA(path, "dance_with_melody/DANCE_W_1/skeletons.json");
    // At the upstream README's 25 fps; the config.json beside it gives the real clock (5.9 fps).
    const auto r = run_cli({"inspect", path.string(), "--fps", "25"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["format"], "dwm-json");
    EXPECT_EQ(j["frames"], 340);
    EXPECT_EQ(j["body_map"]["left_elbow"], "left_elbow");
    ASSERT_EQ(j["warnings"].size(), 1u);
    EXPECT_NE(j["warnings"][0].get<std::string>().find("frame rate"), std::string::npos);
    const auto own_clock = run_cli({"inspect", path.string()});
    ASSERT_EQ(own_clock.exit_code, 0) << own_clock.err;
    EXPECT_TRUE(nlohmann::json::parse(own_clock.out)["warnings"].empty()) << own_clock.out;
    // The cha-cha on its own clock (26.3 fps) raises no warning.
    const auto c = run_cli({"inspect", (path.parent_path().parent_path() / "DANCE_C_2" / "skeletons.json").string()});
    ASSERT_EQ(c.exit_code, 0);
    EXPECT_TRUE(nlohmann::json::parse(c.out)["warnings"].empty());
}

// inspect reads a take the way segment does (the pipeline's read_take): a take too short to
// have any motion is refused by both, with the same words.
TEST(InspectCli, ReadsATakeTheWaySegmentDoes) {
    TempDir tmp;
    auto d = bending_dancer();
    d.frames.conservativeResize(1, d.frames.cols());
    const auto path = (tmp / "one.bvh").string();
    {
        std::ofstream out(path);
        write_bvh(d, out);
    }
    const auto inspected = run_cli({"inspect", path});
    expect_one_line_error(inspected, path + ": the take has 1 frame(s); its motion needs at least 2");
    const auto segmented = run_cli({"segment", path, "--bpm", "120"});
    EXPECT_EQ(segmented.exit_code, 1);
    EXPECT_EQ(segmented.err.substr(segmented.err.find(": ") + 2), inspected.err.substr(inspected.err.find(": ") + 2));
}
