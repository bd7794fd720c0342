// SPDX-License-Identifier: GPL-3.0-or-later
// grid_for from each source: by hand (the span, the 8-count phase), from a beats file (and
// its re-pinned 8-counts), heard in the generated song, and the errors of each.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "choreoseg/pipeline/grid_for.h"
#include "choreoseg/pipeline/pipeline_error.h"
#include "generated_take.h"

namespace choreoseg::pipeline {
namespace {

bool contains_near(const std::vector<double>& ts, double t) {
    return std::any_of(ts.begin(), ts.end(), [&](double x) { return std::abs(x - t) < 1e-9; });
}

TEST(GridForHand, CoversTheSpanAndKeepsTheEightCountAtTheFirstBeat) {
    GridByHand spec;
    spec.bpm = 120.0;
    spec.meter = 4;
    spec.first_beat_s = 3.0;
    spec.from_s = -1.0;
    spec.to_s = 10.0;
    const auto m = grid_for(spec);
    EXPECT_EQ(m.source, GridSource::Hand);
    EXPECT_EQ(m.tracker, "manual");
    const auto& b = m.grid.beats;
    ASSERT_FALSE(b.empty());
    EXPECT_GE(b.front(), -1.0 - 1e-9);
    EXPECT_LT(b.front(), -1.0 + 0.5);  // nothing of the span is left uncovered
    EXPECT_GE(b.back(), 10.0 - 0.5);
    for (std::size_t i = 1; i < b.size(); ++i) EXPECT_NEAR(b[i] - b[i - 1], 0.5, 1e-9);
    const auto eights = m.grid.eight_count_times();
    EXPECT_TRUE(contains_near(eights, 3.0));
    EXPECT_FALSE(contains_near(eights, 1.0));  // 3 s back is not a whole 8-count (4 s)
    EXPECT_TRUE(contains_near(eights, 7.0));
}

TEST(GridForHand, FirstDownbeatMovesTheCountOne) {
    GridByHand spec;
    spec.bpm = 120.0;
    spec.first_beat_s = 1.0;
    spec.first_downbeat_s = 2.0;
    spec.from_s = 0.0;
    spec.to_s = 12.0;
    const auto m = grid_for(spec);
    EXPECT_TRUE(contains_near(m.grid.eight_count_times(), 2.0));
    EXPECT_FALSE(contains_near(m.grid.eight_count_times(), 1.0));
}

TEST(GridForFile, ReadsABeatsJsonAndRePinsItsEightCounts) {
    test::TempDir dir;
    const auto path = dir / "grid.json";
    test::write_file(path,
                     R"({"audio": {"path": "song.wav", "sample_rate": 22050, "channels": 1, "duration_s": 9.0},)"
                     R"( "tempo": {"bpm": 120.0, "confidence": 0.9}, "meter": 4,)"
                     R"( "beats": [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0],)"
                     R"( "downbeats": [0.5, 2.5, 4.5], "eight_counts": [0.5, 4.5], "tracker": "aubio"})");
    const auto m = grid_for(GridFromFile{path.string(), std::nullopt});
    EXPECT_EQ(m.source, GridSource::File);
    EXPECT_EQ(m.tracker, "aubio");
    ASSERT_TRUE(m.audio);
    EXPECT_EQ(m.audio->sample_rate, 22050);
    EXPECT_DOUBLE_EQ(m.audio->duration_s, 9.0);
    EXPECT_EQ(m.grid.beats.size(), 12u);
    EXPECT_EQ(m.grid.eight_count_times(), (std::vector<double>{0.5, 4.5}));

    const auto pinned = grid_for(GridFromFile{path.string(), 1.5});
    EXPECT_EQ(pinned.grid.beats, m.grid.beats);  // the beats stay
    EXPECT_TRUE(contains_near(pinned.grid.eight_count_times(), 1.5));
    EXPECT_FALSE(contains_near(pinned.grid.eight_count_times(), 0.5));
}

TEST(GridForFile, AFileThatIsNoBeatsJsonIsAnInputErrorNamingIt) {
    test::TempDir dir;
    const auto path = dir / "not-a-grid.json";
    test::write_file(path, R"({"boundaries": []})");
    try {
        grid_for(GridFromFile{path.string(), std::nullopt});
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": not a beats JSON", 0), 0u) << e.what();
    }
    test::write_file(path, "{\"beats\": [1.0,\n 0.5");
    EXPECT_THROW(grid_for(GridFromFile{path.string(), std::nullopt}), InputError);
}

TEST(GridForAudio, HearsTheGeneratedSongAndNamesItsTracker) {
    const auto m = grid_for(GridFromAudio{test::generated_take().wav, {}});
    EXPECT_EQ(m.source, GridSource::Audio);
    EXPECT_EQ(m.tracker, "choreoseg");
    ASSERT_TRUE(m.grid.tempo);
    EXPECT_NEAR(m.grid.tempo->bpm, 120.0, 1.0);
    ASSERT_TRUE(m.audio);
    EXPECT_EQ(m.audio->path, test::generated_take().wav);
    EXPECT_GT(m.novelty_rate_hz, 0.0);
    // The sample's first beat is at 1 s on the song's clock.
    EXPECT_TRUE(std::any_of(m.grid.beats.begin(), m.grid.beats.end(), [](double t) { return std::abs(t - 1.0) < 0.03; }));
}

TEST(GridForAudio, AFileThatIsNoAudioIsAnInputError) {
    EXPECT_THROW(grid_for(GridFromAudio{test::generated_take().bvh, {}}), InputError);
    EXPECT_THROW(grid_for(GridFromAudio{(test::generated_take().dir / "absent.wav").string(), {}}), InputError);
}

}  // namespace
}  // namespace choreoseg::pipeline
