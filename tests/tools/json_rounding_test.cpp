// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include "choreoseg/json_rounding.h"

using namespace choreoseg::cli;
using nlohmann::json;

TEST(JsonRounding, TimesTempiAndOthersByKey) {
    const json in = {{"start_s", 0.41999999999999993},
                     {"beats", {0.123456789, 1.00004999}},
                     {"tempo", {{"bpm", 130.040811}, {"confidence", 0.123456789}}},
                     {"manual_bpm", 64.9999},
                     {"fps", 30.00003},
                     {"frames", 1234},
                     {"tiny_negative_s", -0.00001},
                     {"label", "8-count"}};
    const json out = rounded_for_output(in);
    EXPECT_EQ(out["start_s"].dump(), "0.42");
    EXPECT_EQ(out["beats"].dump(), "[0.1235,1.0]");
    EXPECT_EQ(out["tempo"]["bpm"].dump(), "130.04");
    EXPECT_EQ(out["tempo"]["confidence"].dump(), "0.123457");
    EXPECT_EQ(out["manual_bpm"].dump(), "65.0");
    EXPECT_EQ(out["fps"].dump(), "30.0");
    EXPECT_EQ(out["frames"].dump(), "1234");
    EXPECT_EQ(out["tiny_negative_s"].dump(), "0.0");
    EXPECT_EQ(out["label"], "8-count");
}

TEST(JsonRounding, OutputTextIsIndentedWithANewline) {
    EXPECT_EQ(json_output_text(json{{"end_s", 2.00000001}}), "{\n  \"end_s\": 2.0\n}\n");
}
