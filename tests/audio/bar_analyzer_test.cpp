// SPDX-License-Identifier: GPL-3.0-or-later
// The bar analyser: meter, downbeat phase and 8-count phase. First through the whole analysis
// when kicks fall on beats 1 and 3: only the bass line's chord change tells the bar line from
// the half bar (the commonest GTZAN downbeat error before the bass cue). Then alone, on the
// beats of a click train with accented downbeats and a bass change on each bar line.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "audio/test_signals.h"
#include "bar_analyzer.h"
#include "choreoseg/audio/analyze.h"
#include "novelty.h"
#include "onset_features.h"

using namespace choreoseg;
using namespace choreoseg::test;

namespace {
constexpr int kBarTestRate = 22050;

struct HalfBarPiece {
    std::vector<double> beats;
    std::size_t first_downbeat = 1;  // one pickup beat
    float kick_on_one = 0.45f;
    float kick_on_three = 0.6f;  // louder than on 1: kicks alone put the bar on beat 3
    bool bass = true;
};

// Kicks on 1 and 3, hats on every beat, and (optionally) a bass note per bar whose root
// changes on the bar line. The bass is a pure tone below 110 Hz, out of reach of the main
// 110-2000 Hz chroma: nothing else marks the bar.
std::vector<float> render(const HalfBarPiece& p, double duration_s) {
    std::vector<float> x(static_cast<std::size_t>(duration_s * kBarTestRate), 0.0f);
    std::mt19937 rng(11);
    static const double kRootsHz[] = {65.41, 82.41, 55.0, 73.42};  // C2 E2 A1 D2
    for (std::size_t i = 0; i < p.beats.size(); ++i) {
        const long pos = (static_cast<long>(i) - static_cast<long>(p.first_downbeat)) % 4;
        const long in_bar = (pos + 4) % 4;
        if (in_bar == 0) add_kick(x, kBarTestRate, p.beats[i], p.kick_on_one);
        if (in_bar == 2) add_kick(x, kBarTestRate, p.beats[i], p.kick_on_three);
        add_hat(x, kBarTestRate, p.beats[i], 0.15f, rng);
        if (!p.bass) continue;
        const long bar = (static_cast<long>(i) - static_cast<long>(p.first_downbeat) + 4) / 4;
        const double f = kRootsHz[bar % 4];
        const double next = i + 1 < p.beats.size() ? p.beats[i + 1] : duration_s;
        for (auto k = static_cast<std::size_t>(p.beats[i] * kBarTestRate);
             k < static_cast<std::size_t>(next * kBarTestRate) && k < x.size(); ++k)
            x[k] += 0.12f * static_cast<float>(std::sin(2 * std::numbers::pi * f *
                                                        static_cast<double>(k) / kBarTestRate));
    }
    return x;
}

std::vector<double> truth_downbeats(const HalfBarPiece& p) {
    std::vector<double> t;
    for (std::size_t i = p.first_downbeat; i < p.beats.size(); i += 4) t.push_back(p.beats[i]);
    return t;
}

audio::AudioAnalysis run(const std::vector<float>& x) {
    return audio::analyze_samples(x.data(), x.size(), kBarTestRate, {}, "half_bar.wav");
}
}  // namespace

TEST(BarPhase, BassChordChangeOutvotesTheLouderKickOnBeatThree) {
    HalfBarPiece p;
    p.beats = steady_beats(112, 0.5, 21.5);
    const auto a = run(render(p, 22));
    ASSERT_EQ(a.grid.meter, 4);
    EXPECT_GE(hit_rate(truth_downbeats(p), a.grid.downbeat_times(), 0.05), 0.9)
        << "the bar must start where the bass changes root, not on the louder kick";
}

TEST(BarPhase, BassChordChangeAlsoWorksAtADifferentTempoAndPickup) {
    HalfBarPiece p;
    p.beats = steady_beats(96, 0.8, 22.0);
    p.first_downbeat = 3;
    const auto a = run(render(p, 22.5));
    ASSERT_EQ(a.grid.meter, 4);
    EXPECT_GE(hit_rate(truth_downbeats(p), a.grid.downbeat_times(), 0.05), 0.9);
}

TEST(BarPhase, WithoutABassLineTheKickAccentStillDecides) {
    // No bass: the louder kick marks the bar, and the bass rule must not overturn it.
    HalfBarPiece p;
    p.beats = steady_beats(112, 0.5, 21.5);
    p.bass = false;
    p.kick_on_one = 0.6f;
    p.kick_on_three = 0.35f;
    const auto a = run(render(p, 22));
    ASSERT_EQ(a.grid.meter, 4);
    EXPECT_GE(hit_rate(truth_downbeats(p), a.grid.downbeat_times(), 0.05), 0.9);
}

// The bar analyser alone: beats given (as the tracker hands them over), features and novelty
// from a rendered click train whose downbeats carry a louder kick and whose bass tone changes
// root on every bar line, as a real song's harmony does.
namespace {
constexpr double kBarFps = 100.0;  // frames per second of the onset features

struct BarInput {
    std::vector<double> beat_frames;
    audio::OnsetFeatures features;
    std::vector<float> novelty;
};

BarInput click_train_with_bar_changes(int meter, std::size_t first_downbeat, double bpm) {
    DrumSpec s;
    s.rate = audio::OnsetParams{}.sample_rate_hz;
    s.duration_s = 20.0;
    s.meter = meter;
    s.first_downbeat = first_downbeat;
    s.chord_per_bar = true;  // the bass root changes on each bar line
    s.beats = steady_beats(bpm, 0.5, 19.5);
    const auto x = render_drums(s);
    audio::OnsetAnalyzer onsets;
    onsets.push(x.data(), x.size());
    BarInput in;
    in.features = onsets.finish();
    in.novelty = audio::combine_novelty(in.features);
    for (double t : s.beats) in.beat_frames.push_back(t * kBarFps);
    return in;
}
}  // namespace

TEST(BarAnalyzer, AccentsAndBassChangesGiveTheDownbeat) {
    const auto in = click_train_with_bar_changes(4, 2, 120.0);
    const auto r = audio::analyse_bars(in.beat_frames, in.features, in.novelty, std::nullopt,
                                       std::nullopt);
    EXPECT_EQ(r.meter, 4);
    EXPECT_EQ(r.first_downbeat, 2u);
}

TEST(BarAnalyzer, ThreeBeatBarsGiveAThreeFourMeter) {
    const auto in = click_train_with_bar_changes(3, 1, 132.0);
    const auto r = audio::analyse_bars(in.beat_frames, in.features, in.novelty, std::nullopt,
                                       std::nullopt);
    EXPECT_EQ(r.meter, 3);
    EXPECT_EQ(r.first_downbeat, 1u);
}

TEST(BarAnalyzer, AGivenMeterIsKept) {
    const auto in = click_train_with_bar_changes(4, 0, 120.0);
    EXPECT_EQ(audio::analyse_bars(in.beat_frames, in.features, in.novelty, 3, std::nullopt).meter,
              3);
}

TEST(BarAnalyzer, AGivenDownbeatPinsThePhaseAndStartsAnEightCount) {
    const auto in = click_train_with_bar_changes(4, 2, 120.0);
    const auto r =
        audio::analyse_bars(in.beat_frames, in.features, in.novelty, std::nullopt, 7);
    EXPECT_EQ(r.meter, 4);
    EXPECT_EQ(r.first_downbeat, 3u);  // beat 7 is a downbeat: bars start at 3, 7, 11, ...
    // Downbeats 3, 7, ...: beat 7 is the second, so 8-counts start on the odd downbeats.
    EXPECT_EQ(r.eight_count_phase, 1u);
}

TEST(BarAnalyzer, FewerThanTwoBeatsGiveTheDefaultBar) {
    const auto r = audio::analyse_bars({50.0}, audio::OnsetFeatures{}, {}, std::nullopt,
                                       std::nullopt);
    EXPECT_EQ(r.meter, 4);
    EXPECT_EQ(r.first_downbeat, 0u);
}
