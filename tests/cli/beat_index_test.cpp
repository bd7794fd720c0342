// SPDX-License-Identifier: GPL-3.0-or-later
// One convention for beat indices (a boundary's "beat", a segment's "start_beat"): they
// index grid.beats of the same JSON, and that list starts at the first beat at or after
// audio time 0, for a grid built by hand as for a heard one.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/test_support.h"

using namespace choreoseg::test;

TEST(BeatIndex, HandGridCountsFromTheFirstBeatOfTheMusic) {
    const auto sample = source_dir() / "data" / "sample";
    // The take starts 9 s into the song; the beat given is at 10 s.
    const auto r = run_cli({"segment", (sample / "dance.bvh").string(), "--bpm", "120", "--first-beat", "10",
                            "--offset", "9", "--format", "json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    const auto& beats = j["grid"]["beats"];
    ASSERT_GT(beats.size(), 20u);
    EXPECT_GE(beats[0].get<double>(), 0.0);
    EXPECT_LT(beats[0].get<double>(), 0.5) << "the first beat of the music is within one period of 0";
    // Beat 20 is 10 s: the one given.
    EXPECT_NEAR(beats[20].get<double>(), 10.0, 1e-4);
    for (const auto& b : j["boundaries"]) {
        if (b["beat"].is_null()) continue;
        EXPECT_NEAR(beats[b["beat"].get<std::size_t>()].get<double>(), b["audio_time_s"].get<double>(), 0.02) << b;
    }
    for (const auto& s : j["segments"]) {
        if (s["start_beat"].is_null()) continue;
        EXPECT_NEAR(beats[s["start_beat"].get<std::size_t>()].get<double>(), s["start_s"].get<double>() + 9.0, 0.02)
            << s;
    }
}
