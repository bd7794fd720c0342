// SPDX-License-Identifier: GPL-3.0-or-later
// The tunables declared in the parameter tables, at the command line: a value out of its
// range is refused naming the flag and the range, and a value set by flag changes the run
// and is echoed under its key.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "segment_fixture.h"
#include "support/test_support.h"

using choreoseg::test::run_cli;
using choreoseg::test::TempDir;
using nlohmann::json;

namespace {

struct ParamFlagsTake {
    TempDir dir;
    std::string bvh = (dir / "dance.bvh").string();
    ParamFlagsTake() { choreoseg::test::write_bvh_file(bvh, choreoseg::test::stepping_dancer(500)); }
};

json param_flags_run(const std::vector<std::string>& args) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.exit_code == 0 ? json::parse(r.out) : json();
}

}  // namespace

TEST(ParameterFlags, OutOfRangeIsAUsageErrorNamingFlagAndRange) {
    const struct {
        std::vector<std::string> args;
        std::string expected;
    } cases[] = {
        {{"segment", "no.bvh", "--bpm", "120", "--symmetry-threshold-deg", "200"},
         "--symmetry-threshold-deg: must be 0 to 180, got 200"},
        {{"segment", "no.bvh", "--bpm", "120", "--contact-speed-hps", "-1"}, "--contact-speed-hps: must be 0 to 10, got -1"},
        {{"segment", "no.bvh", "--bpm", "120", "--min-confidence", "2"}, "--min-confidence: must be -1 to 1, got 2"},
        {{"segment", "no.bvh", "--bpm", "120", "--repetition-similarity-width", "0"},
         "--repetition-similarity-width: must be greater than 0, got 0"},
        {{"inspect", "no.bvh", "--floor-quantile", "1.5"}, "--floor-quantile: must be 0 to 1, got 1.5"},
        {{"segment", "no.bvh", "--audio", "no.wav", "--min-onset-flux", "-1"}, "--min-onset-flux: must be 0 to 1000, got -1"},
        {{"beats", "no.wav", "--novelty-smooth-s", "2"}, "--novelty-smooth-s: must be 0 to 1, got 2"},
        {{"batch", "no.csv", "--out", "o", "--max-bpm", "5"}, "--max-bpm: must be 10 to 1000, got 5"},
        {{"batch", "no.csv", "--out", "o", "--release-speed-factor", "0.5"},
         "--release-speed-factor: must be 1 to 20, got 0.5"},
    };
    for (const auto& c : cases) {
        const auto r = run_cli(c.args);
        EXPECT_EQ(r.exit_code, 2) << c.expected;
        EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    }
}

TEST(ParameterFlags, DetectorDefaultsAreEchoed) {
    ParamFlagsTake in;
    const auto j = param_flags_run({"segment", in.bvh, "--bpm", "120"});
    const json& d = j["parameters"]["detectors"];
    EXPECT_EQ(d["theta_dif_threshold_deg"], 20.0);
    EXPECT_EQ(d["contact_speed_hps"], 0.15);
    EXPECT_EQ(d["min_contact_s"], 0.08);
    EXPECT_EQ(d["feature_smoothing_s"], 0.05);
}

TEST(ParameterFlags, ADetectorFlagChangesTheRunAndIsEchoed) {
    const std::string bvh = (choreoseg::test::sample_dir() / "dance.bvh").string();
    const std::vector<std::string> base = {"segment", bvh, "--bpm", "120", "--method", "footsteps", "--format", "json"};
    const auto plain = param_flags_run(base);
    auto args = base;
    // No contact of the sample lasts 5 s, so every one is jitter and no footstep remains.
    args.insert(args.end(), {"--min-contact-s", "5"});
    const auto still = param_flags_run(args);
    EXPECT_EQ(plain["parameters"]["detectors"]["min_contact_s"], 0.08);
    EXPECT_EQ(still["parameters"]["detectors"]["min_contact_s"], 5.0);
    EXPECT_FALSE(plain["boundaries"].empty());
    EXPECT_TRUE(still["boundaries"].empty());
}

TEST(ParameterFlags, InspectReadsAndEchoesTheSymmetryThreshold) {
    ParamFlagsTake in;
    const auto plain = param_flags_run({"inspect", in.bvh, "--format", "json"});
    // Under 180 deg every pair of elbow angles agrees: the arms never stop being symmetric.
    const auto wide = param_flags_run({"inspect", in.bvh, "--format", "json", "--symmetry-threshold-deg", "180"});
    EXPECT_EQ(plain["detectors"]["params"]["theta_dif_threshold_deg"], 20.0);
    EXPECT_EQ(wide["detectors"]["params"]["theta_dif_threshold_deg"], 180.0);
    EXPECT_FALSE(plain["detectors"]["symmetry"]["candidates"].empty());
    EXPECT_TRUE(wide["detectors"]["symmetry"]["candidates"].empty());
}

// The tracker's tunables reach segment through their table, change how the song is heard and
// are echoed under parameters.tracker with the keys `beats` echoes them under.
TEST(ParameterFlags, SegmentHearsTheSongWithTheTrackerTunablesAndEchoesThem) {
    const auto sample = choreoseg::test::sample_dir();
    const std::vector<std::string> base = {"segment", (sample / "dance.bvh").string(), "--audio",
                                           (sample / "song.wav").string(), "--offset", "0.25", "--format", "json"};
    const auto plain = param_flags_run(base);
    auto args = base;
    // The sample's song is at 120 BPM: a range above it cannot hold its tempo.
    args.insert(args.end(), {"--min-bpm", "170", "--max-bpm", "250"});
    const auto fast = param_flags_run(args);
    const json& t = plain["parameters"]["tracker"];
    EXPECT_EQ(t["min_bpm"], 50.0);
    EXPECT_EQ(t["max_bpm"], 250.0);
    EXPECT_EQ(t["novelty_smooth_s"], 0.02);
    EXPECT_EQ(t["min_onset_flux"], 1.5);
    EXPECT_EQ(fast["parameters"]["tracker"]["min_bpm"], 170.0);
    EXPECT_NEAR(plain["grid"]["tempo"]["bpm"].get<double>(), 120.0, 1.0);
    EXPECT_GE(fast["grid"]["tempo"]["bpm"].get<double>(), 170.0);
    // beats echoes the same tunables under the same keys.
    const auto heard = param_flags_run({"beats", (sample / "song.wav").string(), "--format", "json"});
    for (const auto& [key, value] : t.items()) EXPECT_EQ(heard["parameters"][key], value) << key;
}

TEST(ParameterFlags, AHandGridRunEchoesNoTrackerTunables) {
    ParamFlagsTake in;
    const auto j = param_flags_run({"segment", in.bvh, "--bpm", "120"});
    EXPECT_FALSE(j["parameters"].contains("tracker"));
}
