// SPDX-License-Identifier: GPL-3.0-or-later
// A Dance-with-Melody take is always skeletons.json: its page is titled by its folder.
#include <gtest/gtest.h>

#include "support/test_support.h"

using namespace choreoseg::test;

TEST(ReportTitle, DanceWithMelodyTakesAreTitledByTheirFolder) {
    CHOREOSEG_REQUIRE_SHARED_DATA(take, "dance_with_melody/DANCE_W_1/skeletons.json");
    TempDir tmp;
    const auto svg = tmp / "t.svg";
    const auto r = run_cli({"plot", take.string(), "--bpm", "120", "--first-beat", "0", "-o", svg.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string text = read_file(svg);
    EXPECT_NE(text.find(">DANCE_W_1</text>"), std::string::npos) << text.substr(0, 600);
    EXPECT_EQ(text.find(">skeletons.json</text>"), std::string::npos);
}
