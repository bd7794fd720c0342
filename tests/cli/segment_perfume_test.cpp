// SPDX-License-Identifier: GPL-3.0-or-later
// `segment` on the paper's own dancers (../shared/data/perfume) with the tempo given by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "support/test_support.h"

using choreoseg::test::run_cli;
using nlohmann::json;

TEST(SegmentPerfume, HandBuiltGridGivesWholeBeatSegmentsOfAtLeastTwoBeats) {
    CHOREOSEG_REQUIRE_SHARED_DATA(perfume, "perfume");
    // 130 bpm from SOURCES.md; the first beat 0.42 s from the dancers' own motion beats
    // (--auto-offset over +-0.25 s on a grid from 0 puts all three within 0.05 s of it).
    // The learned decision (the default) and the hand-set rules.
    for (const bool learned : {true, false}) {
        const auto r = run_cli({"segment", (perfume / "aachan.bvh").string(), "--bpm", "130", "--first-beat", "0.42",
                                learned ? "--learned-decision" : "--no-learned-decision"});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const auto j = json::parse(r.out);
        const auto& s = j["segments"];
        // 70 s at 130 bpm is ~150 beats; primitives are a few beats long. The learned decision,
        // fitted on ballroom dances, cuts this take into 14 (docs/segmentation-accuracy.md, "It
        // does not carry to Perfume"): fewer than beats8's 19, so only the rules are held to 20.
        ASSERT_GT(s.size(), learned ? 10u : 20u);
        for (std::size_t i = 1; i + 1 < s.size(); ++i) {
            const double beats = s[i]["beats"].get<double>();
            EXPECT_NEAR(beats, std::round(beats), 1e-6) << "segment " << i;
            EXPECT_GE(beats, 2.0) << "segment " << i;
        }
        for (const auto& b : j["boundaries"]) EXPECT_TRUE(b["beat"].is_number());
    }
}

TEST(SegmentPerfume, TheThreeDancersShareTheirBeatPhase) {
    CHOREOSEG_REQUIRE_SHARED_DATA(perfume, "perfume");
    std::vector<double> offsets;
    for (const char* who : {"aachan.bvh", "kashiyuka.bvh", "nocchi.bvh"}) {
        const auto r = run_cli({"segment", (perfume / who).string(), "--bpm", "130", "--first-beat",
                                "0", "--auto-offset", "--offset-range", "0.25"});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        offsets.push_back(json::parse(r.out)["offset_s"].get<double>());
    }
    // They dance in sync (SOURCES.md: lag <= 3 frames = 0.075 s), so their phases agree.
    for (double o : offsets) EXPECT_NEAR(o, offsets[0], 0.075);
}
