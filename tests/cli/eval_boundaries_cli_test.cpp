// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg eval boundaries`: every truth format, both tolerances, and bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/test_support.h"

using choreoseg::test::run_cli;
using choreoseg::test::TempDir;
using choreoseg::test::write_file;
using nlohmann::json;

namespace {
json run_ok(const std::vector<std::string>& args) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json::parse(r.out);
}

// Our segment JSON with a 120 bpm grid and boundaries at audio 2.0, 4.1, 7.0 s.
const char* kPredJson = R"({"grid": {"tempo": {"bpm": 120, "confidence": 1}, "meter": 4,
  "beats": [0,0.5,1,1.5,2,2.5,3,3.5,4,4.5,5,5.5,6,6.5,7,7.5,8], "downbeats": [0,2,4,6,8], "eight_counts": [0,4,8]},
  "boundaries": [{"time_s": 1.0, "audio_time_s": 2.0}, {"time_s": 3.1, "audio_time_s": 4.1},
                 {"time_s": 6.0, "audio_time_s": 7.0}]})";
}  // namespace

TEST(EvalBoundariesCli, ListTruthAgainstSegmentJsonWithBeatTolerance) {
    TempDir d;
    write_file(d / "truth.txt", "# truth\n2.0\n4.0\n6.0\n");
    write_file(d / "pred.json", kPredJson);
    // +-0.5 beat = +-0.25 s: 2.0 and 4.1 match, 7.0 does not match 6.0.
    const auto j = run_ok({"eval", "boundaries", "--truth", (d / "truth.txt").string(), "--pred",
                           (d / "pred.json").string()});
    EXPECT_EQ(j["matched"], 2);
    EXPECT_NEAR(j["precision"].get<double>(), 2.0 / 3.0, 1e-6);  // JSON keeps 6 significant digits
    EXPECT_NEAR(j["recall"].get<double>(), 2.0 / 3.0, 1e-6);
    EXPECT_EQ(j["tolerance"]["beats"], 0.5);
    // The mocap timeline: predictions 1.0, 3.1, 6.0.
    const auto m = run_ok({"eval", "boundaries", "--truth", (d / "truth.txt").string(), "--pred",
                           (d / "pred.json").string(), "--timeline", "mocap"});
    EXPECT_EQ(m["matched"], 1);  // only 6.0 matches: 1.0 vs 2.0 and 3.1 vs 4.0 are too far
}

TEST(EvalBoundariesCli, SecondsToleranceAndCsvTruth) {
    TempDir d;
    write_file(d / "truth.csv", "index,time_s\n0,2.0\n1,4.0\n2,7.05\n");
    write_file(d / "pred.json", kPredJson);
    const auto j = run_ok({"eval", "boundaries", "--truth", (d / "truth.csv").string(), "--pred",
                           (d / "pred.json").string(), "--tolerance-s", "0.05"});
    EXPECT_EQ(j["matched"], 2);  // 2.0 and 7.05; 4.1 is 0.1 s off
    EXPECT_EQ(j["tolerance"]["seconds"], 0.05);
}

TEST(EvalBoundariesCli, SegmentTableTruthIncludesTheLastEnd) {
    TempDir d;
    write_file(d / "cau.csv",
               "# derived\nindex,cau,duration_beats,start_beat,start_time_s,end_time_s\n"
               "0,A,4,0,2.0,4.0\n1,B,6,4,4.0,7.0\n");
    write_file(d / "pred.txt", "2.0\n4.0\n7.0\n");
    const auto j = run_ok({"eval", "boundaries", "--truth", (d / "cau.csv").string(), "--pred",
                           (d / "pred.txt").string(), "--bpm", "120"});
    EXPECT_EQ(j["truth_count"], 3);
    EXPECT_EQ(j["f1"], 1.0);
    // A window restricts both lists.
    const auto w = run_ok({"eval", "boundaries", "--truth", (d / "cau.csv").string(), "--pred",
                           (d / "pred.txt").string(), "--bpm", "120", "--from", "3", "--to", "8"});
    EXPECT_EQ(w["truth_count"], 2);
}

TEST(EvalBoundariesCli, BeatToleranceWithoutAnyGridIsAUsageError) {
    TempDir d;
    write_file(d / "a.txt", "1.0\n");
    const auto r = run_cli({"eval", "boundaries", "--truth", (d / "a.txt").string(), "--pred",
                            (d / "a.txt").string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--bpm"), std::string::npos) << r.err;
}

TEST(EvalBoundariesCli, BadLineIsNamedWithFileAndLine) {
    TempDir d;
    write_file(d / "bad.txt", "1.0\n2.0\nnot-a-time\n");
    write_file(d / "ok.txt", "1.0\n");
    const auto r = run_cli({"eval", "boundaries", "--truth", (d / "bad.txt").string(), "--pred",
                            (d / "ok.txt").string(), "--tolerance-s", "0.1"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find((d / "bad.txt").string() + ":3:"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
}

TEST(EvalBoundariesCli, BadJsonAndMissingFilesAreNamed) {
    TempDir d;
    write_file(d / "bad.json", "{\"boundaries\": [1.0, ");
    write_file(d / "ok.txt", "1.0\n");
    auto r = run_cli({"eval", "boundaries", "--truth", (d / "ok.txt").string(), "--pred",
                      (d / "bad.json").string(), "--tolerance-s", "0.1"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
    r = run_cli({"eval", "boundaries", "--truth", "/no/such/truth.csv", "--pred",
                 (d / "ok.txt").string(), "--tolerance-s", "0.1"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("/no/such/truth.csv"), std::string::npos) << r.err;
}
