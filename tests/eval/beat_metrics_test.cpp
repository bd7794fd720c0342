// SPDX-License-Identifier: GPL-3.0-or-later
// Beat metrics: small cases worked out by hand, then agreement with mir_eval itself on a set of
// generated cases (the reference numbers come from running mir_eval, never from our code).
#include "choreoseg/eval/beat_metrics.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <optional>
#include <random>
#include <sys/wait.h>

#include "support/test_support.h"

namespace fu = choreoseg::fusion;
using Times = std::vector<double>;

namespace {

Times grid(double first_s, double period_s, std::size_t n) {
    Times t;
    for (std::size_t i = 0; i < n; ++i) t.push_back(first_s + period_s * static_cast<double>(i));
    return t;
}

Times shifted(Times t, double by_s) {
    for (double& x : t) x += by_s;
    return t;
}

}  // namespace

// ---- hand-checked cases -------------------------------------------------------------------

TEST(BeatMetrics, IdenticalListsScorePerfectly) {
    const Times beats = grid(5.0, 0.5, 40);
    const fu::BeatScores s = fu::score_beats(beats, beats);
    EXPECT_EQ(s.f.matched, 40u);
    EXPECT_DOUBLE_EQ(s.f.f_measure, 1.0);
    EXPECT_DOUBLE_EQ(s.cemgil.correct_level, 1.0);
    EXPECT_DOUBLE_EQ(s.p_score, 1.0);
    EXPECT_DOUBLE_EQ(s.continuity.cmlc, 1.0);
    EXPECT_DOUBLE_EQ(s.continuity.cmlt, 1.0);
    EXPECT_DOUBLE_EQ(s.continuity.amlt, 1.0);
    EXPECT_DOUBLE_EQ(s.information_gain, 1.0);  // every error in the centre bin: entropy 0
}

TEST(BeatMetrics, PrecisionRecallOnATinyCase) {
    // 10.05 hits 10 (50 ms off); 11.2 is 200 ms off; 12 hits; 14 has no annotation near.
    const auto pr = fu::match_within_window({10, 11, 12, 13}, {10.05, 11.2, 12, 14}, 0.07);
    EXPECT_EQ(pr.matched, 2u);
    EXPECT_DOUBLE_EQ(pr.precision, 0.5);
    EXPECT_DOUBLE_EQ(pr.recall, 0.5);
    EXPECT_DOUBLE_EQ(pr.f_measure, 0.5);
    // Double tempo: every annotation is found (recall 1) but half the estimates are extra.
    const auto dbl = fu::match_within_window({10, 11, 12}, {10, 10.5, 11, 11.5, 12, 12.5}, 0.07);
    EXPECT_DOUBLE_EQ(dbl.precision, 0.5);
    EXPECT_DOUBLE_EQ(dbl.recall, 1.0);
    EXPECT_NEAR(dbl.f_measure, 2.0 / 3.0, 1e-15);
}

TEST(BeatMetrics, MatchingIsMaximumNotNearestFirst) {
    // 10.06's nearest annotation is 10.08, but taking it would leave 10.13 alone; the maximum
    // matching pairs 10.06-10.00 and 10.13-10.08.
    const auto pr = fu::match_within_window({10.0, 10.08}, {10.06, 10.13}, 0.07);
    EXPECT_EQ(pr.matched, 2u);
}

TEST(BeatMetrics, WindowIsInclusive) {
    // 1/16 s is exact in binary, so the boundary is tested without rounding.
    EXPECT_EQ(fu::match_within_window({10.0}, {10.0625}, 0.0625).matched, 1u);
    EXPECT_EQ(fu::match_within_window({10.0}, {9.9375}, 0.0625).matched, 1u);
    EXPECT_EQ(fu::match_within_window({10.0}, {10.0625}, 0.0624).matched, 0u);
}

TEST(BeatMetrics, EmptyListsScoreZero) {
    const Times beats = grid(5.0, 0.5, 10);
    const auto s = fu::score_beats(beats, {});
    EXPECT_EQ(s.f.f_measure, 0.0);
    EXPECT_EQ(s.cemgil.best_level, 0.0);
    EXPECT_EQ(s.p_score, 0.0);
    EXPECT_EQ(s.continuity.amlt, 0.0);
    EXPECT_EQ(fu::score_beats({}, beats).f.f_measure, 0.0);
}

TEST(BeatMetrics, CemgilOfAConstantFortyMillisecondOffsetIsExpMinusHalf) {
    // Each beat contributes exp(-d^2 / 2 sigma^2) = exp(-1/2) when d = sigma.
    const Times ref = grid(10.0, 0.5, 20);
    const auto c = fu::cemgil(ref, shifted(ref, 0.04), 0.04);
    EXPECT_NEAR(c.correct_level, std::exp(-0.5), 1e-9);
}

TEST(BeatMetrics, DoubleTempoFailsCorrectLevelButPassesAnyLevel) {
    const Times ref = grid(10.0, 1.0, 11);
    const Times est = grid(10.0, 0.5, 21);
    const auto c = fu::continuity(ref, est, 0.175, 0.175);
    EXPECT_EQ(c.cmlt, 0.0);  // the estimated period is half the annotated one
    EXPECT_EQ(c.amlt, 1.0);  // ... and equals the double-tempo variation exactly
    EXPECT_EQ(c.amlc, 1.0);
}

TEST(BeatMetrics, OffBeatFailsCorrectLevelButPassesAnyLevel) {
    const Times ref = grid(10.0, 0.5, 30);
    const auto c = fu::continuity(ref, shifted(ref, 0.25), 0.175, 0.175);
    EXPECT_EQ(c.cmlt, 0.0);
    EXPECT_GT(c.amlt, 0.95);
}

TEST(BeatMetrics, AMissingBeatBreaksTheContinuousRun) {
    // 20 annotations 1 s apart; the estimate lacks the 11th. The estimate after the gap has an
    // interval of 2 s (period error 100%) and fails; the other 18 are right. Slots = 20.
    const Times ref = grid(10.0, 1.0, 20);
    Times est = ref;
    est.erase(est.begin() + 10);
    const auto c = fu::continuity(ref, est, 0.175, 0.175);
    EXPECT_DOUBLE_EQ(c.cmlt, 18.0 / 20.0);
    EXPECT_DOUBLE_EQ(c.cmlc, 10.0 / 20.0);
}

TEST(BeatMetrics, MetricalVariations) {
    const auto v = fu::metrical_variations({0, 1, 2, 3});
    EXPECT_EQ(v[0], (Times{0, 1, 2, 3}));
    EXPECT_EQ(v[1], (Times{0.5, 1.5, 2.5}));
    EXPECT_EQ(v[2], (Times{0, 0.5, 1, 1.5, 2, 2.5, 3}));
    EXPECT_EQ(v[3], (Times{0, 2}));
    EXPECT_EQ(v[4], (Times{1, 3}));
}

TEST(BeatMetrics, TrimKeepsBeatsAtTheThreshold) {
    EXPECT_EQ(fu::trim_beats({1.0, 4.99, 5.0, 6.0}, 5.0), (Times{5.0, 6.0}));
    // score_beats trims both sides: beats before 5 s do not count.
    const auto s = fu::score_beats({1, 2, 3, 6, 7}, {6, 7});
    EXPECT_EQ(s.reference_count, 2u);
    EXPECT_DOUBLE_EQ(s.f.f_measure, 1.0);
}

TEST(BeatMetrics, PScoreHalvesWhenEveryOtherBeatIsMissing) {
    // Half tempo: each estimate coincides with an annotation, and nothing else is within the
    // window (20% of 0.5 s = 10 samples at 100 Hz), so P = n_est / n_ref = 1/2.
    const Times ref = grid(10.0, 0.5, 40);
    Times est;
    for (std::size_t i = 0; i < ref.size(); i += 2) est.push_back(ref[i]);
    EXPECT_DOUBLE_EQ(fu::p_score(ref, est, 0.2), 0.5);
}

TEST(BeatMetrics, RejectsUnorderedOrNonFiniteTimes) {
    EXPECT_THROW(fu::score_beats({6, 5}, {6}), std::invalid_argument);
    EXPECT_THROW(fu::score_beats({6, 6}, {6}), std::invalid_argument);
    EXPECT_THROW(fu::score_beats({6, NAN}, {6}), std::invalid_argument);
    EXPECT_THROW(fu::score_beats({6}, {INFINITY}), std::invalid_argument);
}

TEST(BeatMetrics, DownbeatFMeasureUsesTheSameWindowAndTrim) {
    const Times ref{2.0, 6.0, 8.0, 10.0};
    const auto d = fu::score_downbeats(ref, {2.5, 6.05, 8.2, 10.0});
    EXPECT_EQ(d.matched, 2u);  // 6.05 and 10.0; 8.2 is outside ±70 ms; 2.x is trimmed
    EXPECT_DOUBLE_EQ(d.recall, 2.0 / 3.0);
}

TEST(TempoAccuracy, Acc1IsFourPercent) {
    EXPECT_EQ(fu::tempo_accuracy1(123.0, 120.0), 1.0);  // 2.5% off
    EXPECT_EQ(fu::tempo_accuracy1(115.5, 120.0), 1.0);  // 3.75% off
    EXPECT_EQ(fu::tempo_accuracy1(125.0, 120.0), 0.0);  // 4.17% off
    EXPECT_EQ(fu::tempo_accuracy1(240.0, 120.0), 0.0);
}

TEST(TempoAccuracy, Acc2ForgivesOctaveAndTripleErrors) {
    for (double est : {120.0, 240.0, 60.0, 360.0, 40.0, 243.0}) EXPECT_EQ(fu::tempo_accuracy2(est, 120.0), 1.0) << est;
    for (double est : {180.0, 80.0, 90.0, 130.0}) EXPECT_EQ(fu::tempo_accuracy2(est, 120.0), 0.0) << est;
    EXPECT_THROW(fu::tempo_accuracy1(0.0, 120.0), std::invalid_argument);
    EXPECT_THROW(fu::tempo_accuracy2(120.0, NAN), std::invalid_argument);
}

// ---- agreement with mir_eval --------------------------------------------------------------

namespace {

struct Case {
    std::string name;
    Times reference;
    Times estimated;
    double trim_s = 5.0;
};

std::vector<Case> generated_cases() {
    std::mt19937_64 rng(20261213);
    std::normal_distribution<double> jitter(0.0, 1.0);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const Times ref = grid(0.31, 0.5, 60);      // 120 BPM, 30 s
    const Times slow_ref = grid(0.2, 0.525, 56);  // 114.3 BPM: a P-score window on a .5 rounding
    std::vector<Case> cases;
    auto add = [&](std::string name, Times r, Times e, double trim = 5.0) {
        cases.push_back({std::move(name), std::move(r), std::move(e), trim});
    };
    add("perfect", ref, ref);
    add("shift_plus_30ms", ref, shifted(ref, 0.03));
    add("shift_minus_30ms", ref, shifted(ref, -0.03));
    add("shift_plus_70ms", ref, shifted(ref, 0.07));
    add("shift_plus_100ms", ref, shifted(ref, 0.1));
    add("shift_minus_100ms_untrimmed", ref, shifted(ref, -0.1), 0.0);
    {
        Times half_odd, half_even;
        for (std::size_t i = 0; i < ref.size(); ++i) (i % 2 ? half_even : half_odd).push_back(ref[i]);
        add("half_tempo_odd", ref, half_odd);
        add("half_tempo_even", ref, half_even);
    }
    add("double_tempo", ref, fu::metrical_variations(ref)[2]);
    add("off_beat", ref, shifted(ref, 0.25));
    add("three_halves_tempo", ref, grid(0.31, 0.5 / 1.5, 90));
    for (double sigma : {0.01, 0.03, 0.06}) {
        Times e;
        for (double t : ref) e.push_back(t + sigma * jitter(rng));
        add("jitter_" + std::to_string(static_cast<int>(sigma * 1000)) + "ms", ref, e);
    }
    {
        Times missing, extra = ref;
        for (double t : ref)
            if (unit(rng) > 0.2) missing.push_back(t);
        for (int i = 0; i < 12; ++i) extra.push_back(30.0 * unit(rng));
        std::sort(extra.begin(), extra.end());
        add("missing_20_percent", ref, missing);
        add("extra_beats", ref, extra);
    }
    {
        Times gap = ref;  // a tracker losing the beat for four seconds
        gap.erase(std::remove_if(gap.begin(), gap.end(), [](double t) { return t > 14 && t < 18; }),
                  gap.end());
        add("four_second_gap", ref, gap);
    }
    {
        Times drift;  // a tracker slowly running fast: phase error grows to 60 ms
        for (std::size_t i = 0; i < ref.size(); ++i) drift.push_back(ref[i] + 0.001 * static_cast<double>(i));
        add("drifting", ref, drift);
    }
    {
        Times accel{0.4};  // annotations that accelerate from 100 to 140 BPM
        while (accel.back() < 30.0) {
            const double bpm = 100.0 + 40.0 * accel.back() / 30.0;
            accel.push_back(accel.back() + 60.0 / bpm);
        }
        add("accelerating_truth_steady_estimate", accel, grid(0.4, 0.5, 60));
    }
    {
        Times random;
        for (int i = 0; i < 50; ++i) random.push_back(30.0 * unit(rng));
        std::sort(random.begin(), random.end());
        add("random_estimate", ref, random);
    }
    add("slow_tempo_shifted", slow_ref, shifted(slow_ref, 0.02));
    // 41 beats 0.525 s apart: the median impulse interval is 52.5 samples, so the P-score
    // window is round(10.5), which numpy rounds to 10 (half to even); at 105 ms offset half
    // the pairs lie 11 samples apart, so rounding half up would give P = 1 instead of 0.44.
    add("p_score_window_rounds_half_to_even", grid(5.0, 0.525, 41), shifted(grid(5.0, 0.525, 41), 0.105));
    add("empty_estimate", ref, {});
    add("empty_reference", {}, ref);
    add("both_empty", {}, {});
    add("single_estimate", ref, {10.31});
    add("all_estimates_trimmed", ref, grid(0.31, 0.5, 9));
    add("two_beats_each", {6.0, 6.5}, {6.01, 6.52});
    add("estimate_starts_before_truth", grid(6.0, 0.5, 40), grid(5.02, 0.5, 44));
    return cases;
}

constexpr int kMirEvalMissing = 3;  // the script's exit status when mir_eval cannot be imported

// Runs tests/eval/mir_eval_beats.py on the cases: its JSON output, or nullopt when mir_eval
// (or /usr/bin/python3) is not installed.
std::optional<nlohmann::json> mir_eval_scores(const std::vector<Case>& cases, const choreoseg::test::TempDir& tmp) {
    nlohmann::json in;
    in["cases"] = nlohmann::json::array();
    for (const Case& c : cases)
        in["cases"].push_back({{"name", c.name}, {"reference", c.reference},
                               {"estimated", c.estimated}, {"trim_s", c.trim_s}});
    choreoseg::test::write_file(tmp / "cases.json", in.dump());
    const std::string script = (choreoseg::test::source_dir() / "tests/eval/mir_eval_beats.py").string();
    const std::string cmd = "/usr/bin/python3 '" + script + "' '" + (tmp / "cases.json").string() +
                            "' > '" + (tmp / "scores.json").string() + "' 2>/dev/null";
    const int status = std::system(cmd.c_str());
    // 127: the shell found no /usr/bin/python3.
    if (WIFEXITED(status) && (WEXITSTATUS(status) == kMirEvalMissing || WEXITSTATUS(status) == 127))
        return std::nullopt;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        ADD_FAILURE() << "mir_eval script failed: " << cmd;
        return nlohmann::json::object();
    }
    return nlohmann::json::parse(choreoseg::test::read_file(tmp / "scores.json"));
}

}  // namespace

TEST(BeatMetricsVsMirEval, EveryMetricAgreesOnGeneratedCases) {
    const auto cases = generated_cases();
    const choreoseg::test::TempDir tmp;
    const auto scores = mir_eval_scores(cases, tmp);
    if (!scores)
        GTEST_SKIP() << "python3-mir-eval is not installed under /usr/bin/python3 "
                        "(tools/setup.sh --with-test-tools installs it)";
    const nlohmann::json& theirs = *scores;
    ASSERT_TRUE(theirs.contains("scores"));
    constexpr double kTolerance = 1e-9;
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        fu::BeatMetricParams params;
        params.trim_before_s = c.trim_s;
        const fu::BeatScores s = fu::score_beats(c.reference, c.estimated, params);
        const nlohmann::json& m = theirs["scores"][c.name];
        EXPECT_NEAR(s.f.f_measure, m["f_measure"].get<double>(), kTolerance);
        EXPECT_NEAR(s.cemgil.correct_level, m["cemgil"].get<double>(), kTolerance);
        EXPECT_NEAR(s.cemgil.best_level, m["cemgil_best_metric_level"].get<double>(), kTolerance);
        EXPECT_NEAR(s.p_score, m["p_score"].get<double>(), kTolerance);
        EXPECT_NEAR(s.continuity.cmlc, m["cmlc"].get<double>(), kTolerance);
        EXPECT_NEAR(s.continuity.cmlt, m["cmlt"].get<double>(), kTolerance);
        EXPECT_NEAR(s.continuity.amlc, m["amlc"].get<double>(), kTolerance);
        EXPECT_NEAR(s.continuity.amlt, m["amlt"].get<double>(), kTolerance);
        EXPECT_NEAR(s.information_gain, m["information_gain"].get<double>(), kTolerance);
    }
}

TEST(BeatMetricsVsMirEval, CasesAreNotAllTrivial) {
    // Guards the comparison above against a generator that drifts into all-zero/all-one cases.
    std::size_t intermediate = 0;
    for (const Case& c : generated_cases()) {
        const auto s = fu::score_beats(c.reference, c.estimated, {.trim_before_s = c.trim_s});
        if (s.f.f_measure > 0.05 && s.f.f_measure < 0.95) ++intermediate;
        if (s.continuity.cmlt > 0.05 && s.continuity.cmlt < 0.95) ++intermediate;
    }
    EXPECT_GE(intermediate, 8u);
}
