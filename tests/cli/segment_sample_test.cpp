// SPDX-License-Identifier: GPL-3.0-or-later
// `segment` on the bundled sample (data/sample, made by tools/gen with exact truth).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "support/test_support.h"

using choreoseg::test::run_cli;
using choreoseg::test::TempDir;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

double sample_offset() {
    return json::parse(choreoseg::test::read_file(choreoseg::test::sample_dir() / "truth.json"))["offset_s"]
        .get<double>();
}

json eval_f1(const fs::path& pred) {
    const auto r = run_cli({"eval", "boundaries", "--truth", (choreoseg::test::sample_dir() / "truth.json").string(),
                            "--pred", pred.string(), "--tolerance-beats", "0.5"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json::parse(r.out);
}
}  // namespace

TEST(SegmentSample, OkadaReachesF1OfAtLeast095AtHalfABeat) {
    ASSERT_TRUE(fs::exists(choreoseg::test::sample_dir() / "dance.bvh")) << "the committed sample is missing";
    TempDir d;
    const auto out = d / "seg.json";
    const auto r = run_cli({"segment", (choreoseg::test::sample_dir() / "dance.bvh").string(), "--audio",
                            (choreoseg::test::sample_dir() / "song.wav").string(), "--offset",
                            std::to_string(sample_offset()), "-o", out.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto s = eval_f1(out);
    EXPECT_GE(s["f1"].get<double>(), 0.95) << s.dump();
    // The motion cues add what the music alone cannot: beats4 and beats8 stay below.
    const auto b4 = d / "b4.json";
    ASSERT_EQ(run_cli({"segment", (choreoseg::test::sample_dir() / "dance.bvh").string(), "--audio",
                       (choreoseg::test::sample_dir() / "song.wav").string(), "--offset", std::to_string(sample_offset()),
                       "--method", "beats4", "-o", b4.string()})
                  .exit_code,
              0);
    EXPECT_LT(eval_f1(b4)["f1"].get<double>(), s["f1"].get<double>());
}

TEST(SegmentSample, HandBuiltGridAsThePaperDidGivesTheSameQuality) {
    TempDir d;
    const auto out = d / "seg.json";
    const auto truth = json::parse(choreoseg::test::read_file(choreoseg::test::sample_dir() / "truth.json"));
    const double first_beat = truth["beats"][0].get<double>();
    const auto r = run_cli({"segment", (choreoseg::test::sample_dir() / "dance.bvh").string(), "--bpm", "120",
                            "--first-beat", std::to_string(first_beat), "--offset",
                            std::to_string(sample_offset()), "-o", out.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_GE(eval_f1(out)["f1"].get<double>(), 0.95);
    const auto j = json::parse(choreoseg::test::read_file(out));
    for (std::size_t i = 1; i + 1 < j["segments"].size(); ++i) {  // whole beats between boundaries
        const double beats = j["segments"][i]["beats"].get<double>();
        EXPECT_NEAR(beats, std::round(beats), 1e-6) << i;
    }
}

TEST(SegmentSample, AutoOffsetRecoversTheOffsetWithinHalfABeat) {
    TempDir d;
    const auto out = d / "seg.json";
    const auto r = run_cli({"segment", (choreoseg::test::sample_dir() / "dance.bvh").string(), "--audio",
                            (choreoseg::test::sample_dir() / "song.wav").string(), "--auto-offset", "-o", out.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = json::parse(choreoseg::test::read_file(out));
    EXPECT_NEAR(j["offset_s"].get<double>(), sample_offset(), 0.25);  // half a beat at 120 bpm
    EXPECT_GT(j["offset_estimate"]["confidence"].get<double>(), 0.5);
    EXPECT_GE(eval_f1(out)["f1"].get<double>(), 0.95);
}
