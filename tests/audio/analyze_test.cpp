// SPDX-License-Identifier: GPL-3.0-or-later
// The beat pipeline on signals with exact truth: tempo, beats, bars, rate independence,
// tempo changes, silence and beatless input.
#include "choreoseg/audio/analyze.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "audio/test_signals.h"
#include "support/test_support.h"

using namespace choreoseg;
using namespace choreoseg::test;

namespace {
audio::AudioAnalysis run(const std::vector<float>& x, int rate,
                         const audio::AnalysisOptions& o = {}) {
    return audio::analyze_samples(x.data(), x.size(), rate, o, "test.wav");
}
}  // namespace

TEST(AnalyzeSamples, SteadyKickTrackGivesTempoAndEveryBeatFromTheFirst) {
    DrumSpec s;
    s.beats = steady_beats(124, 0.5, 19.5);
    const auto a = run(render_drums(s), s.rate);
    ASSERT_TRUE(a.grid.tempo);
    EXPECT_NEAR(a.grid.tempo->bpm, 124, 124 * 0.02);
    EXPECT_GT(a.grid.tempo->confidence, 0.3);
    EXPECT_GE(hit_rate(s.beats, a.grid.beats, 0.03), 0.98);
    ASSERT_FALSE(a.grid.beats.empty());
    EXPECT_NEAR(a.grid.beats.front(), 0.5, 0.03) << "no warm-up: the first beat is found";
    EXPECT_LE(a.grid.beats.size(), s.beats.size() + 1) << "no extra beats";
    EXPECT_NO_THROW(a.grid.validate());
    EXPECT_TRUE(a.warnings.empty());
}

TEST(AnalyzeSamples, DownbeatsFollowTheAccentedChordChanges) {
    DrumSpec s;
    s.beats = steady_beats(110, 0.6, 19.5);
    s.first_downbeat = 2;  // the piece starts with two pickup beats
    const auto a = run(render_drums(s), s.rate);
    ASSERT_GE(a.grid.downbeat_indices.size(), 4u);
    EXPECT_EQ(a.grid.meter, 4);
    const auto db = a.grid.downbeat_times();
    std::vector<double> truth;
    for (std::size_t i = s.first_downbeat; i < s.beats.size(); i += 4) truth.push_back(s.beats[i]);
    EXPECT_GE(hit_rate(truth, db, 0.05), 0.9);
    for (std::size_t e : a.grid.eight_count_indices)
        EXPECT_TRUE(
            std::binary_search(a.grid.downbeat_indices.begin(), a.grid.downbeat_indices.end(), e));
}

TEST(AnalyzeSamples, ThreeFourIsRecognised) {
    DrumSpec s;
    s.meter = 3;
    s.beats = steady_beats(96, 0.5, 19.5);
    const auto a = run(render_drums(s), s.rate);
    EXPECT_EQ(a.grid.meter, 3);
    std::vector<double> truth;
    for (std::size_t i = 0; i < s.beats.size(); i += 3) truth.push_back(s.beats[i]);
    EXPECT_GE(hit_rate(truth, a.grid.downbeat_times(), 0.05), 0.9);
}

TEST(AnalyzeSamples, MeterOverrideAndFirstDownbeatAreObeyed) {
    DrumSpec s;
    s.beats = steady_beats(120, 0.5, 19.5);
    audio::AnalysisOptions o;
    o.meter = 4;
    o.first_downbeat_s = s.beats[1];  // against the music's own accent
    const auto a = run(render_drums(s), s.rate, o);
    ASSERT_FALSE(a.grid.eight_count_indices.empty());
    const auto db = a.grid.downbeat_times();
    EXPECT_TRUE(std::any_of(db.begin(), db.end(),
                            [&](double t) { return std::abs(t - s.beats[1]) < 0.03; }));
    const auto ec = a.grid.eight_count_times();
    EXPECT_TRUE(std::any_of(ec.begin(), ec.end(),
                            [&](double t) { return std::abs(t - s.beats[1]) < 0.03; }));
}

// A given downbeat pins where the bar starts, not how long it is: a 4/4 song with count one
// pinned one beat after its own accent stays 4/4 (restricting the meter search to the pinned
// phase let 3/4 win, the music's own bar lines being elsewhere).
TEST(AnalyzeSamples, FirstDownbeatPinsThePhaseButNotTheMeter) {
    DrumSpec s;
    s.beats = steady_beats(120, 0.5, 19.5);
    const auto free = run(render_drums(s), s.rate);
    ASSERT_EQ(free.grid.meter, 4);
    for (std::size_t shift : {1u, 2u, 3u}) {
        audio::AnalysisOptions o;
        o.first_downbeat_s = s.beats[free.grid.downbeat_indices[2] + shift];
        const auto a = run(render_drums(s), s.rate, o);
        EXPECT_EQ(a.grid.meter, 4) << "shift " << shift;
        const auto ec = a.grid.eight_count_times();
        EXPECT_TRUE(std::any_of(ec.begin(), ec.end(), [&](double t) { return std::abs(t - *o.first_downbeat_s) < 0.03; }))
            << "shift " << shift;
    }
}

TEST(AnalyzeSamples, OffbeatHatsDoNotPullTheBeatHalfABeatLate) {
    DrumSpec s;
    s.beats = steady_beats(128, 0.5, 19.5);
    s.offbeat_hats = true;
    const auto a = run(render_drums(s), s.rate);
    EXPECT_GE(hit_rate(s.beats, a.grid.beats, 0.03), 0.95);
}

TEST(AnalyzeSamples, SameSignalAtOtherRatesAndChannelsGivesTheSameBeats) {
    DrumSpec s;
    s.beats = steady_beats(117, 0.4, 14.5);
    s.duration_s = 15;
    s.rate = 44100;
    const auto x44 = render_drums(s);
    const auto x22 = resample_naive(x44, 44100, 22050);
    const auto a44 = run(x44, 44100);
    const auto a22 = run(x22, 22050);
    ASSERT_TRUE(a44.grid.tempo && a22.grid.tempo);
    EXPECT_NEAR(a44.grid.tempo->bpm, a22.grid.tempo->bpm, 0.5);
    ASSERT_EQ(a44.grid.beats.size(), a22.grid.beats.size());
    for (std::size_t i = 0; i < a44.grid.beats.size(); ++i)
        EXPECT_NEAR(a44.grid.beats[i], a22.grid.beats[i], 0.005) << i;

    TempDir dir;
    ASSERT_TRUE(
        write_sound((dir / "mono.wav").string(), x44, 44100, SF_FORMAT_WAV | SF_FORMAT_PCM_16, 1));
    ASSERT_TRUE(write_sound((dir / "stereo.wav").string(), x44, 44100,
                            SF_FORMAT_WAV | SF_FORMAT_PCM_16, 2));
    const auto m = audio::analyze_file((dir / "mono.wav").string());
    const auto st = audio::analyze_file((dir / "stereo.wav").string());
    EXPECT_EQ(st.info.channels, 2);
    ASSERT_EQ(m.grid.beats.size(), st.grid.beats.size());
    for (std::size_t i = 0; i < m.grid.beats.size(); ++i)
        EXPECT_NEAR(m.grid.beats[i], st.grid.beats[i], 0.002);
}

TEST(AnalyzeSamples, TempoStepIsFollowed) {
    DrumSpec s;
    s.beats = steady_beats(100, 0.5, 12.0);
    for (double t = s.beats.back() + 60.0 / 130; t < 25.5; t += 60.0 / 130) s.beats.push_back(t);
    s.duration_s = 26;
    const auto a = run(render_drums(s), s.rate);
    std::vector<double> before, after;
    for (double t : s.beats) (t < 10 ? before : after).push_back(t);
    after.erase(std::remove_if(after.begin(), after.end(), [](double t) { return t < 15; }),
                after.end());
    EXPECT_GE(hit_rate(before, a.grid.beats, 0.04), 0.95);
    EXPECT_GE(hit_rate(after, a.grid.beats, 0.04), 0.95);
}

TEST(AnalyzeSamples, LeadingSilenceHasNoBeatsAndTheFirstBeatIsFound) {
    DrumSpec s;
    s.beats = steady_beats(120, 4.0, 19.5);
    const auto a = run(render_drums(s), s.rate);
    ASSERT_FALSE(a.grid.beats.empty());
    EXPECT_NEAR(a.grid.beats.front(), 4.0, 0.03);
    EXPECT_GE(hit_rate(s.beats, a.grid.beats, 0.03), 0.97);
}

TEST(AnalyzeSamples, KnownTempoHoldsTheTrackerNearIt) {
    DrumSpec s;
    s.beats = steady_beats(90, 0.5, 19.5);
    audio::AnalysisOptions o;
    o.bpm = 180;  // the user counts double time: beats at twice the kick rate
    const auto a = run(render_drums(s), s.rate, o);
    ASSERT_TRUE(a.grid.tempo);
    EXPECT_NEAR(a.grid.tempo->bpm, 180, 180 * 0.04);
    EXPECT_GE(hit_rate(s.beats, a.grid.beats, 0.03), 0.95);
    EXPECT_GT(a.grid.beats.size(), s.beats.size() * 17 / 10);
}

class Beatless : public ::testing::TestWithParam<const char*> {};

TEST_P(Beatless, GivesNoBeatsNullTempoAndAMessage) {
    const std::string kind = GetParam();
    const int rate = 22050;
    std::vector<float> x(static_cast<std::size_t>(15 * rate), 0.0f);
    std::mt19937 rng(3);
    std::normal_distribution<float> n(0, 0.2f);
    if (kind == "pink_noise") {
        // Paul Kellet's economy pink filter over white noise.
        float b0 = 0, b1 = 0, b2 = 0;
        for (auto& v : x) {
            const float w = n(rng);
            b0 = 0.99765f * b0 + w * 0.0990460f;
            b1 = 0.96300f * b1 + w * 0.2965164f;
            b2 = 0.57000f * b2 + w * 1.0526913f;
            v = 0.3f * (b0 + b1 + b2 + w * 0.1848f);
        }
    } else if (kind == "white_noise") {
        for (auto& v : x) v = n(rng);
    } else if (kind == "tone") {
        for (std::size_t i = 0; i < x.size(); ++i)
            x[i] = 0.5f * static_cast<float>(std::sin(2 * std::numbers::pi * 440.0 *
                                                      static_cast<double>(i) / rate));
    } else if (kind == "chord") {
        for (std::size_t i = 0; i < x.size(); ++i) {
            const double t = static_cast<double>(i) / rate;
            x[i] = static_cast<float>(0.2 * (std::sin(2 * std::numbers::pi * 261.63 * t) +
                                             std::sin(2 * std::numbers::pi * 329.63 * t) +
                                             std::sin(2 * std::numbers::pi * 392.0 * t)));
        }
    } else if (kind == "dc") {
        std::fill(x.begin(), x.end(), 0.7f);
    }  // "silence": zeros
    const auto a = run(x, rate);
    EXPECT_FALSE(a.grid.tempo) << kind << ": " << a.grid.tempo->bpm;
    EXPECT_TRUE(a.grid.beats.empty()) << kind;
    ASSERT_FALSE(a.warnings.empty());
    EXPECT_NE(a.warnings.front().find("no beat"), std::string::npos);
    EXPECT_NE(a.warnings.front().find("test.wav"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Kinds, Beatless,
                         ::testing::Values("silence", "pink_noise", "white_noise", "tone", "chord",
                                           "dc"));

TEST(AnalyzeSamples, ClippedMusicStillHasItsBeats) {
    DrumSpec s;
    s.beats = steady_beats(126, 0.5, 19.5);
    auto x = render_drums(s);
    for (auto& v : x) v = std::clamp(v * 8.0f, -1.0f, 1.0f);
    const auto a = run(x, s.rate);
    ASSERT_TRUE(a.grid.tempo);
    EXPECT_NEAR(a.grid.tempo->bpm, 126, 126 * 0.02);
    EXPECT_GE(hit_rate(s.beats, a.grid.beats, 0.03), 0.95);
}

TEST(AnalyzeSamples, SingleSampleAndBadSamplesAreHandled) {
    const float one = 0.5f;
    const auto a = audio::analyze_samples(&one, 1, 44100, {}, "one.wav");
    EXPECT_TRUE(a.grid.beats.empty());
    EXPECT_FALSE(a.warnings.empty());
    const float bad[] = {0.1f, std::nanf(""), 0.2f};
    EXPECT_THROW(audio::analyze_samples(bad, 3, 44100, {}, "nan.wav"), audio::DecodeError);
    EXPECT_THROW(audio::analyze_samples(bad, 0, 44100, {}, "empty.wav"), audio::DecodeError);
}

TEST(AnalyzeSamples, AubioTrackerFillsTheSameGridContract) {
    DrumSpec s;
    s.beats = steady_beats(120, 0.5, 19.5);
    audio::AnalysisOptions o;
    o.tracker = audio::Tracker::Aubio;
    const auto a = run(render_drums(s), s.rate, o);
    ASSERT_TRUE(a.grid.tempo);
    EXPECT_NEAR(a.grid.tempo->bpm, 120, 6);
    EXPECT_GT(a.grid.beats.size(), 20u);
    EXPECT_NO_THROW(a.grid.validate());
    EXPECT_EQ(a.grid.downbeat_indices.size(), (a.grid.beats.size() + 3) / 4);
}

TEST(AnalyzeSamples, InconsistentOptionsAreRejected) {
    const std::vector<float> x(1000, 0.0f);
    audio::AnalysisOptions o;
    o.min_bpm = 150;
    o.max_bpm = 100;
    EXPECT_THROW(run(x, 8000, o), std::invalid_argument);
}

TEST(AnalyzeSamples, SyncopatedAccentsDoNotPullTheLocalTempoToFourThirds) {
    // A rumba-like bar for the first 20 s: a faint pulse on every beat, loud hits at 0, 1.5 and
    // 2.5 beats (intervals 1.5, 1, 1.5), whose mean interval is 4/3 of the beat. Then 12 s of
    // plain beats. The local tempo must stay at the beat's metrical level while the pulse is
    // still there (DANCE_R_2's rumba was tracked at 1.5, 1, 1.5 beat intervals), and
    // TempoStepIsFollowed shows it still moves when the old pulse is gone.
    const int rate = 44100;
    const double T = 60.0 / 87;
    const auto beats = steady_beats(87, 0.5, 31.5);
    std::vector<float> x(static_cast<std::size_t>(32 * rate), 0.0f);
    std::mt19937 rng(3);
    for (double t : beats) {
        add_kick(x, rate, t, t < 20.0 ? 0.08f : 0.6f);
        add_hat(x, rate, t, 0.05f, rng);
    }
    for (double bar = 0.5; bar < 20.0; bar += 4 * T)
        for (double pos : {0.0, 1.5, 2.5}) {
            add_kick(x, rate, bar + pos * T, 1.0f);
            add_hat(x, rate, bar + pos * T, 0.6f, rng);
        }
    const auto a = run(x, rate);
    // Which of the two phases the pulse is heard on is the anti-phase check's business; what
    // must hold is the metrical level: beat intervals of one period, not 1.5, 1, 1.5.
    std::size_t regular = 0, all = 0;
    for (std::size_t i = 1; i < a.grid.beats.size(); ++i) {
        if (a.grid.beats[i - 1] < 2.0 || a.grid.beats[i] > 19.0) continue;
        ++all;
        if (std::abs((a.grid.beats[i] - a.grid.beats[i - 1]) / T - 1.0) < 0.15) ++regular;
    }
    ASSERT_GT(all, 15u);
    EXPECT_GE(static_cast<double>(regular) / static_cast<double>(all), 0.9);
}
