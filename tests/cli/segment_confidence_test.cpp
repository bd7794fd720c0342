// SPDX-License-Identifier: GPL-3.0-or-later
// `segment`'s learned boundary decision at the command line: confidence per boundary,
// --min-confidence / --boundaries, the candidate dump and --boundary-model.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "support/test_support.h"

using choreoseg::test::run_cli;
using choreoseg::test::TempDir;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

json segment(const TempDir& d, std::vector<std::string> extra) {
    const auto out = d / "seg.json";
    std::vector<std::string> args{"segment", (choreoseg::test::sample_dir() / "dance.bvh").string(), "--grid",
                                  (choreoseg::test::sample_dir() / "truth.json").string(), "--offset", "0.25", "-o", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json::parse(choreoseg::test::read_file(out));
}
}  // namespace

TEST(SegmentConfidence, EveryOkadaBoundaryCarriesItsConfidenceAndTheThresholdIsEchoed) {
    TempDir d;
    const auto j = segment(d, {});
    const double threshold = j["parameters"]["min_confidence"].get<double>();
    EXPECT_GT(threshold, 0.0);
    EXPECT_LT(threshold, 1.0);
    EXPECT_TRUE(j["parameters"]["learned_decision"].get<bool>());
    ASSERT_FALSE(j["boundaries"].empty());
    for (const auto& b : j["boundaries"]) {
        ASSERT_TRUE(b["confidence"].is_number()) << b.dump();
        EXPECT_GE(b["confidence"].get<double>(), threshold);
        EXPECT_LE(b["confidence"].get<double>(), 1.0);
    }
    EXPECT_FALSE(j.contains("boundary_candidates"));  // only on request
    // Methods that decide by rules say they have no confidence.
    // Named: a range-for over operator[] of a temporary would read the destroyed document.
    const auto rules = segment(d, {"--method", "beats4"});
    for (const auto& b : rules["boundaries"]) EXPECT_TRUE(b["confidence"].is_null());
}

TEST(SegmentConfidence, MinConfidenceAndBoundariesTradePrecisionForRecall) {
    TempDir d;
    const auto all = segment(d, {"--boundary-candidates"});
    const std::size_t n = all["boundaries"].size();
    const auto strict = segment(d, {"--min-confidence", "0.99"});
    const auto loose = segment(d, {"--min-confidence", "0.01"});
    EXPECT_LT(strict["boundaries"].size(), n);
    // On the sample the default already takes every candidate, so the loose threshold can only
    // keep them all: one boundary per candidate.
    EXPECT_GE(loose["boundaries"].size(), n);
    EXPECT_EQ(loose["boundaries"].size(), all["boundary_candidates"].size());
    EXPECT_DOUBLE_EQ(strict["parameters"]["min_confidence"].get<double>(), 0.99);
    for (const auto& b : strict["boundaries"]) EXPECT_GE(b["confidence"].get<double>(), 0.99);
    const auto ten = segment(d, {"--boundaries", "10"});
    EXPECT_EQ(ten["parameters"]["boundaries"].get<int>(), 10);
    EXPECT_NEAR(static_cast<double>(ten["boundaries"].size()), 10.0, 1.0);
    // The dump: every candidate with every feature, the accepted ones being the boundaries.
    const auto& c = all["boundary_candidates"];
    ASSERT_FALSE(c.empty());
    std::size_t accepted = 0;
    for (const auto& x : c) {
        EXPECT_TRUE(x["features"].contains("repetition"));
        EXPECT_TRUE(x["features"].contains("eight_count"));
        accepted += x["accepted"].get<bool>();
    }
    EXPECT_EQ(accepted, n);
}

TEST(SegmentConfidence, ABoundaryModelFileReplacesTheShippedWeights) {
    TempDir d;
    // Only 8-counts: a strong 8-count weight, nothing else.
    json m = {{"name", "eight-counts-only"}, {"bias", -5.0}, {"long_gap", 0.0}, {"short_gap", 0.0}, {"threshold", 0.5}};
    const auto c = segment(d, {"--boundary-candidates"})["boundary_candidates"];
    for (const auto& [name, value] : c[0]["features"].items()) m["weights"][name] = name == "eight_count" ? 10.0 : 0.0;
    const auto path = d / "model.json";
    std::ofstream(path) << m.dump();
    const auto j = segment(d, {"--boundary-model", path.string()});
    EXPECT_EQ(j["parameters"]["boundary_model"].get<std::string>(), "eight-counts-only");
    EXPECT_EQ(j["parameters"]["boundary_decoder"], "left_to_right");
    // The same weights decoded over the whole take (a prior of weight 0 changes no boundary).
    json whole = m;
    whole["decoder"] = "whole_take";
    whole["length_prior_weight"] = 0.0;
    const json rows = json::array({json::array({0, 0, 0, 0, 0, 0, 0, 0, 0}), json::array({0, 0, 0, 0, 0, 0, 0, 0, 0}),
                                   json::array({0, 0, 0, 0, 0, 0, 0, 0, 0}), json::array({0, 0, 0, 0, 0, 0, 0, 0, 0})});
    whole["length_log_prior"] = {{"4", rows}, {"3", rows}};
    std::ofstream(d / "whole.json") << whole.dump();
    const auto w = segment(d, {"--boundary-model", (d / "whole.json").string()});
    EXPECT_EQ(w["parameters"]["boundary_decoder"], "whole_take");
    EXPECT_EQ(w["boundaries"].size(), j["boundaries"].size());
    const auto b8 = segment(d, {"--method", "beats8"});
    ASSERT_EQ(j["boundaries"].size(), b8["boundaries"].size());
    for (std::size_t i = 0; i < j["boundaries"].size(); ++i)
        EXPECT_EQ(j["boundaries"][i]["beat"], b8["boundaries"][i]["beat"]) << i;

    std::ofstream(d / "bad.json") << "{\"bias\": 1}";
    const auto r = run_cli({"segment", (choreoseg::test::sample_dir() / "dance.bvh").string(), "--grid", (choreoseg::test::sample_dir() / "truth.json").string(),
                            "--boundary-model", (d / "bad.json").string()});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
}
