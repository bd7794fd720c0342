// SPDX-License-Identifier: GPL-3.0-or-later
// The Eigen inference of the learned beat activation against torch's output on the same
// input (fixture written by tools/train/export_reference.py), and weights-file validation.
#include "beat_activation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include "beat_activation_tracker.h"
#include "choreoseg/audio/analyze.h"
#include "audio/test_signals.h"
#include "support/test_support.h"

using namespace choreoseg;
using namespace choreoseg::test;

namespace {
// float32 convolutions summed in a different order than torch's: ~1e-6 in practice; 1e-4
// still fails on any wrong tap, offset or padding (those move outputs by > 1e-2).
constexpr double kTorchTolerance = 1e-4;

// The formula of export_reference.py's reference_input().
audio::Spectrogram reference_input(int frames, int bands) {
    audio::Spectrogram s;
    s.bands = bands;
    for (int t = 0; t < frames; ++t) {
        const double pulse = t % 37 < 2 ? 3.0 : 0.0;
        for (int b = 0; b < bands; ++b)
            s.values.push_back(static_cast<float>(
                2.0 + std::sin(0.05 * t * (1.0 + static_cast<double>(b) / bands)) +
                pulse * std::exp(-b / 32.0)));
    }
    return s;
}

std::vector<std::pair<double, double>> read_reference(const std::filesystem::path& p) {
    std::ifstream f(p);
    std::vector<std::pair<double, double>> out;
    std::string line;
    while (std::getline(f, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream is(line);
        double a = 0, b = 0;
        is >> a >> b;
        out.emplace_back(a, b);
    }
    return out;
}

std::vector<unsigned char> shipped_bytes() {
    const auto s = read_file(source_dir() / "data/models/beat_tcn_v1.bin");
    return {s.begin(), s.end()};
}
}  // namespace

TEST(BeatActivation, EigenInferenceMatchesTorchOnTheFixture) {
    const auto ref = read_reference(source_dir() / "tests/audio/data/beat_tcn_v1_reference.txt");
    ASSERT_EQ(ref.size(), 400u);
    const auto model = audio::BeatActivationModel::shipped();
    const auto act = model.run(reference_input(400, model.bands()));
    ASSERT_EQ(act.beat.size(), ref.size());
    double worst = 0;
    for (std::size_t t = 0; t < ref.size(); ++t) {
        worst = std::max(worst, std::abs(act.beat[t] - ref[t].first));
        worst = std::max(worst, std::abs(act.downbeat[t] - ref[t].second));
    }
    EXPECT_LT(worst, kTorchTolerance);
}

TEST(BeatActivation, ShippedWeightsAreTheCommittedFile) {
    const auto bytes = shipped_bytes();
    const auto from_file = audio::BeatActivationModel::from_bytes(bytes.data(), bytes.size(), "f");
    const auto s = reference_input(120, from_file.bands());
    EXPECT_EQ(from_file.run(s).beat, audio::BeatActivationModel::shipped().run(s).beat);
}

TEST(BeatActivation, TruncatedOrAlteredWeightsAreRejectedNamingTheFile) {
    const auto bytes = shipped_bytes();
    for (std::size_t cut : {std::size_t{0}, std::size_t{7}, std::size_t{40}, bytes.size() - 1}) {
        try {
            audio::BeatActivationModel::from_bytes(bytes.data(), cut, "w.bin");
            ADD_FAILURE() << "accepted " << cut << " bytes";
        } catch (const audio::DecodeError& e) {
            EXPECT_EQ(std::string(e.what()).rfind("w.bin: ", 0), 0u) << e.what();
        }
    }
    auto longer = bytes;
    longer.push_back(0);
    EXPECT_THROW(audio::BeatActivationModel::from_bytes(longer.data(), longer.size(), "w.bin"),
                 audio::DecodeError);
    auto bad_magic = bytes;
    bad_magic[0] = 'X';
    EXPECT_THROW(audio::BeatActivationModel::from_bytes(bad_magic.data(), bad_magic.size(), "w"),
                 audio::DecodeError);
    EXPECT_THROW(audio::BeatActivationModel::from_file("/nonexistent/beat.bin"),
                 audio::DecodeError);
}

TEST(BeatActivation, WrongBandCountIsRefused) {
    const auto model = audio::BeatActivationModel::shipped();
    EXPECT_THROW(model.run(reference_input(50, model.bands() + 1)), std::invalid_argument);
}

TEST(DownbeatChoice, PicksThePhaseAndMeterTheActivationMarks) {
    std::vector<double> beats;
    std::vector<float> act(3000, 0.05f);
    for (int i = 0; i < 40; ++i) {
        beats.push_back(50.0 + 50.0 * i);
        if (i % 3 == 2) act[static_cast<std::size_t>(50 + 50 * i)] = 0.9f;
    }
    const auto c = audio::choose_downbeats(beats, act, std::nullopt);
    EXPECT_EQ(c.meter, 3);
    EXPECT_EQ(c.first_downbeat, 2u);
    const auto c4 = audio::choose_downbeats(beats, act, 4);
    EXPECT_EQ(c4.meter, 4);
}

TEST(DownbeatChoice, FourFourWinsAnEvenBar) {
    std::vector<double> beats;
    std::vector<float> act(3000, 0.05f);
    for (int i = 0; i < 40; ++i) {
        beats.push_back(50.0 + 50.0 * i);
        if (i % 4 == 1) act[static_cast<std::size_t>(51 + 50 * i)] = 0.8f;  // 10 ms late
    }
    const auto c = audio::choose_downbeats(beats, act, std::nullopt);
    EXPECT_EQ(c.meter, 4);
    EXPECT_EQ(c.first_downbeat, 1u);
}

TEST(NetTracker, BadBeatModelFileFailsBeforeDecodingAndNamesIt) {
    TempDir d;
    write_file(d / "bad.bin", "not a model");
    audio::AnalysisOptions o;
    o.tracker = audio::Tracker::Net;
    o.beat_model = (d / "bad.bin").string();
    const std::vector<float> x(16000, 0.1f);
    try {
        audio::analyze_samples(x.data(), x.size(), 16000, o, "song.wav");
        FAIL() << "accepted a corrupt model";
    } catch (const audio::DecodeError& e) {
        EXPECT_NE(std::string(e.what()).find("bad.bin"), std::string::npos) << e.what();
    }
}

// The shipped model end to end on a drum track with exact truth (the model never saw these
// signals: they are rendered by the tests, not by the training corpus generator).
TEST(NetTracker, SteadyDrumTrackGivesItsTempoAndBeats) {
    DrumSpec s;
    s.beats = steady_beats(120, 0.5, 19.5);
    audio::AnalysisOptions o;
    o.tracker = audio::Tracker::Net;
    const auto x = render_drums(s);
    const auto a = audio::analyze_samples(x.data(), x.size(), s.rate, o, "drums.wav");
    ASSERT_TRUE(a.grid.tempo);
    EXPECT_NEAR(a.grid.tempo->bpm, 120, 120 * 0.04);
    EXPECT_GE(hit_rate(s.beats, a.grid.beats, 0.07), 0.9);
    EXPECT_NO_THROW(a.grid.validate());
}

TEST(NetTracker, SilenceHasNoBeat) {
    const std::vector<float> x(16000 * 10, 0.0f);
    audio::AnalysisOptions o;
    o.tracker = audio::Tracker::Net;
    const auto a = audio::analyze_samples(x.data(), x.size(), 16000, o, "silence.wav");
    EXPECT_TRUE(a.grid.beats.empty());
    EXPECT_FALSE(a.grid.tempo);
    ASSERT_FALSE(a.warnings.empty());
}

TEST(NetTracker, WhiteNoiseAndAHeldChordHaveNoBeat) {
    const int rate = 22050;
    std::mt19937 rng(3);
    std::normal_distribution<float> n(0, 0.2f);
    std::vector<float> noise(static_cast<std::size_t>(15 * rate)), chord(noise.size());
    for (auto& v : noise) v = n(rng);
    for (std::size_t i = 0; i < chord.size(); ++i) {
        const double t = static_cast<double>(i) / rate;
        chord[i] = static_cast<float>(0.2 * (std::sin(2 * std::numbers::pi * 261.63 * t) +
                                             std::sin(2 * std::numbers::pi * 329.63 * t) +
                                             std::sin(2 * std::numbers::pi * 392.0 * t)));
    }
    audio::AnalysisOptions o;
    o.tracker = audio::Tracker::Net;
    for (const auto* x : {&noise, &chord}) {
        const auto a = audio::analyze_samples(x->data(), x->size(), rate, o, "beatless.wav");
        EXPECT_FALSE(a.grid.tempo) << (x == &noise ? "noise" : "chord");
        EXPECT_TRUE(a.grid.beats.empty());
    }
}
