// SPDX-License-Identifier: GPL-3.0-or-later
// The default tracker with the learned beat activation mixed into its beat tracking
// (tunables.beat_net_weight): tempo and no-beat decisions from the onset curve, beat
// positions from the mix; and the one-transform front end that feeds both.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "audio/test_signals.h"
#include "bar_analyzer.h"
#include "choreoseg/audio/analyze.h"
#include "grid_decoder.h"
#include "log_filterbank.h"
#include "audio/flat_onset_features.h"
#include "onset_features.h"
#include "support/test_support.h"

using namespace choreoseg;
using namespace choreoseg::audio;
using namespace choreoseg::test;

namespace {
constexpr double kMixFps = 100.0;

// One-frame spikes at the given times over a small floor, so no frame is exactly zero.
std::vector<float> mix_spikes(const std::vector<double>& times_s, std::size_t frames, float height) {
    std::vector<float> a(frames, 0.05f);
    for (double t : times_s) {
        const long k = std::lround(t * kMixFps);
        if (k >= 0 && k < static_cast<long>(frames)) a[static_cast<std::size_t>(k)] = height;
    }
    return a;
}

AnalysisOptions mix_gate_open() {
    AnalysisOptions o;
    o.tunables.min_onset_flux = 0;
    o.tunables.min_flux_peakiness = 0;
    return o;
}
}  // namespace

TEST(BeatCurveMix, WeightZeroOrASilentLearnedCurveLeavesTheNoveltyAlone) {
    const std::vector<float> nov = {0.5f, 2.0f, 0.5f, 1.0f};
    EXPECT_EQ(mix_beat_curve(nov, {9, 9, 9, 9}, 0.0), nov);
    EXPECT_EQ(mix_beat_curve(nov, {0, 0, 0, 0}, 0.7), nov);
    EXPECT_EQ(mix_beat_curve(nov, {}, 0.7), nov);
}

TEST(BeatCurveMix, LearnedCurveIsScaledToTheNoveltyMeanThenMixed) {
    const std::vector<float> nov = {0.5f, 2.0f, 0.5f, 1.0f};   // mean 1
    const std::vector<float> learned = {0.1f, 0.1f, 0.6f, 0.0f};  // mean 0.2: x5
    const auto full = mix_beat_curve(nov, learned, 1.0);
    ASSERT_EQ(full.size(), 4u);
    EXPECT_NEAR(full[0], 0.5, 1e-6);
    EXPECT_NEAR(full[2], 3.0, 1e-6);
    EXPECT_NEAR(full[3], 0.0, 1e-6);
    const auto half = mix_beat_curve(nov, learned, 0.5);
    EXPECT_NEAR(half[1], 0.5 * 2.0 + 0.5 * 0.5, 1e-6);
    EXPECT_NEAR(half[2], 0.5 * 0.5 + 0.5 * 3.0, 1e-6);
}

TEST(BeatCurveMix, ALearnedCurveOneFrameShortKeepsTheLastNoveltyFrame) {
    const std::vector<float> nov = {1.0f, 1.0f, 1.0f};
    const auto m = mix_beat_curve(nov, {2.0f, 0.0f}, 1.0);  // mean over its 2 frames: 1
    ASSERT_EQ(m.size(), 3u);
    EXPECT_NEAR(m[0], 2.0, 1e-6);
    EXPECT_NEAR(m[1], 0.0, 1e-6);
    EXPECT_NEAR(m[2], 1.0, 1e-6);
}

// The onset curve says where the tempo is; the learned curve marks the same tempo half a
// beat later. The weight decides which phase the beats take; the tempo is the onset curve's.
TEST(BeatCurveMix, TheWeightMovesThePhaseButNotTheTempo) {
    const std::size_t n = 2000;  // 20 s
    const double bpm = 120, period_s = 60.0 / bpm;
    const auto on = steady_beats(bpm, 0.40, 19.6);
    const auto off = steady_beats(bpm, 0.40 + period_s / 2, 19.6);
    const auto nov = mix_spikes(on, n, 3.0f);
    const auto learned = mix_spikes(off, n, 0.9f);
    GridDecoderParams p;
    p.beat_offset_s = 0;  // hand-made curves have no onset lead
    auto o = mix_gate_open();
    for (double w : {0.0, 1.0}) {
        o.tunables.beat_net_weight = w;
        const auto d = decode_grid(nov, flat_onset_features(n, kMixFps), o, p, &learned);
        ASSERT_TRUE(d.grid.tempo) << w;
        EXPECT_NEAR(d.grid.tempo->bpm, bpm, bpm * 0.01) << w;
        const auto& truth = w > 0 ? off : on;
        // Interior beats: the chain may start or stop a beat early at either end.
        const std::vector<double> inner(truth.begin() + 2, truth.end() - 2);
        EXPECT_LE(test::worst_miss_s(inner, d.grid.beats), 0.011) << "weight " << w;
    }
}

// No learned curve given: the weight is ignored, as for the rule tracker's own callers.
TEST(BeatCurveMix, WithoutALearnedCurveTheWeightChangesNothing) {
    const std::size_t n = 1500;
    const auto on = steady_beats(100, 0.3, 14.6);
    const auto nov = mix_spikes(on, n, 3.0f);
    auto o = mix_gate_open();
    const auto plain = decode_grid(nov, flat_onset_features(n, kMixFps), o);
    o.tunables.beat_net_weight = 1.0;
    const auto weighted = decode_grid(nov, flat_onset_features(n, kMixFps), o);
    EXPECT_EQ(plain.grid.beats, weighted.grid.beats);
}

// One FFT per frame feeds both: the filterbank fed by the onset analyser's frames equals the
// filterbank run on the samples itself, value for value.
TEST(LearnedFrontEnd, SharedFramesGiveTheFilterbankItsOwnValues) {
    std::mt19937 rng(11);
    DrumSpec s;
    s.rate = 16000;
    s.beats = steady_beats(128, 0.2, 4.8);
    s.duration_s = 5;
    auto x = render_drums(s);
    std::normal_distribution<float> noise(0, 0.01f);
    for (auto& v : x) v += noise(rng);
    LogFilterbank own;
    own.push(x.data(), x.size());
    const auto expected = own.finish();

    OnsetAnalyzer onsets;
    LogFilterbank fed;
    ASSERT_TRUE(fed.shares_frames_with(onsets.params().frame_samples, onsets.params().hop_samples,
                                       onsets.params().sample_rate_hz));
    onsets.on_frame([&](const FrameSpectrum& sp) { fed.add_frame(sp); });
    for (std::size_t i = 0; i < x.size(); i += 777) onsets.push(x.data() + i, std::min<std::size_t>(777, x.size() - i));
    const auto f = onsets.finish();
    const auto got = fed.take();
    EXPECT_EQ(got.frames(), f.frames());
    EXPECT_EQ(got.bands, expected.bands);
    EXPECT_EQ(got.values, expected.values);
}

TEST(LearnedBeatOption, WeightOutsideZeroToOneIsRefused) {
    const std::vector<float> x(16000, 0.1f);
    AnalysisOptions o;
    o.tunables.beat_net_weight = 1.5;
    EXPECT_THROW(analyze_samples(x.data(), x.size(), 16000, o), std::invalid_argument);
    o.tunables.beat_net_weight = -0.1;
    EXPECT_THROW(analyze_samples(x.data(), x.size(), 16000, o), std::invalid_argument);
}

TEST(LearnedBeatOption, MissingWeightsFileIsAnErrorNamingIt) {
    const std::vector<float> x(16000, 0.1f);
    AnalysisOptions o;
    o.tunables.beat_net_weight = 0.5;
    o.beat_model = "/nonexistent/dir/fold9.bin";
    try {
        analyze_samples(x.data(), x.size(), 16000, o, "song.wav");
        FAIL() << "ran without its weights";
    } catch (const DecodeError& e) {
        EXPECT_NE(std::string(e.what()).find("fold9.bin"), std::string::npos) << e.what();
    }
}

// End to end on a drum track the network never saw: the mix keeps the onset curve's tempo
// and puts the beats on the hits.
TEST(LearnedBeatOption, DrumTrackKeepsItsTempoAndBeatsWithTheMix) {
    DrumSpec s;
    s.beats = steady_beats(120, 0.5, 19.5);
    const auto x = render_drums(s);
    AnalysisOptions o;
    o.tunables.beat_net_weight = 0.5;
    const auto a = analyze_samples(x.data(), x.size(), s.rate, o, "drums.wav");
    ASSERT_TRUE(a.grid.tempo);
    EXPECT_NEAR(a.grid.tempo->bpm, 120, 120 * 0.04);
    EXPECT_GE(hit_rate(s.beats, a.grid.beats, 0.07), 0.9);
    EXPECT_NO_THROW(a.grid.validate());
}

// The learned downbeat activation as a bar-phase cue: over flat features (no kick, chord or
// accent contrast) the phase it marks wins when it is weighted, and it is ignored at weight 0.
TEST(LearnedDownbeatCue, ThePhaseTheActivationMarksWinsWhenWeighted) {
    const std::size_t n = 2100, beats_n = 40;
    std::vector<double> beats;
    for (std::size_t i = 0; i < beats_n; ++i) beats.push_back(20.0 + 50.0 * static_cast<double>(i));
    const auto f = flat_onset_features(n, kMixFps);
    const std::vector<float> nov(n, 1.0f);
    std::vector<float> learned(n, 0.05f);
    for (std::size_t i = 1; i < beats_n; i += 4) learned[static_cast<std::size_t>(beats[i])] = 0.9f;
    BarParams p;
    p.learned_downbeat_weight = 1.0;
    const auto r = analyse_bars(beats, f, nov, std::nullopt, std::nullopt, p, &learned);
    EXPECT_EQ(r.meter, 4);
    EXPECT_EQ(r.first_downbeat, 1u);
    // Marks on beats 2, 6, 10, ...: the phase follows them.
    std::vector<float> later(n, 0.05f);
    for (std::size_t i = 2; i < beats_n; i += 4) later[static_cast<std::size_t>(beats[i])] = 0.9f;
    EXPECT_EQ(analyse_bars(beats, f, nov, std::nullopt, std::nullopt, p, &later).first_downbeat, 2u);
    p.learned_downbeat_weight = 0.0;
    const auto ignored = analyse_bars(beats, f, nov, std::nullopt, std::nullopt, p, &learned);
    const auto without = analyse_bars(beats, f, nov, std::nullopt, std::nullopt, p);
    EXPECT_EQ(ignored.first_downbeat, without.first_downbeat);
    EXPECT_EQ(ignored.meter, without.meter);
}

TEST(LearnedBeatOption, NegativeDownbeatWeightIsRefused) {
    const std::vector<float> x(16000, 0.1f);
    AnalysisOptions o;
    o.tunables.downbeat_net_weight = -1;
    EXPECT_THROW(analyze_samples(x.data(), x.size(), 16000, o), std::invalid_argument);
}

// The network's front end shares the onset features' transform: with the beat weight at 0 and
// only the downbeat cue learned, tempo and beats are the onset tracker's exactly.
TEST(LearnedBeatOption, ZeroBeatWeightKeepsTheOnsetTrackersBeatsExactly) {
    DrumSpec s;
    s.beats = steady_beats(112, 0.35, 14.5);
    s.duration_s = 15;
    const auto x = render_drums(s);
    const AnalysisOptions dsp;
    AnalysisOptions learned_bars;
    learned_bars.tunables.downbeat_net_weight = 1.0;
    const auto a = analyze_samples(x.data(), x.size(), s.rate, dsp, "drums.wav");
    const auto b = analyze_samples(x.data(), x.size(), s.rate, learned_bars, "drums.wav");
    ASSERT_TRUE(a.grid.tempo);
    ASSERT_TRUE(b.grid.tempo);
    EXPECT_EQ(a.grid.tempo->bpm, b.grid.tempo->bpm);
    EXPECT_EQ(a.grid.beats, b.grid.beats);
    EXPECT_EQ(a.novelty, b.novelty);
}
