// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg eval beats` end to end: files in each format in, mir_eval's numbers out.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <algorithm>
#include <filesystem>
#include <random>
#include <sstream>

#include "support/test_support.h"

using choreoseg::test::run_cli;
using choreoseg::test::TempDir;
using choreoseg::test::write_file;
using nlohmann::json;
using Times = std::vector<double>;

namespace {

std::string exact(double x) {  // shortest text that reads back as the same double
    char buf[32];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
}

Times grid(double first_s, double period_s, std::size_t n) {
    Times t;
    for (std::size_t i = 0; i < n; ++i) t.push_back(first_s + period_s * static_cast<double>(i));
    return t;
}

// GTZAN-style "time<TAB>position", positions 1..4 starting at `first_position`.
std::string beats_file(const Times& t, int first_position = 1) {
    std::string s = "# generated\n";
    for (std::size_t i = 0; i < t.size(); ++i)
        s += exact(t[i]) + "\t" + std::to_string((first_position - 1 + static_cast<int>(i)) % 4 + 1) + "\n";
    return s;
}

std::string lines_file(const Times& t) {
    std::string s;
    for (double x : t) s += exact(x) + "\n";
    return s;
}

// mir_eval's scores for one case (tests/eval/mir_eval_beats.py), nullopt when not installed.
std::optional<json> mir_eval(const Times& ref, const Times& est, double trim_s, const TempDir& tmp) {
    json in;
    in["cases"] = json::array({{{"name", "c"}, {"reference", ref}, {"estimated", est}, {"trim_s", trim_s}}});
    write_file(tmp / "cases.json", in.dump());
    const std::string cmd = "/usr/bin/python3 '" +
                            (choreoseg::test::source_dir() / "tests/eval/mir_eval_beats.py").string() +
                            "' '" + (tmp / "cases.json").string() + "' > '" +
                            (tmp / "scores.json").string() + "' 2>/dev/null";
    const int status = std::system(cmd.c_str());
    if (WIFEXITED(status) && (WEXITSTATUS(status) == 3 || WEXITSTATUS(status) == 127)) return std::nullopt;
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
    return json::parse(choreoseg::test::read_file(tmp / "scores.json"))["scores"]["c"];
}

void expect_same_scores(const json& ours, const json& theirs) {
    for (const char* metric : {"f_measure", "cemgil", "cemgil_best_metric_level", "p_score", "cmlc",
                               "cmlt", "amlc", "amlt", "information_gain"})
        // The JSON output rounds scores to 6 significant digits (json_rounding.h).
        EXPECT_NEAR(ours[metric].get<double>(), theirs[metric].get<double>(),
                    1e-9 + 5e-6 * std::fabs(theirs[metric].get<double>()))
            << metric;
}


}  // namespace

TEST(EvalBeats, BeatsFileAgainstBeatsJsonEqualsMirEval) {
    const TempDir tmp;
    std::mt19937_64 rng(7);
    std::normal_distribution<double> jitter(0.0, 0.025);
    const Times truth = grid(0.4, 60.0 / 118.0, 58);
    Times pred;
    for (double t : truth) pred.push_back(t + 0.01 + jitter(rng));
    Times pred_down;
    for (std::size_t i = 0; i < pred.size(); i += 4) pred_down.push_back(pred[i]);
    write_file(tmp / "truth.beats", beats_file(truth));
    write_file(tmp / "pred.json", json{{"tempo", {{"bpm", 236.0}, {"confidence", 0.5}}},
                                       {"beats", pred}, {"downbeats", pred_down}}.dump());
    const auto r = run_cli({"eval", "beats", "--truth", (tmp / "truth.beats").string(), "--pred",
                            (tmp / "pred.json").string(), "--truth-bpm", "118"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json out = json::parse(r.out);
    EXPECT_EQ(out["trim_s"].get<double>(), 5.0);
    const auto theirs = mir_eval(truth, pred, 5.0, tmp);
    if (!theirs) GTEST_SKIP() << "python3-mir-eval is not installed under /usr/bin/python3";
    expect_same_scores(out["beats"], *theirs);
    // Downbeats come from the positions on one side and the JSON list on the other.
    EXPECT_GT(out["downbeats"]["f_measure"].get<double>(), 0.8);
    // 236 BPM is double 118: Acc1 fails, Acc2 forgives.
    EXPECT_EQ(out["tempo"]["acc1"].get<double>(), 0.0);
    EXPECT_EQ(out["tempo"]["acc2"].get<double>(), 1.0);
    EXPECT_EQ(out["tempo"]["reference_bpm"].get<double>(), 118.0);
}

TEST(EvalBeats, LinesAgainstCsvWithoutTrimEqualsMirEval) {
    const TempDir tmp;
    const Times truth = grid(0.25, 0.5, 40);
    Times pred;  // half tempo, starting before the truth
    for (double t = 0.2; t < 20.0; t += 1.0) pred.push_back(t);
    write_file(tmp / "truth.txt", lines_file(truth));
    std::string csv = "index,time_s\n";
    for (std::size_t i = 0; i < pred.size(); ++i) csv += std::to_string(i) + "," + exact(pred[i]) + "\n";
    write_file(tmp / "pred.csv", csv);
    const auto r = run_cli({"eval", "beats", "--truth", (tmp / "truth.txt").string(), "--pred",
                            (tmp / "pred.csv").string(), "--trim-s", "0"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json out = json::parse(r.out);
    EXPECT_TRUE(out["downbeats"].is_null());
    EXPECT_TRUE(out["tempo"].is_null());
    EXPECT_EQ(out["beats"]["reference_count"].get<int>(), 40);
    const auto theirs = mir_eval(truth, pred, 0.0, tmp);
    if (!theirs) GTEST_SKIP() << "python3-mir-eval is not installed under /usr/bin/python3";
    expect_same_scores(out["beats"], *theirs);
}

TEST(EvalBeats, DownbeatsOneBeatLateScoreZeroWhileBeatsArePerfect) {
    const TempDir tmp;
    const Times t = grid(0.5, 0.5, 40);
    write_file(tmp / "truth.beats", beats_file(t, 1));
    write_file(tmp / "pred.beats", beats_file(t, 4));  // each bar starts one beat later
    const auto r = run_cli({"eval", "beats", "--truth", (tmp / "truth.beats").string(), "--pred",
                            (tmp / "pred.beats").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json out = json::parse(r.out);
    EXPECT_EQ(out["beats"]["f_measure"].get<double>(), 1.0);
    EXPECT_EQ(out["downbeats"]["f_measure"].get<double>(), 0.0);
    // 40 beats from 0.5 s, 0.5 s apart; from 5 s on: beats 9..39, downbeats at indices 12, 16, ...36.
    EXPECT_EQ(out["downbeats"]["reference_count"].get<int>(), 7);
}

TEST(EvalBeats, TextFormatAndOutputFile) {
    const TempDir tmp;
    write_file(tmp / "a.txt", lines_file(grid(5.0, 0.5, 20)));
    const auto out_path = (tmp / "report.txt").string();
    const auto r = run_cli({"eval", "beats", "--truth", (tmp / "a.txt").string(), "--pred",
                            (tmp / "a.txt").string(), "--format", "text", "-o", out_path});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.out.empty());
    const std::string report = choreoseg::test::read_file(out_path);
    EXPECT_NE(report.find("F-measure             1.0000"), std::string::npos) << report;
    EXPECT_NE(report.find("AMLt"), std::string::npos);
}

TEST(EvalBeats, EmptyPredictionScoresZeroWithAWarning) {
    const TempDir tmp;
    write_file(tmp / "truth.txt", lines_file(grid(5.0, 0.5, 20)));
    write_file(tmp / "empty.txt", "");
    const auto r = run_cli({"eval", "beats", "--truth", (tmp / "truth.txt").string(), "--pred",
                            (tmp / "empty.txt").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(json::parse(r.out)["beats"]["f_measure"].get<double>(), 0.0);
    EXPECT_NE(r.err.find("empty.txt has no beats"), std::string::npos) << r.err;
}

TEST(EvalBeats, BadInputExitsOneNamingTheFileAndLine) {
    const TempDir tmp;
    const auto good = (tmp / "good.txt").string();
    const auto bad = (tmp / "bad.txt").string();
    const auto unordered = (tmp / "unordered.json").string();
    write_file(good, lines_file(grid(5.0, 0.5, 20)));
    write_file(bad, "5.0\n5.5\nfive\n");
    write_file(unordered, R"({"beats": [6.0, 5.5]})");
    struct Case {
        std::vector<std::string> args;
        std::string expected;
    };
    const std::vector<Case> cases = {
        {{"--truth", good, "--pred", (tmp / "missing.txt").string()}, (tmp / "missing.txt").string() + ": "},
        {{"--truth", bad, "--pred", good}, bad + ":3: time 'five' is not a number"},
        {{"--truth", good, "--pred", unordered}, unordered + ": beats[1]: time 5.5 is not after"},
        {{"--truth", good, "--pred", good, "--truth-bpm", (tmp / "none.bpm").string()}, (tmp / "none.bpm").string()},
        {{"--truth", good, "--pred", tmp.path().string()}, tmp.path().string() + ": is a directory"},
    };
    for (const Case& c : cases) {
        std::vector<std::string> args{"eval", "beats"};
        args.insert(args.end(), c.args.begin(), c.args.end());
        const auto r = run_cli(args);
        EXPECT_EQ(r.exit_code, 1) << c.expected;
        EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
        EXPECT_TRUE(choreoseg::test::is_one_line(r.err)) << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
    }
}

TEST(EvalBeats, BadFlagsAreUsageErrors) {
    const TempDir tmp;
    const auto good = (tmp / "good.txt").string();
    write_file(good, lines_file(grid(5.0, 0.5, 20)));
    EXPECT_EQ(run_cli({"eval", "beats", "--truth", good}).exit_code, 2);
    EXPECT_EQ(run_cli({"eval", "beats", "--truth", good, "--pred", good, "--format", "xml"}).exit_code, 2);
    EXPECT_EQ(run_cli({"eval", "beats", "--truth", good, "--pred", good, "--trim-s", "-1"}).exit_code, 2);
    EXPECT_EQ(run_cli({"eval", "beats", "--truth", good, "--pred", good, "--pred-bpm", "-3"}).exit_code, 2);
}

// The shared GTZAN annotations, read by numpy on mir_eval's side and by our reader on ours,
// against a perturbed copy (shift, jitter, dropped and extra beats) written as beats JSON.
TEST(EvalBeats, SharedGtzanAnnotationsEqualMirEval) {
    CHOREOSEG_REQUIRE_SHARED_DATA(gtzan, "gtzan_beats/audio16k");
    const TempDir tmp;
    std::mt19937_64 rng(11);
    std::normal_distribution<double> jitter(0.0, 0.02);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    json in;
    in["cases"] = json::array();
    std::vector<std::pair<std::string, json>> ours;
    for (const auto& entry : std::filesystem::directory_iterator(gtzan)) {
        if (entry.path().extension() != ".beats") continue;
        const std::string name = entry.path().stem().string();
        // Our perturbation needs the times; take them from the file with a plain stream.
        std::istringstream text(choreoseg::test::read_file(entry.path()));
        Times truth;
        for (std::string line; std::getline(text, line);)
            if (!line.empty() && line[0] != '#') truth.push_back(std::stod(line));
        Times pred;
        for (double t : truth) {
            if (unit(rng) < 0.1) continue;  // a missed beat
            pred.push_back(t + 0.015 + jitter(rng));
            if (unit(rng) < 0.05) pred.push_back(t + 0.25);  // an extra off-beat
        }
        std::sort(pred.begin(), pred.end());
        pred.erase(std::unique(pred.begin(), pred.end()), pred.end());
        const auto pred_path = (tmp / (name + ".json")).string();
        write_file(pred_path, json{{"beats", pred}}.dump());
        const auto r = run_cli({"eval", "beats", "--truth", entry.path().string(), "--pred", pred_path});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        ours.emplace_back(name, json::parse(r.out)["beats"]);
        in["cases"].push_back({{"name", name}, {"reference", {{"file", entry.path().string()}}},
                               {"estimated", pred}, {"trim_s", 5.0}});
    }
    ASSERT_EQ(ours.size(), 11u);  // SOURCES.md lists 11 clips
    write_file(tmp / "cases.json", in.dump());
    const std::string cmd = "/usr/bin/python3 '" +
                            (choreoseg::test::source_dir() / "tests/eval/mir_eval_beats.py").string() +
                            "' '" + (tmp / "cases.json").string() + "' > '" +
                            (tmp / "scores.json").string() + "' 2>/dev/null";
    const int status = std::system(cmd.c_str());
    if (WIFEXITED(status) && (WEXITSTATUS(status) == 3 || WEXITSTATUS(status) == 127))
        GTEST_SKIP() << "python3-mir-eval is not installed under /usr/bin/python3";
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
    const json theirs = json::parse(choreoseg::test::read_file(tmp / "scores.json"))["scores"];
    for (const auto& [name, scores] : ours) {
        SCOPED_TRACE(name);
        expect_same_scores(scores, theirs[name]);
    }
}
