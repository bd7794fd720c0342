// SPDX-License-Identifier: GPL-3.0-or-later
// The beat grid seen in the dancer: on the generated sample (truth.json, exact), on stick-figure
// dancers whose steps the test chooses, and on takes that have no beat (still, arrhythmic).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "choreoseg/motion/features.h"
#include "choreoseg/motion/load.h"
#include "choreoseg/motion/motion_beat_grid.h"
#include "procedural_dancer.h"
#include "support/test_support.h"

using namespace choreoseg::motion;

namespace {

MotionGrid grid_of(const Motion& m, const MotionGridParams& p = {}) {
    const BodyMap map = resolve_body_map(m);
    return motion_beat_grid(m, map, compute_features(m, map), p);
}

// Beats that follow the dancer within +-8 beats (opt-in).
MotionGridParams following() {
    MotionGridParams p;
    p.follow_half_window_beats = 8.0;
    return p;
}

// Feet alternate on every beat from start_s to end_s; the arms bend and straighten once a bar.
choreoseg::test::DancerScript stepping(double bpm, double start_s, double end_s, double duration_s) {
    choreoseg::test::DancerScript s;
    s.duration_s = duration_s;
    const double period = 60.0 / bpm;
    s.swing_s = 0.6 * period;
    int k = 0;
    for (double t = start_s + period; t <= end_s + 1e-9; t += period, ++k)
        (k % 2 == 0 ? s.left_touchdowns_s : s.right_touchdowns_s).push_back(t);
    auto arm = [=](double t) {
        if (t < start_s || t > end_s) return 170.0;
        return 120.0 + 50.0 * std::cos(2.0 * M_PI * (t - start_s) / (4.0 * period));
    };
    s.left_elbow_deg = arm;
    s.right_elbow_deg = arm;
    return s;
}

// Beat F-measure at +-tol (one-to-one, greedy in time order, as mir_eval for sorted lists).
double beat_f(const std::vector<double>& found, const std::vector<double>& truth, double tol) {
    std::size_t hit = 0, j = 0;
    for (double t : truth) {
        while (j < found.size() && found[j] < t - tol) ++j;
        if (j < found.size() && std::fabs(found[j] - t) <= tol) {
            ++hit;
            ++j;
        }
    }
    if (found.empty() || truth.empty()) return 0.0;
    const double p = static_cast<double>(hit) / found.size(), r = static_cast<double>(hit) / truth.size();
    return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
}


// The median signed distance (s) of the grid's beats to the nearest of `steps`, inside them.
double median_timing_s(const std::vector<double>& beats, const std::vector<double>& steps) {
    std::vector<double> d;
    for (double b : beats) {
        if (b < steps.front() || b > steps.back()) continue;
        const auto it = std::lower_bound(steps.begin(), steps.end(), b);
        const double after = it == steps.end() ? 1e300 : *it - b;
        const double before = it == steps.begin() ? 1e300 : b - *(it - 1);
        d.push_back(after < before ? -after : before);
    }
    std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
    return d[d.size() / 2];
}
}  // namespace

// The sample's dancer follows its song exactly: tempo, meter, beats and count one from truth.json.
TEST(MotionBeatGrid, GeneratedSampleGivesItsSongsGrid) {
    const auto dir = choreoseg::test::source_dir() / "data" / "sample";
    if (!std::filesystem::exists(dir / "truth.json")) GTEST_SKIP() << "data/sample not generated";
    const auto truth = nlohmann::json::parse(choreoseg::test::read_file(dir / "truth.json"));
    const LoadedMocap take = load_mocap((dir / "dance.bvh").string());
    const MotionGrid g = grid_of(take.motion);
    ASSERT_TRUE(g.grid.tempo);
    g.grid.validate();
    const double bpm = truth["tempo"]["bpm"].get<double>();
    EXPECT_NEAR(g.grid.tempo->bpm, bpm, 0.002 * bpm);
    EXPECT_EQ(g.grid.meter, 4);
    EXPECT_GT(g.confidence, 0.5);
    // Truth beats on the mocap clock, inside the danced part.
    const double offset = truth["offset_s"].get<double>();
    std::vector<double> want;
    for (const auto& b : truth["beats"]) {
        const double t = b.get<double>() - offset;
        if (t >= g.active_start_s - 0.1 && t <= g.active_end_s + 0.1) want.push_back(t);
    }
    ASSERT_GT(want.size(), 40u);
    EXPECT_GE(beat_f(g.grid.beats, want, 0.03), 0.95);
    // Where its beats sit: the phase constant, chosen on real dances, puts them within 10 ms of
    // the song's (0.44 of a beat, the value before, put them 15 ms early).
    EXPECT_NEAR(median_timing_s(g.grid.beats, want), 0.0, 0.010);
    // The dance starts on an 8-count: the first 8-count start is the song's first beat.
    ASSERT_FALSE(g.grid.eight_count_indices.empty());
    const double first_eight = g.grid.beats[g.grid.eight_count_indices.front()];
    const double want_eight = truth["eight_counts"][0].get<double>() - offset;
    EXPECT_NEAR(first_eight, want_eight, 0.05);
}

TEST(MotionBeatGrid, SteppingDancerAtAnyTempoAndFrameRate) {
    const MotionGridParams constant;  // the default: one constant grid
    for (const auto& [bpm, fps] : {std::pair{96.0, 40.0}, std::pair{128.0, 120.0}, std::pair{75.0, 25.0}}) {
        auto s = stepping(bpm, 0.0, 40.0, 40.0);
        s.fps = fps;
        const Motion m = choreoseg::test::build_dancer(s);
        const MotionGrid g = grid_of(m, constant);
        ASSERT_TRUE(g.grid.tempo) << bpm << ": " << g.no_beat_reason;
        EXPECT_NEAR(g.grid.tempo->bpm, bpm, 0.01 * bpm) << fps;
        const double period = 60.0 / g.grid.tempo->bpm;
        for (std::size_t i = 1; i < g.grid.beats.size(); ++i)
            EXPECT_NEAR(g.grid.beats[i] - g.grid.beats[i - 1], period, 1e-9);
        // A downbeat every four beats from count one, which lies within the first bar (where
        // the dancing starts, or moved within the bar by the figures' edges).
        ASSERT_FALSE(g.grid.downbeat_indices.empty());
        EXPECT_LT(g.grid.downbeat_indices.front(), 4u);
        for (std::size_t i = 1; i < g.grid.downbeat_indices.size(); ++i)
            EXPECT_EQ(g.grid.downbeat_indices[i] - g.grid.downbeat_indices[i - 1], 4u);
        EXPECT_EQ(g.grid.downbeat_indices.size(), (g.grid.beats.size() - g.grid.downbeat_indices.front() + 3) / 4);
        // A steady dancer followed: the same beats, give or take a frame.
        const MotionGrid followed = grid_of(m, following());
        ASSERT_TRUE(followed.grid.tempo);
        ASSERT_NEAR(static_cast<double>(followed.grid.beats.size()), static_cast<double>(g.grid.beats.size()), 1.0);
        EXPECT_GE(beat_f(followed.grid.beats, g.grid.beats, 1.0 / fps + 1e-9), 0.97) << bpm << " " << fps;
    }
}

namespace {

// Spread (standard deviation, in beats) of each beat's signed distance to the nearest truth beat:
// a grid that follows the dancer keeps one relation to the steps all through the take.
double deviation_spread_beats(const std::vector<double>& beats, const std::vector<double>& truth, double period) {
    std::vector<double> d;
    for (double b : beats) {
        if (b < truth.front() || b > truth.back()) continue;
        double best = 1e300;
        for (double t : truth)
            if (std::fabs(b - t) < std::fabs(best)) best = b - t;
        d.push_back(best / period);
    }
    double mean = 0.0, sq = 0.0;
    for (double x : d) mean += x;
    mean /= static_cast<double>(d.size());
    for (double x : d) sq += (x - mean) * (x - mean);
    return std::sqrt(sq / static_cast<double>(d.size()));
}

// A dancer who steps on every beat of `touchdowns`, arms bending once every four steps.
choreoseg::test::DancerScript stepping_on(const std::vector<double>& touchdowns, double duration_s) {
    choreoseg::test::DancerScript s;
    s.duration_s = duration_s;
    const double period = touchdowns[1] - touchdowns[0];
    s.swing_s = 0.6 * period;
    for (std::size_t k = 0; k < touchdowns.size(); ++k)
        (k % 2 == 0 ? s.left_touchdowns_s : s.right_touchdowns_s).push_back(touchdowns[k]);
    // The arms keep time with the steps: their phase is the step count, interpolated.
    auto arm = [touchdowns](double t) {
        double count = 0.0;
        if (t <= touchdowns.front()) {
            count = (t - touchdowns.front()) / (touchdowns[1] - touchdowns[0]);
        } else if (t >= touchdowns.back()) {
            count = static_cast<double>(touchdowns.size() - 1) +
                    (t - touchdowns.back()) / (touchdowns.back() - touchdowns[touchdowns.size() - 2]);
        } else {
            const auto i = static_cast<std::size_t>(std::upper_bound(touchdowns.begin(), touchdowns.end(), t) -
                                                    touchdowns.begin());
            count = static_cast<double>(i - 1) + (t - touchdowns[i - 1]) / (touchdowns[i] - touchdowns[i - 1]);
        }
        return 120.0 + 50.0 * std::cos(2.0 * M_PI * count / 4.0);
    };
    s.left_elbow_deg = arm;
    s.right_elbow_deg = arm;
    return s;
}

}  // namespace

// The dancer speeds up by 4% halfway: one constant grid drifts a beat against the steps over the
// second half; the followed beats keep to them.
TEST(MotionBeatGrid, BeatsFollowADancerWhoseTempoChanges) {
    std::vector<double> steps;
    double t = 0.5;
    for (int k = 0; k < 96; ++k, t += k < 48 ? 0.6 : 0.6 / 1.04) steps.push_back(t);
    const Motion m = choreoseg::test::build_dancer(stepping_on(steps, steps.back() + 0.5));
    const MotionGrid fixed = grid_of(m), followed = grid_of(m, following());
    ASSERT_TRUE(fixed.grid.tempo && followed.grid.tempo);
    const double period = 60.0 / followed.grid.tempo->bpm;
    const double spread_fixed = deviation_spread_beats(fixed.grid.beats, steps, period);
    const double spread_followed = deviation_spread_beats(followed.grid.beats, steps, period);
    EXPECT_GT(spread_fixed, 0.12);
    EXPECT_LT(spread_followed, 0.06);
    followed.grid.validate();
}

// Half a beat held still in the middle of the take (as a resampling that inserts frames would):
// the beats after it move by half a beat with the dancer; nothing is counted twice.
TEST(MotionBeatGrid, BeatsFollowAnInsertedHalfBeat) {
    std::vector<double> steps;
    const double period = 0.5;
    for (int k = 0; k < 100; ++k) steps.push_back(0.5 + period * k + (k >= 50 ? 0.5 * period : 0.0));
    const Motion m = choreoseg::test::build_dancer(stepping_on(steps, steps.back() + 0.5));
    const MotionGrid fixed = grid_of(m), followed = grid_of(m, following());
    ASSERT_TRUE(fixed.grid.tempo && followed.grid.tempo);
    // The constant grid spreads the jump over the take as a tempo error (0.13 beat); the
    // followed beats keep to the steps but over the window around the jump.
    const double spread_fixed = deviation_spread_beats(fixed.grid.beats, steps, period);
    const double spread_followed = deviation_spread_beats(followed.grid.beats, steps, period);
    EXPECT_GT(spread_fixed, 0.1);
    EXPECT_LT(spread_followed, 0.5 * spread_fixed);
    EXPECT_LT(spread_followed, 0.08);
    // One beat per step, give or take one at each edge.
    EXPECT_NEAR(static_cast<double>(followed.grid.beats.size()), static_cast<double>(steps.size()), 2.0);
    for (std::size_t i = 1; i < followed.grid.beats.size(); ++i)
        EXPECT_GT(followed.grid.beats[i] - followed.grid.beats[i - 1], 0.5 * period);
}

// The beat phase is fitted over the whole take, not read off frames: a dancer whose steps start
// a fraction of a frame later gets beats later by that fraction. At 25 fps a frame is 40 ms, so
// beats rounded to frames would move in 40 ms jumps and miss these shifts by up to 20 ms.
TEST(MotionBeatGrid, BeatsMoveWithTheStepsByFractionsOfAFrame) {
    const double fps = 25.0, period = 0.5;
    double reference = 0.0;
    for (const double shift_s : {0.0, 0.008, 0.016, 0.024, 0.032}) {
        std::vector<double> steps;
        for (int k = 0; k < 80; ++k) steps.push_back(1.0 + shift_s + period * k);
        auto s = stepping_on(steps, steps.back() + 1.0);
        s.fps = fps;
        const MotionGrid g = grid_of(choreoseg::test::build_dancer(s));
        ASSERT_TRUE(g.grid.tempo) << g.no_beat_reason;
        // Against the unshifted steps: the grid has moved by the shift.
        std::vector<double> unshifted;
        for (double t : steps) unshifted.push_back(t - shift_s);
        const double moved = median_timing_s(g.grid.beats, unshifted);
        if (shift_s == 0.0) reference = moved;
        EXPECT_NEAR(moved - reference, shift_s, 0.002) << "shift " << shift_s;
    }
}

// Standing still before and after: the grid covers the danced part only, and count one is
// where the dancing starts.
TEST(MotionBeatGrid, BeatsCoverTheDancedPartAndCountOneIsItsStart) {
    const double bpm = 110.0, period = 60.0 / bpm;
    const MotionGrid g = grid_of(choreoseg::test::build_dancer(stepping(bpm, 3.0, 33.0, 38.0)));
    ASSERT_TRUE(g.grid.tempo) << g.no_beat_reason;
    EXPECT_NEAR(g.active_start_s, 3.0, 0.5);
    EXPECT_NEAR(g.active_end_s, 33.0 + period, 0.6);
    EXPECT_GE(g.grid.beats.front(), g.active_start_s - 0.5 * period - 1e-9);
    EXPECT_LE(g.grid.beats.back(), g.active_end_s + 0.5 * period + 1e-9);
    ASSERT_FALSE(g.grid.eight_count_indices.empty());
    EXPECT_NEAR(g.grid.beats[g.grid.eight_count_indices.front()], g.active_start_s, 0.5 * period + 1e-9);
}

namespace {

// A dancer of figures: each letter of `figures` is `beats_per_figure` beats at `bpm` (a bar by
// default) of its own arm movement, the same letter the same movement wherever it is danced;
// the feet step on every beat. Count one of the first bar is at one_s; the dancer holds it
// still and starts moving on "two" (the arms) and "three" (the first step lands), as a rumba
// breaks on two.
choreoseg::test::DancerScript figures_from_two(const std::string& figures, double bpm, double one_s,
                                               int beats_per_figure = 4) {
    choreoseg::test::DancerScript s;
    const double period = 60.0 / bpm, bar = beats_per_figure * period;
    const double end_s = one_s + bar * static_cast<double>(figures.size());
    s.duration_s = end_s + 1.0;
    s.swing_s = 0.6 * period;
    int k = 0;
    for (double t = one_s + 2.0 * period; t <= end_s + 1e-9; t += period, ++k)
        (k % 2 == 0 ? s.left_touchdowns_s : s.right_touchdowns_s).push_back(t);
    // Each figure bends an elbow m times by a; both ends straight (150 degrees) so the figures
    // join smoothly. The first figure is danced from "two" on.
    auto elbow = [=](bool left) {
        return [=](double t) {
            if (t <= one_s + period || t >= end_s) return 150.0;
            const auto b = static_cast<std::size_t>((t - one_s) / bar);
            double u = (t - one_s) / bar - static_cast<double>(b);
            if (b == 0) u = (u - 1.0 / beats_per_figure) / (1.0 - 1.0 / beats_per_figure);
            const int id = figures[b] - 'A' + 1;
            const double a = left ? 30.0 + 15.0 * (id % 4) : 20.0 + 10.0 * ((3 * id) % 5);
            const int m = left ? 1 + id % 3 : 1 + (2 * id + 1) % 3;
            const double v = std::sin(M_PI * m * u);
            return 150.0 - a * v * v;
        };
    };
    s.left_elbow_deg = elbow(true);
    s.right_elbow_deg = elbow(false);
    return s;
}

// Where the first 8-count start lies from `one_s`, in beats.
double first_eight_count_beats(const MotionGrid& g, double one_s, double period) {
    EXPECT_FALSE(g.grid.eight_count_indices.empty());
    if (g.grid.eight_count_indices.empty()) return 1e9;
    return (g.grid.beats[g.grid.eight_count_indices.front()] - one_s) / period;
}

}  // namespace

// The dancer holds count one still and starts on "two": where the dancing starts says count one
// is a beat late; the figures, which begin and end on bar lines, put it back on one.
TEST(MotionBeatGrid, CountOneFromWhereRepeatedFiguresBeginWhenTheDancerStartsOnTwo) {
    const double bpm = 100.0, period = 60.0 / bpm, one_s = 2.0;
    const Motion m = choreoseg::test::build_dancer(figures_from_two("ABCADBECAFDBCAEBDACBEAFC", bpm, one_s));
    MotionGridParams start_rule;
    start_rule.duple_one_min_repetition_z = 0.0;
    const MotionGrid late = grid_of(m, start_rule), g = grid_of(m);
    ASSERT_TRUE(late.grid.tempo && g.grid.tempo) << g.no_beat_reason;
    EXPECT_NEAR(g.grid.tempo->bpm, bpm, 0.01 * bpm);
    EXPECT_EQ(g.grid.meter, 4);
    // The beats are the steps' (count one itself lies among them, held still).
    const double beat_phase = (g.grid.beats.front() - one_s) / period;
    EXPECT_NEAR(beat_phase, std::round(beat_phase), 0.15);
    // The start rule alone is a beat or two late ...
    const double late_beats = first_eight_count_beats(late, one_s, period);
    EXPECT_GE(std::fabs(late_beats - 8.0 * std::round(late_beats / 8.0)), 0.75);
    EXPECT_FALSE(late.count_one_from_repetition);
    // ... the figures' edges move it onto count one, a whole number of 8-counts from the first.
    const double beats = first_eight_count_beats(g, one_s, period);
    EXPECT_NEAR(beats, 8.0 * std::round(beats / 8.0), 0.25) << "z " << g.count_one_repetition_z;
    EXPECT_TRUE(g.count_one_from_repetition);
    EXPECT_GE(g.count_one_repetition_z, 2.0);
}

// Figures of five beats do not keep to the bar: their edges fall on every beat of it alike and
// say nothing about where it starts, so count one stays where the dancing starts.
TEST(MotionBeatGrid, FiguresAcrossTheBarLeaveCountOneWhereTheDancingStarts) {
    const double bpm = 100.0, period = 60.0 / bpm, one_s = 2.0;
    const Motion m = choreoseg::test::build_dancer(figures_from_two("ABCADBECAFDBCAEB", bpm, one_s, 5));
    MotionGridParams four;  // five-beat figures make no clear bar of their own: the meter is given
    four.meter = 4;
    const MotionGrid g = grid_of(m, four);
    ASSERT_TRUE(g.grid.tempo) << g.no_beat_reason;
    EXPECT_FALSE(g.count_one_from_repetition) << "z " << g.count_one_repetition_z;
    EXPECT_LT(g.count_one_repetition_z, 2.0);
    ASSERT_FALSE(g.grid.eight_count_indices.empty());
    EXPECT_NEAR(g.grid.beats[g.grid.eight_count_indices.front()], g.active_start_s, 0.5 * period + 1e-9);
}

TEST(MotionBeatGrid, GivenMeterIsKept) {
    MotionGridParams p;
    p.meter = 3;
    const MotionGrid g = grid_of(choreoseg::test::build_dancer(stepping(100.0, 0.0, 30.0, 30.0)), p);
    ASSERT_TRUE(g.grid.tempo);
    EXPECT_EQ(g.grid.meter, 3);
    for (std::size_t k = 1; k < g.grid.downbeat_indices.size(); ++k)
        EXPECT_EQ(g.grid.downbeat_indices[k] - g.grid.downbeat_indices[k - 1], 3u);
    for (std::size_t k = 1; k < g.grid.eight_count_indices.size(); ++k)
        EXPECT_EQ(g.grid.eight_count_indices[k] - g.grid.eight_count_indices[k - 1], 6u);
}

TEST(MotionBeatGrid, AStillBodyHasNoBeat) {
    choreoseg::test::DancerScript s;
    s.duration_s = 30.0;
    const MotionGrid g = grid_of(choreoseg::test::build_dancer(s));
    EXPECT_FALSE(g.grid.tempo);
    EXPECT_TRUE(g.grid.beats.empty());
    EXPECT_EQ(g.no_beat_reason, "the body is still");
}

// Steps at random intervals and arms that wander: motion, but no beat. The tempogram's peak
// then stands lower above its noise than any dance's, but not always below the no-beat
// threshold (docs/motion-grid.md, limits): confidence 0.22 and 0.32 for seeds 1 and 3, where
// the Dance-with-Melody takes score 0.26-0.70 and the sample 0.91.
TEST(MotionBeatGrid, AnArrhythmicDancerScoresLowConfidence) {
    double rhythmic = 0.0;
    {
        const MotionGrid g = grid_of(choreoseg::test::build_dancer(stepping(100.0, 0.0, 40.0, 40.0)));
        ASSERT_TRUE(g.grid.tempo);
        rhythmic = g.confidence;
    }
    for (unsigned seed : {1u, 2u, 3u}) {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> gap(0.35, 1.6), level(80.0, 175.0);
        choreoseg::test::DancerScript s;
        s.duration_s = 40.0;
        int k = 0;
        for (double t = gap(rng); t < 40.0; t += gap(rng), ++k)
            (k % 2 == 0 ? s.left_touchdowns_s : s.right_touchdowns_s).push_back(t);
        // Elbows move between random angles at random moments, smoothly.
        std::vector<std::pair<double, double>> keys;
        for (double t = 0.0; t < 41.0; t += gap(rng)) keys.emplace_back(t, level(rng));
        auto wander = [keys](double t) {
            for (std::size_t i = 1; i < keys.size(); ++i)
                if (t <= keys[i].first) {
                    const double u = (t - keys[i - 1].first) / (keys[i].first - keys[i - 1].first);
                    return keys[i - 1].second + (keys[i].second - keys[i - 1].second) * (1 - std::cos(M_PI * u)) / 2;
                }
            return keys.back().second;
        };
        s.left_elbow_deg = wander;
        s.right_elbow_deg = [wander](double t) { return wander(t + 7.3); };
        const MotionGrid g = grid_of(choreoseg::test::build_dancer(s));
        EXPECT_LT(g.confidence, 0.35) << "seed " << seed << ": " << (g.grid.tempo ? g.grid.tempo->bpm : 0.0);
        EXPECT_LT(g.confidence, 0.5 * rhythmic) << seed;
    }
}

TEST(MotionBeatGrid, RejectsAnEmptyTempoRange) {
    const Motion m = choreoseg::test::build_dancer(stepping(100.0, 0.0, 10.0, 10.0));
    MotionGridParams p;
    p.min_bpm = 150.0;
    p.max_bpm = 100.0;
    EXPECT_THROW(grid_of(m, p), std::invalid_argument);
}
