// SPDX-License-Identifier: GPL-3.0-or-later
// C3D input end to end: `inspect` reports the markers' body map and gaps, `segment` cuts a
// C3D take, and a broken C3D is a one-line input error.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/c3d_writer.h"
#include "support/test_support.h"

using choreoseg::test::run_cli;
using choreoseg::test::TempDir;

namespace {

std::string write_take(const TempDir& tmp, const std::string& name, std::size_t frames, bool with_gap) {
    choreoseg::test::C3dSpec s = choreoseg::test::vicon_marker_take(frames);
    if (with_gap) s.gaps = {{10, 5}, {11, 5}};  // RWRA missing for two frames
    const auto path = (tmp / name).string();
    choreoseg::test::write_file(path, choreoseg::test::c3d_bytes(s));
    return path;
}

}  // namespace

TEST(C3dCli, InspectReportsTheMarkerBodyMapAndTheGaps) {
    TempDir tmp;
    const auto path = write_take(tmp, "take.c3d", 240, true);
    const auto r = run_cli({"inspect", path});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["format"], "c3d");
    EXPECT_EQ(j["frames"], 240);
    EXPECT_DOUBLE_EQ(j["fps"].get<double>(), 80.0);
    EXPECT_EQ(j["joint_count"], 18);
    EXPECT_EQ(j["body_map"]["left_elbow"], "vsk:LELB");
    EXPECT_EQ(j["body_map"]["right_wrist"], "vsk:RWRA");
    EXPECT_EQ(j["body_map_found_by"]["right_elbow"], "marker");
    EXPECT_EQ(j["up_axis"], "z");
    EXPECT_EQ(j["units"], "mm");
    EXPECT_EQ(j["gaps"]["filled_frames"], 2);
    EXPECT_EQ(j["gaps"]["by_joint"], nlohmann::json({{"vsk:RWRA", 2}}));
}

TEST(C3dCli, SegmentCutsAC3dTakeOnAHandGrid) {
    TempDir tmp;
    const auto path = write_take(tmp, "take.c3d", 800, false);
    const auto r = run_cli({"segment", path, "--bpm", "120", "--first-beat", "0", "--method", "beats4"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["mocap"]["format"], "c3d");
    EXPECT_EQ(j["mocap"]["frames"], 800);
    // 10 s at 120 bpm in 4-beat units: boundaries every 2 s.
    ASSERT_TRUE(j.contains("segments"));
    EXPECT_GE(j["segments"].size(), 4u);
}

TEST(C3dCli, BrokenC3dIsAOneLineInputError) {
    TempDir tmp;
    const auto path = (tmp / "cut.c3d").string();
    choreoseg::test::write_file(path, choreoseg::test::c3d_bytes(choreoseg::test::vicon_marker_take(50)).substr(0, 300));
    const auto r = run_cli({"inspect", path});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_NE(r.err.find(path + ": truncated C3D header"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
}

TEST(C3dCli, MocapFormatListsC3dFromTheReaderTable) {
    const auto r = run_cli({"inspect", "--help"});
    EXPECT_NE(r.out.find("c3d (C3D)"), std::string::npos) << r.out;
    TempDir tmp;
    const auto path = write_take(tmp, "take.bin", 20, false);
    const auto forced = run_cli({"inspect", path, "--mocap-format", "c3d"});
    EXPECT_EQ(forced.exit_code, 0) << forced.err;
}
