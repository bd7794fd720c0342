// SPDX-License-Identifier: GPL-3.0-or-later
// Every warning the segmentation pipeline gives for an item lands in that item's warnings
// (summary and stderr lines above the progress bar), not as a stray `choreoseg segment:` line.
#include <gtest/gtest.h>

#include <string>

#include "batch_e2e_support.h"
#include "batch_fixture.h"
#include "support/test_support.h"

namespace {

using namespace choreoseg::test;

TEST(BatchWarnings, TheDancerNotFollowingTheSongIsAnItemWarning) {
    TempDir dir;
    // The sample's dancer moves at 120 BPM; a 96 BPM click is neither that, half nor double.
    write_click_wav(dir / "click96.wav", 96.0, 40.0);
    const auto dance = (source_dir() / "data" / "sample" / "dance.bvh").string();
    write_file(dir / "manifest.csv", "id,mocap,audio,offset_s\nslow," + dance + ",click96.wav,0.25\n");
    const auto r = run_cli({"batch", (dir / "manifest.csv").string(), "--out", (dir / "out").string(), "--jobs", "1"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto summary = load_json(dir / "out" / "summary.json");
    ASSERT_EQ(summary.at("items").size(), 1u);
    const auto& warnings = summary["items"][0].at("warnings");
    bool found = false;
    for (const auto& w : warnings) found |= w.get<std::string>().find("does not follow the music") != std::string::npos;
    EXPECT_TRUE(found) << warnings.dump();
    EXPECT_EQ(r.err.find("choreoseg segment:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("does not follow the music"), std::string::npos) << r.err;  // shown, as the item's
}

}  // namespace
