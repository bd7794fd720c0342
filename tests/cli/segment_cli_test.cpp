// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg segment` end to end: the output contract, grids by hand, formats, clips.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "segment_fixture.h"
#include "support/test_support.h"

using choreoseg::test::run_cli;
using choreoseg::test::TempDir;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {
struct Inputs {
    TempDir dir;
    std::string bvh = (dir / "dance.bvh").string();
    std::string wav = (dir / "song.wav").string();
    Inputs(std::size_t frames = 500, double song_s = 14.0) {
        choreoseg::test::write_bvh_file(bvh, choreoseg::test::stepping_dancer(frames));
        choreoseg::test::write_click_wav(wav, song_s, 120.0, 0.5);
    }
};

json run_json(const std::vector<std::string>& args) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.exit_code == 0 ? json::parse(r.out) : json();
}
}  // namespace

TEST(SegmentCli, JsonFollowsTheOutputContract) {
    Inputs in;
    const auto j = run_json({"segment", in.bvh, "--audio", in.wav});
    ASSERT_TRUE(j.is_object());
    EXPECT_EQ(j["mocap"]["path"], in.bvh);
    EXPECT_EQ(j["mocap"]["format"], "bvh");
    EXPECT_EQ(j["mocap"]["frames"], 500);
    EXPECT_DOUBLE_EQ(j["mocap"]["fps"].get<double>(), 50.0);
    EXPECT_TRUE(j["audio"].is_object());
    EXPECT_TRUE(j["grid"]["beats"].is_array());
    EXPECT_GT(j["grid"]["beats"].size(), 20u);
    EXPECT_EQ(j["offset_s"], 0.0);
    EXPECT_EQ(j["method"], "okada");
    EXPECT_EQ(j["parameters"]["snap_window_beats"], 0.25);
    EXPECT_EQ(j["parameters"]["min_segment_beats"], 2.0);
    ASSERT_FALSE(j["boundaries"].empty());
    for (const auto& b : j["boundaries"]) {
        for (const char* k : {"time_s", "audio_time_s", "frame", "beat", "sources"})
            EXPECT_TRUE(b.contains(k)) << k;
        EXPECT_FALSE(b["sources"].empty());
        if (b["beat"].is_number()) {  // a snapped boundary sits on its grid beat
            EXPECT_NEAR(b["audio_time_s"].get<double>(),
                        j["grid"]["beats"][b["beat"].get<std::size_t>()].get<double>(), 1e-3);
        }
    }
    const auto& s = j["segments"];
    ASSERT_FALSE(s.empty());
    EXPECT_EQ(s.front()["start_frame"], 0);
    EXPECT_EQ(s.back()["end_frame"], 499);
    for (std::size_t i = 1; i < s.size(); ++i)
        EXPECT_EQ(s[i]["start_frame"], s[i - 1]["end_frame"].get<int>() + 1);
    for (const char* k : {"start_s", "end_s", "start_frame", "end_frame", "beats", "label"})
        EXPECT_TRUE(s.front().contains(k)) << k;
}

TEST(SegmentCli, HandBuiltGridGivesWholeBeatSegmentsAndNullAudio) {
    Inputs in;
    const auto j =
        run_json({"segment", in.bvh, "--bpm", "120", "--first-beat", "0.5", "--method", "beats4"});
    EXPECT_TRUE(j["audio"].is_null());
    EXPECT_EQ(j["grid"]["tracker"], "manual");
    const auto& s = j["segments"];
    ASSERT_GE(s.size(), 4u);
    // First segment: frame 0 to the first 4-beat line at 0.5 s; then whole 4-beat segments.
    EXPECT_DOUBLE_EQ(s[1]["start_s"].get<double>(), 0.5);
    for (std::size_t i = 1; i + 1 < s.size(); ++i)
        EXPECT_DOUBLE_EQ(s[i]["beats"].get<double>(), 4.0);
}

TEST(SegmentCli, MeterAndOffsetShapeTheHandBuiltGrid) {
    Inputs in;
    const auto j = run_json({"segment", in.bvh, "--bpm", "120", "--first-beat", "1.0", "--meter",
                             "3", "--offset", "0.5", "--method", "beats8"});
    // 3/4: an "8-count" is two bars, six beats = 3 s; audio 1.0 s is mocap 0.5 s.
    const auto& b = j["boundaries"];
    ASSERT_GE(b.size(), 3u);
    EXPECT_NEAR(b[0]["time_s"].get<double>(), 0.5, 1e-9);
    EXPECT_NEAR(b[0]["audio_time_s"].get<double>(), 1.0, 1e-9);
    EXPECT_NEAR(b[1]["time_s"].get<double>(), 3.5, 1e-9);
    EXPECT_EQ(b[0]["frame"], 25);
    EXPECT_EQ(j["offset_s"], 0.5);
}

// Without --audio or --bpm the grid comes from the motion (the dancer steps every beat at
// 120 bpm) and stderr says so; a take without a beat of its own is refused
// (motion_grid_cli_test.cpp, AStandingTakeHasNoBeat).
TEST(SegmentCli, WithoutAudioOrBpmSegmentsOnTheMotionsBeat) {
    Inputs in;
    const auto r = run_cli({"segment", in.bvh});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("beat seen in the motion"), std::string::npos) << r.err;
    const auto j = json::parse(r.out);
    EXPECT_EQ(j["grid"]["tracker"], "motion");
    EXPECT_NEAR(j["grid"]["tempo"]["bpm"].get<double>(), 120.0, 2.4);
}

TEST(SegmentCli, EveryDefaultIsOverridableAndReported) {
    Inputs in;
    const auto j =
        run_json({"segment", in.bvh, "--bpm", "120", "--snap-window-beats", "0.1",
                  "--min-segment-beats", "3", "--footstep-interval-tolerance-beats", "0.5",
                  "--footstep-min-equal-intervals", "3", "--merge-window-beats", "1"});
    EXPECT_EQ(j["parameters"]["snap_window_beats"], 0.1);
    EXPECT_EQ(j["parameters"]["min_segment_beats"], 3.0);
    EXPECT_EQ(j["parameters"]["footstep_interval_tolerance_beats"], 0.5);
    EXPECT_EQ(j["parameters"]["footstep_min_equal_intervals"], 3);
    EXPECT_EQ(j["parameters"]["merge_window_beats"], 1.0);
    const auto r = run_json({"segment", in.bvh, "--bpm", "120", "--repetition-threshold", "0.5",
                             "--repetition-gates-cues", "false", "--repetition-similarity-width", "1.2",
                             "--repetition-min-lag-beats", "16", "--repetition-samples-per-beat", "2"});
    EXPECT_EQ(r["parameters"]["repetition_threshold"], 0.5);
    EXPECT_EQ(r["parameters"]["repetition_gates_cues"], false);
    EXPECT_EQ(r["parameters"]["repetition_similarity_width"], 1.2);
    EXPECT_EQ(r["parameters"]["repetition_min_lag_beats"], 16.0);
    EXPECT_EQ(r["parameters"]["repetition_samples_per_beat"], 2);
    // okada-paper turns our additions off; asking for one with it is refused, not ignored.
    EXPECT_EQ(run_cli({"segment", in.bvh, "--bpm", "120", "--method", "okada-paper", "--min-segment-beats", "3"})
                  .exit_code,
              2);
    const auto p = run_json({"segment", in.bvh, "--bpm", "120", "--method", "okada-paper"});
    EXPECT_EQ(p["parameters"]["min_segment_beats"], 0.0);
    EXPECT_GT(p["parameters"]["repetition_threshold"].get<double>(), 1.0);  // the paper has no repetition cue
    EXPECT_EQ(p["parameters"]["repetition_gates_cues"], false);
    EXPECT_EQ(p["method"], "okada-paper");
    EXPECT_EQ(run_cli({"segment", in.bvh, "--bpm", "120", "--snap-window-beats", "0.7"}).exit_code,
              2);
    EXPECT_EQ(run_cli({"segment", in.bvh, "--bpm", "120", "--method", "nope"}).exit_code, 2);
}

// A dancer who knows where "one" is pins the heard 8-counts there; the heard beats stay. The
// same works on a beats JSON given with --grid.
TEST(SegmentCli, FirstDownbeatPinsTheHeardEightCounts) {
    Inputs in;
    const auto heard = run_json({"segment", in.bvh, "--audio", in.wav});
    ASSERT_TRUE(heard["grid"]["beats"].size() >= 16u);
    const double one = heard["grid"]["beats"][5].get<double>();  // not an 8-count start when heard
    for (const auto& args : {std::vector<std::string>{"segment", in.bvh, "--audio", in.wav},
                             std::vector<std::string>{"segment", in.bvh, "--grid", ""}}) {
        auto a = args;
        if (a[2] == "--grid") {
            const std::string grid = (in.dir / "grid.json").string();
            ASSERT_EQ(run_cli({"beats", in.wav, "-o", grid}).exit_code, 0);
            a[3] = grid;
        }
        a.insert(a.end(), {"--first-downbeat", std::to_string(one)});
        const auto j = run_json(a);
        EXPECT_EQ(j["grid"]["beats"], heard["grid"]["beats"]) << a[2];
        bool pinned = false;
        for (const auto& t : j["grid"]["eight_counts"]) pinned |= std::abs(t.get<double>() - one) < 1e-6;
        EXPECT_TRUE(pinned) << a[2];
        for (const auto& b : j["boundaries"])
            if (b["beat"].is_number() && b["beat"].get<int>() == 5) {
                bool eight = false;
                for (const auto& s : b["sources"]) eight |= s == "eight_count";
                EXPECT_TRUE(eight) << a[2];
            }
    }
    bool was_eight = false;
    for (const auto& t : heard["grid"]["eight_counts"]) was_eight |= std::abs(t.get<double>() - one) < 1e-6;
    EXPECT_FALSE(was_eight);
}

// The segment JSON says whether the heard grid was counted as the dancer counts it. The
// sample's dancer follows its song and counts where the song does: nothing moves.
TEST(SegmentCli, SaysWhatTheDancerChangedInTheHeardGrid) {
    const auto sample = choreoseg::test::sample_dir();
    const std::string bvh = (sample / "dance.bvh").string(), wav = (sample / "song.wav").string();
    const auto counted = run_json({"segment", bvh, "--audio", wav, "--offset", "0.25"});
    EXPECT_EQ(counted["parameters"]["count_with_dancer"], true);
    ASSERT_TRUE(counted["dancer_count"].is_object()) << counted["dancer_count"];
    EXPECT_TRUE(counted["dancer_count"]["heard_bpm"].is_null()) << "same tempo: heard once";
    EXPECT_EQ(counted["dancer_count"]["moved_beats"], 0);
    const auto as_heard = run_json({"segment", bvh, "--audio", wav, "--offset", "0.25", "--no-count-with-dancer"});
    EXPECT_EQ(as_heard["parameters"]["count_with_dancer"], false);
    EXPECT_TRUE(as_heard["dancer_count"].is_null());
    EXPECT_EQ(as_heard["grid"], counted["grid"]);
    const auto hand = run_json({"segment", bvh, "--bpm", "120"});
    EXPECT_FALSE(hand.contains("dancer_count")) << "no song: nothing to count";
}

// okada reports the repetition cue's evidence, one value per grid beat (null outside the
// take); a method that does not use the cue reports none.
TEST(SegmentCli, OkadaReportsTheRepetitionEvidencePerBeat) {
    const std::string sample = (choreoseg::test::source_dir() / "data" / "sample").string();
    const auto j = run_json({"segment", sample + "/dance.bvh", "--audio", sample + "/song.wav", "--offset", "0.25"});
    ASSERT_TRUE(j.contains("repetition_change"));
    ASSERT_EQ(j["repetition_change"].size(), j["grid"]["beats"].size());
    for (const auto& b : j["boundaries"]) {
        bool repetition = false;
        for (const auto& s : b["sources"]) repetition |= s == "repetition";
        if (repetition) {
            EXPECT_GE(j["repetition_change"][b["beat"].get<std::size_t>()].get<double>(), 0.35);
        }
    }
    const double take_end_s = 0.25 + (j["mocap"]["frames"].get<double>() - 1) / j["mocap"]["fps"].get<double>();
    for (std::size_t i = 0; i < j["grid"]["beats"].size(); ++i) {
        const double t = j["grid"]["beats"][i].get<double>();
        if (t < 0.2 || t > take_end_s + 0.05) {
            EXPECT_TRUE(j["repetition_change"][i].is_null()) << "beat " << i;
        }
    }
    for (const char* m : {"beats4", "okada-paper"}) {
        const auto other = run_json({"segment", sample + "/dance.bvh", "--audio", sample + "/song.wav", "--offset", "0.25",
                                     "--method", m});
        EXPECT_FALSE(other.contains("repetition_change")) << m;
    }
}

TEST(SegmentCli, CsvAndLabelsFormats) {
    Inputs in;
    TempDir out;
    const auto csv_path = (out / "seg.csv").string();
    ASSERT_EQ(run_cli({"segment", in.bvh, "--bpm", "120", "--offset", "2", "--method", "beats8",
                       "--format", "csv", "-o", csv_path})
                  .exit_code,
              0);
    const auto csv = choreoseg::test::read_file(csv_path);
    EXPECT_EQ(csv.rfind("index,start_s,end_s,", 0), 0u) << csv;
    // Beats8 from beat 0 at audio 0: 8-counts at audio 4, 8 -> mocap 2, 6: three segments.
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
    const auto r = run_cli({"segment", in.bvh, "--bpm", "120", "--offset", "2", "--method",
                            "beats8", "--format", "labels"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // Labels are on the audio timeline: the take starts at audio 2 s.
    EXPECT_EQ(r.out.rfind("2.000000\t4.000000\t", 0), 0u) << r.out;
}

TEST(SegmentCli, ClipsAreBvhFilesNamedByIndexAndStartBeat) {
    Inputs in;
    TempDir out;
    const auto clips = out / "clips";
    const auto j = run_json({"segment", in.bvh, "--bpm", "120", "--first-beat", "0.5", "--method",
                             "beats4", "--clips", clips.string()});
    const auto& s = j["segments"];
    std::size_t frames = 0;
    fs::path second;
    for (std::size_t i = 0; i < s.size(); ++i) {
        char idx[32];
        std::snprintf(idx, sizeof idx, "_%03zu_", i);
        const std::string beat = s[i]["start_beat"].is_null()
                                     ? "offbeat"
                                     : std::to_string(s[i]["start_beat"].get<int>());
        const auto p = clips / ("dance" + std::string(idx) + beat + ".bvh");
        ASSERT_TRUE(fs::exists(p)) << p;
        const auto text = choreoseg::test::read_file(p);
        const auto n =
            s[i]["end_frame"].get<std::size_t>() - s[i]["start_frame"].get<std::size_t>() + 1;
        EXPECT_NE(text.find("Frames: " + std::to_string(n)), std::string::npos) << p;
        frames += n;
        if (i == 1) second = p;
    }
    EXPECT_EQ(frames, 500u);
    // Each clip reads back as a take of its own.
    const auto r = run_cli({"inspect", second.string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(SegmentCli, AutoOffsetReportsItsEstimate) {
    Inputs in;
    const auto j =
        run_json({"segment", in.bvh, "--audio", in.wav, "--auto-offset", "--offset-range", "2"});
    ASSERT_TRUE(j.contains("offset_estimate"));
    const double est = j["offset_s"].get<double>();
    EXPECT_LE(std::fabs(est), 2.0 + 1e-9);
    EXPECT_EQ(j["offset_estimate"]["offset_s"].get<double>(), est);
    EXPECT_GE(j["offset_estimate"]["confidence"].get<double>(), 0.0);
    EXPECT_LE(j["offset_estimate"]["confidence"].get<double>(), 1.0);
    EXPECT_EQ(j["parameters"]["auto_offset"], true);
}
