// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <random>

#include "choreoseg/eval/boundary_metrics.h"
#include "choreoseg/report_truth.h"

namespace choreoseg::report {
namespace {

TEST(ReportTruthMarks, KeepTheMatchThatNearestFirstWouldLose) {
    // Nearest-first would give prediction 1.0 to truth 1.1 and leave truth 0.6 unmatched.
    const auto m = match_boundaries({0.6, 1.1}, {1.0, 1.5}, {0.45, 0.45});
    EXPECT_EQ(m.matched, 2u);
    EXPECT_EQ(m.truth_matched, (std::vector<bool>{true, true}));
    EXPECT_EQ(m.predicted_matched, (std::vector<bool>{true, true}));
}

TEST(ReportTruthMarks, MarkMissesAndFalsePositives) {
    const auto m = match_boundaries({0.0, 4.0, 8.0}, {0.1, 6.0, 8.2}, {0.25, 0.25, 0.25});
    EXPECT_EQ(m.truth_matched, (std::vector<bool>{true, false, true}));
    EXPECT_EQ(m.predicted_matched, (std::vector<bool>{true, false, true}));
}

TEST(ReportTruthMarks, OnePredictionMatchesOneTruthOnly) {
    const auto m = match_boundaries({1.0, 1.1}, {1.05}, {0.5, 0.5});
    EXPECT_EQ(m.matched, 1u);
}

TEST(ReportTruthMarks, AgreeWithTheFusionScoreOnRandomLists) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> when(0.0, 20.0), tol(0.05, 0.6);
    for (int trial = 0; trial < 300; ++trial) {
        std::vector<double> truth(rng() % 15), pred(rng() % 15), tols;
        for (auto& t : truth) t = when(rng);
        for (auto& p : pred) p = when(rng);
        for (std::size_t i = 0; i < truth.size(); ++i) tols.push_back(tol(rng));
        const auto marks = match_boundaries(truth, pred, tols);
        const auto score = fusion::score_boundaries(truth, pred, tols);
        ASSERT_EQ(marks.matched, score.matched) << "trial " << trial;
        std::size_t marked = 0;
        for (bool b : marks.predicted_matched) marked += b;
        ASSERT_EQ(marked, score.matched);
    }
}

}  // namespace
}  // namespace choreoseg::report
