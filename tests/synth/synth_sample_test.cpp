// SPDX-License-Identifier: GPL-3.0-or-later
// End to end on the generated sample: segment it, compose a dance for a new tempo, and check
// the BVH with our reader and an independent one, the joins, and that it dances on the beat.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "choreoseg/motion/body_map.h"
#include "choreoseg/motion/bvh_reader.h"
#include "choreoseg/motion/detectors.h"
#include "choreoseg/motion/features.h"
#include "choreoseg/motion/forward_kinematics.h"
#include "synth_fixture.h"

namespace choreoseg::test {
namespace {

// ctest runs each test in its own process: the library and each run are made on first use,
// so a test pays only for what it reads.
class SynthSample : public ::testing::Test {
protected:
    static void TearDownTestSuite() {
        random_runs_.clear();
        match_run_.reset();
        lib_.reset();
    }
    static SampleLibrary& lib() {
        if (!lib_) lib_ = std::make_unique<SampleLibrary>();
        return *lib_;
    }
    static std::filesystem::path out(const std::string& name) { return lib().tmp().path() / name; }
    // 100 BPM, 64 beats from 0.6 s: the sample was danced at 120.
    static const SynthRun& match() {
        if (!match_run_)
            match_run_ = std::make_unique<SynthRun>(
                run_synth(lib().dir(), out("match.bvh"), {"--bpm", "100", "--beats", "64", "--first-beat", "0.6"}));
        return *match_run_;
    }
    static const SynthRun& random(int seed) {
        auto& r = random_runs_[seed];
        if (!r)
            r = std::make_unique<SynthRun>(run_synth(lib().dir(), out("random" + std::to_string(seed) + ".bvh"),
                                                     {"--bpm", "100", "--beats", "64", "--first-beat", "0.6", "--order",
                                                      "random", "--seed", std::to_string(seed)}));
        return *r;
    }

    static std::unique_ptr<SampleLibrary> lib_;
    static std::unique_ptr<SynthRun> match_run_;
    static std::map<int, std::unique_ptr<SynthRun>> random_runs_;
};
std::unique_ptr<SampleLibrary> SynthSample::lib_;
std::unique_ptr<SynthRun> SynthSample::match_run_;
std::map<int, std::unique_ptr<SynthRun>> SynthSample::random_runs_;

TEST_F(SynthSample, WritesABvhOurReaderLoadsWithTheExpectedFrames) {
    ASSERT_EQ(match().cli.exit_code, 0) << match().cli.err;
    const auto doc = motion::read_bvh(out("match.bvh").string());
    EXPECT_EQ(doc.joints.size(), 21u);
    EXPECT_NEAR(doc.frame_time_s, 1.0 / 60.0, 1e-9);
    // Audio time 0 to the last beat: 0.6 s + 64 beats at 0.6 s = 39 s, at 60 fps.
    EXPECT_EQ(doc.frames.rows(), static_cast<Eigen::Index>(std::lround(39.0 * 60.0)) + 1);
    EXPECT_NE(match().cli.out.find("beat alignment"), std::string::npos) << match().cli.out;
}

TEST_F(SynthSample, AnIndependentParserAgreesOnHierarchyChannelsAndFrames) {
    ASSERT_EQ(match().cli.exit_code, 0) << match().cli.err;
    const auto script = source_dir() / "tests/synth/bvh_check.py";
    const auto report = out("check.json"), err = out("check.err");
    const int rc = wait_process(spawn_process({"/usr/bin/python3", script.string(), out("match.bvh").string()},
                                              report.string(), err.string()));
    ASSERT_EQ(rc, 0) << read_file(err);
    const auto j = nlohmann::json::parse(read_file(report));
    EXPECT_EQ(j["joints"], 21);
    EXPECT_EQ(j["end_sites"], 5);
    EXPECT_EQ(j["channels"], 6 + 20 * 3);
    EXPECT_EQ(j["root_channels"], 6);
    EXPECT_EQ(j["frames"], std::lround(39.0 * 60.0) + 1);
    EXPECT_NEAR(j["frame_time"].get<double>(), 1.0 / 60.0, 1e-9);
    EXPECT_EQ(j["names"][0], "Hips");
}

TEST_F(SynthSample, ThePlanFillsEveryEightCountAndNamesEachJoinsCost) {
    ASSERT_EQ(match().cli.exit_code, 0) << match().cli.err;
    const auto& plan = match().plan;
    ASSERT_EQ(plan["slots"].size(), 8u);
    for (const auto& s : plan["slots"]) {
        EXPECT_EQ(s["beats"], 8);
        EXPECT_FALSE(s["held"].get<bool>());
        std::size_t beats = 0;
        for (const auto& k : s["pieces"]) beats += plan["pieces"][k.get<std::size_t>()]["beats"].get<std::size_t>();
        EXPECT_EQ(beats, 8u);
    }
    ASSERT_EQ(plan["joins"].size() + 1, plan["pieces"].size());
    for (const auto& j : plan["joins"]) {
        EXPECT_GE(j["cost_h"].get<double>(), 0.0);
        EXPECT_NEAR(j["cost_h"].get<double>(),
                    j["transition_h"].get<double>() + j["repeat_h"].get<double>() + j["continuation_h"].get<double>(),
                    1e-12);
    }
    // A piece's start is its first target beat: 0.6 s + 0.6 s per beat.
    for (const auto& p : plan["pieces"])
        EXPECT_NEAR(p["start_s"].get<double>(), 0.6 + 0.6 * p["first_beat"].get<double>(), 1e-9);
}

// Largest joint step over the frames around each join, measured here from our reader's FK.
struct Joins {
    double max_jump = 0.0, median_step = 0.0, max_root_step = 0.0, median_root_step = 0.0;
};
Joins measure_joins(const std::filesystem::path& bvh, const nlohmann::json& plan) {
    const auto m = motion::forward_kinematics(motion::read_bvh(bvh.string()));
    const double fps = m.fps;
    std::vector<double> steps, root;
    for (std::size_t f = 0; f + 1 < m.frame_count(); ++f) {
        double s = 0.0;
        for (std::size_t j = 0; j < m.joint_count(); ++j) s = std::max(s, (m.position(f + 1, j) - m.position(f, j)).norm());
        steps.push_back(s);
        Eigen::Vector3d r = m.position(f + 1, 0) - m.position(f, 0);
        r.y() = 0.0;
        root.push_back(r.norm());
    }
    Joins out;
    const double a = plan["output"]["dance_start_s"].get<double>(), b = plan["output"]["dance_end_s"].get<double>();
    std::vector<double> danced, danced_root;
    for (std::size_t s = 0; s < steps.size(); ++s)
        if (s / fps >= a && (s + 1) / fps <= b) danced.push_back(steps[s]), danced_root.push_back(root[s]);
    std::sort(danced.begin(), danced.end());
    std::sort(danced_root.begin(), danced_root.end());
    out.median_step = danced[danced.size() / 2];
    out.median_root_step = danced_root[danced_root.size() / 2];
    for (const auto& j : plan["joins"]) {
        const long c = std::lround(j["time_s"].get<double>() * fps);
        for (long s = c - 2; s <= c + 1; ++s) {
            out.max_jump = std::max(out.max_jump, steps[static_cast<std::size_t>(s)]);
            out.max_root_step = std::max(out.max_root_step, root[static_cast<std::size_t>(s)]);
        }
    }
    return out;
}

TEST_F(SynthSample, NoJoinJumpsMoreThanThreeTimesTheMedianFrameMotion) {
    ASSERT_EQ(match().cli.exit_code, 0) << match().cli.err;
    const Joins m = measure_joins(out("match.bvh"), match().plan);
    EXPECT_GT(m.median_step, 0.0);
    EXPECT_LE(m.max_jump, 3.0 * m.median_step) << m.max_jump << " vs median " << m.median_step;
    for (int seed = 1; seed <= 3; ++seed) {
        ASSERT_EQ(random(seed).cli.exit_code, 0) << random(seed).cli.err;
        const Joins r = measure_joins(out("random" + std::to_string(seed) + ".bvh"), random(seed).plan);
        EXPECT_LE(r.max_jump, 3.0 * r.median_step) << "random seed " << seed;
    }
}

TEST_F(SynthSample, TheRootDoesNotTeleportAtJoins) {
    // Random order joins primitives from anywhere on the floor: only the root carry-over keeps
    // the dancer in place. A teleport of even 5 cm would dwarf the sway of the hips (a few
    // millimetres a frame), so compare the joins with the 90th percentile of all root steps.
    for (int seed = 1; seed <= 3; ++seed) {
        const auto& run = random(seed);
        ASSERT_EQ(run.cli.exit_code, 0) << run.cli.err;
        const auto m = motion::forward_kinematics(motion::read_bvh(out("random" + std::to_string(seed) + ".bvh").string()));
        std::vector<double> steps;
        for (std::size_t f = 0; f + 1 < m.frame_count(); ++f) {
            Eigen::Vector3d r = m.position(f + 1, 0) - m.position(f, 0);
            r.y() = 0.0;
            steps.push_back(r.norm());
        }
        std::vector<double> sorted = steps;
        std::sort(sorted.begin(), sorted.end());
        const double p90 = sorted[sorted.size() * 9 / 10];
        ASSERT_GT(p90, 0.0);
        for (const auto& j : run.plan["joins"]) {
            const long c = std::lround(j["time_s"].get<double>() * m.fps);
            for (long s = c - 2; s <= c + 1; ++s)
                EXPECT_LE(steps[static_cast<std::size_t>(s)], 3.0 * p90) << "seed " << seed << " join at " << j["time_s"];
        }
        // And the dancer stays near where it started: no drift of a metre per join.
        const Eigen::Vector3d a = m.position(0, 0), b = m.position(m.frame_count() - 1, 0);
        EXPECT_LT(std::hypot(a.x() - b.x(), a.z() - b.z()), 200.0);
    }
}

TEST_F(SynthSample, FootfallsLandOnTheNewSongsBeats) {
    ASSERT_EQ(match().cli.exit_code, 0) << match().cli.err;
    const auto m = motion::forward_kinematics(motion::read_bvh(out("match.bvh").string()));
    const auto map = motion::resolve_body_map(m);
    const auto mc = motion::detect_candidates(motion::compute_features(m, map), map);
    ASSERT_GE(mc.footsteps.size(), 20u);
    std::size_t on_beat = 0;
    for (const auto& f : mc.footsteps) {
        const double t = static_cast<double>(f.frame) / m.fps;  // output frame 0 is audio time 0
        const double k = std::round((t - 0.6) / 0.6);
        if (std::fabs(t - (0.6 + 0.6 * k)) < 0.1) ++on_beat;
    }
    // At the sample's own tempo the detector lands 50 ms early on average; the steps are on the beat.
    EXPECT_GE(static_cast<double>(on_beat), 0.8 * static_cast<double>(mc.footsteps.size()))
        << on_beat << " of " << mc.footsteps.size();
}

TEST_F(SynthSample, MatchBeatsRandomOnJoinCostAndBeatAlignment) {
    ASSERT_EQ(match().cli.exit_code, 0) << match().cli.err;
    double random_cost = 0.0, random_align = 0.0;
    for (int seed = 1; seed <= 3; ++seed) {
        const auto& r = random(seed);
        ASSERT_EQ(r.cli.exit_code, 0) << r.cli.err;
        random_cost += r.plan["quality"]["mean_join_cost_h"].get<double>() / 3.0;
        random_align += r.plan["quality"]["beat_alignment"].get<double>() / 3.0;
    }
    const auto& q = match().plan["quality"];
    EXPECT_LT(q["mean_join_cost_h"].get<double>(), random_cost);
    EXPECT_GT(q["beat_alignment"].get<double>(), random_align);
    EXPECT_GT(q["beat_alignment"].get<double>(), 0.5);
}

TEST_F(SynthSample, StandingStillIsNoPrimitive) {
    ASSERT_EQ(match().cli.exit_code, 0) << match().cli.err;
    // The sample's last segment is the 2 beats the dancer stands after the dance (beat 66 of
    // the hand grid): whole beats on the grid, but no motion to compose with.
    const auto seg = read_json_file(lib().dir() / "dance.json");
    bool standing_segment = false;
    for (const auto& s : seg["segments"])
        if (s["start_beat"] == 66 && s["beats"] == 2.0) standing_segment = true;
    ASSERT_TRUE(standing_segment);
    const auto& prims = match().plan["library"]["primitive_list"];
    EXPECT_EQ(prims.size(), seg["segments"].size() - 2);  // neither the lead-in before beat 0 nor the stand
    for (const auto& p : prims) {
        EXPECT_NE(p["start_beat"], 66);
        EXPECT_GE(p["mean_joint_speed_h_per_s"].get<double>(), 0.05);
    }
}

TEST_F(SynthSample, TheSameSeedGivesTheSameDance) {
    const auto again = run_synth(lib().dir(), out("again.bvh"),
                                 {"--bpm", "100", "--beats", "64", "--first-beat", "0.6", "--order", "random", "--seed", "1"});
    ASSERT_EQ(again.cli.exit_code, 0) << again.cli.err;
    ASSERT_EQ(random(1).cli.exit_code, 0) << random(1).cli.err;
    EXPECT_EQ(read_file(out("again.bvh")), read_file(out("random1.bvh")));
}

TEST_F(SynthSample, OffsetStartsTheOutputLater) {
    const auto r = run_synth(lib().dir(), out("offset.bvh"),
                             {"--bpm", "100", "--beats", "64", "--first-beat", "0.6", "--offset", "5.4"});
    ASSERT_EQ(r.cli.exit_code, 0) << r.cli.err;
    // From 5.4 s (beat 8, an 8-count start) to 39 s: seven 8-counts.
    EXPECT_EQ(r.plan["slots"].size(), 7u);
    EXPECT_EQ(motion::read_bvh(out("offset.bvh").string()).frames.rows(), std::lround((39.0 - 5.4) * 60.0) + 1);
}

}  // namespace
}  // namespace choreoseg::test

namespace choreoseg::test {
namespace {

TEST(SynthAudio, SlotsAreTheEightCountsTheSongIsHeardToHave) {
    SampleLibrary lib;
    const auto song = source_dir() / "data/sample/song.wav";
    const auto r = run_synth(lib.dir(), lib.tmp() / "heard.bvh", {"--audio", song.string()});
    ASSERT_EQ(r.cli.exit_code, 0) << r.cli.err;
    // The song's true beats: time TAB position in bar.
    std::vector<double> truth;
    std::istringstream in(read_file(source_dir() / "data/sample/song.beats"));
    double t;
    int pos;
    while (in >> t >> pos) truth.push_back(t);
    ASSERT_EQ(truth.size(), 65u);
    std::size_t eight_counts = 0;
    for (const auto& s : r.plan["slots"]) eight_counts += s["eight_count"].get<bool>() ? 1 : 0;
    EXPECT_EQ(eight_counts, 8u);  // 64 beats of dance: eight 8-counts
    for (const auto& p : r.plan["pieces"]) {
        const double start = p["start_s"].get<double>();
        const double nearest = *std::min_element(truth.begin(), truth.end(), [&](double a, double b) {
            return std::fabs(a - start) < std::fabs(b - start);
        });
        EXPECT_NEAR(start, nearest, 0.03) << "a piece starts off the song's beats";
    }
    EXPECT_EQ(r.plan["target"]["audio"], song.string());
}

}  // namespace
}  // namespace choreoseg::test
