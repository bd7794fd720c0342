// SPDX-License-Identifier: GPL-3.0-or-later
// The no-beat gate on generated sounds: a held chord and stationary noise have no beat;
// music whose notes start softly (no drums, slow attacks, legato) has one.
#include "onset_gate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "audio/test_signals.h"
#include "choreoseg/audio/analyze.h"
#include "onset_features.h"

using namespace choreoseg;
using namespace choreoseg::test;

namespace {
constexpr int kGateTestRate = 16000;  // the analysis rate: the features see these samples as they are

audio::OnsetFeatures features_of(const std::vector<float>& x) {
    audio::OnsetAnalyzer a;
    a.push(x.data(), x.size());
    return a.finish();
}

// Legato notes of a soft, string-like tone (five harmonics): each note swells in over
// attack_s and holds until the next begins, one note per beat, the pitch walking a scale.
std::vector<float> soft_melody(double bpm, double duration_s, double attack_s, float gain) {
    std::vector<float> x(static_cast<std::size_t>(duration_s * kGateTestRate), 0.0f);
    static const double kScale[] = {220.0, 246.94, 277.18, 293.66, 329.63, 293.66, 277.18, 246.94};
    const double beat = 60.0 / bpm;
    int k = 0;
    for (double t0 = 0.5; t0 < duration_s; t0 += beat, ++k) {
        const double f = kScale[k % 8];
        const auto a = static_cast<std::size_t>(t0 * kGateTestRate);
        const auto b = std::min(x.size(), static_cast<std::size_t>((t0 + beat) * kGateTestRate));
        for (std::size_t i = a; i < b; ++i) {
            const double s = static_cast<double>(i - a) / kGateTestRate;
            const double env = s < attack_s ? 0.5 - 0.5 * std::cos(std::numbers::pi * s / attack_s)
                                            : 1.0;
            double v = 0;
            for (int h = 1; h <= 5; ++h)
                v += std::sin(2 * std::numbers::pi * f * h * s) / (h * h);
            x[i] += gain * static_cast<float>(env * v);
        }
    }
    return x;
}

std::vector<float> pink_noise(double duration_s, float gain) {
    std::vector<float> x(static_cast<std::size_t>(duration_s * kGateTestRate));
    std::mt19937 rng(21);
    std::normal_distribution<float> n(0, 1);
    float b0 = 0, b1 = 0, b2 = 0;  // Paul Kellet's economy pink filter
    for (auto& v : x) {
        const float w = n(rng);
        b0 = 0.99765f * b0 + w * 0.0990460f;
        b1 = 0.96300f * b1 + w * 0.2965164f;
        b2 = 0.57000f * b2 + w * 1.0526913f;
        v = gain * (b0 + b1 + b2 + w * 0.1848f);
    }
    return x;
}

// A major triad swelling in and out over 2 s, as the generated corpus's beatless chord.
std::vector<float> swelling_chord(double duration_s) {
    std::vector<float> x(static_cast<std::size_t>(duration_s * kGateTestRate));
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double t = static_cast<double>(i) / kGateTestRate;
        const double env = 0.6 + 0.4 * std::sin(2 * std::numbers::pi * t / 2.0);
        x[i] = static_cast<float>(
            0.15 * env *
            (std::sin(2 * std::numbers::pi * 130.81 * t) + std::sin(2 * std::numbers::pi * 164.81 * t) +
             std::sin(2 * std::numbers::pi * 196.0 * t) + std::sin(2 * std::numbers::pi * 261.63 * t)));
    }
    return x;
}

const audio::TrackerTunables kDefaults;
}  // namespace

TEST(OnsetGate, HeldChordHasTooLittleOnsetFlux) {
    const auto s = audio::onset_gate_stats(features_of(swelling_chord(15)));
    EXPECT_LT(s.onset_flux, kDefaults.min_onset_flux);
}

TEST(OnsetGate, PinkNoiseChangesTooEvenly) {
    for (float gain : {0.02f, 0.3f}) {  // loudness must not matter
        const auto s = audio::onset_gate_stats(features_of(pink_noise(15, gain)));
        EXPECT_GT(s.onset_flux, kDefaults.min_onset_flux) << gain << ": noise has flux";
        EXPECT_LT(s.flux_peakiness, kDefaults.min_flux_peakiness) << gain;
    }
}

TEST(OnsetGate, SoftLegatoMelodyPassesBothTests) {
    // -30 dBFS, 80 ms attacks: the kind of clip the old periodicity gate called beatless.
    const auto s = audio::onset_gate_stats(features_of(soft_melody(84, 20, 0.08, 0.03f)));
    EXPECT_GT(s.onset_flux, kDefaults.min_onset_flux);
    EXPECT_GT(s.flux_peakiness, kDefaults.min_flux_peakiness);
}

TEST(OnsetGate, SparseDrumsInSilenceAreNotNoise) {
    // Between hits the flux is ~0, so the median is ~0: the peakiness must read as onsets.
    DrumSpec d;
    d.rate = kGateTestRate;
    d.chord_per_bar = false;
    d.beats = steady_beats(100, 0.5, 14.5);
    d.duration_s = 15;
    const auto s = audio::onset_gate_stats(features_of(render_drums(d)));
    EXPECT_GT(s.onset_flux, kDefaults.min_onset_flux);
    EXPECT_GT(s.flux_peakiness, 10.0);
}

TEST(OnsetGate, SoftLegatoMelodyGetsBeatsAtItsTempo) {
    const auto x = soft_melody(84, 20, 0.08, 0.03f);
    const auto a = audio::analyze_samples(x.data(), x.size(), kGateTestRate, {}, "soft.wav");
    ASSERT_TRUE(a.grid.tempo) << (a.warnings.empty() ? "" : a.warnings.front());
    const double r = a.grid.tempo->bpm / 84;
    EXPECT_TRUE(std::abs(r - 1) < 0.04 || std::abs(r - 2) < 0.08) << a.grid.tempo->bpm;
    std::vector<double> truth;
    for (double t = 0.5; t < 19.5; t += 60.0 / 84) truth.push_back(t);
    EXPECT_GE(hit_rate(truth, a.grid.beats, 0.07), 0.9);
}

TEST(OnsetGate, EvidenceIsReported) {
    const auto x = swelling_chord(15);
    const auto a = audio::analyze_samples(x.data(), x.size(), kGateTestRate, {}, "chord.wav");
    EXPECT_FALSE(a.grid.tempo);
    ASSERT_TRUE(a.evidence);
    EXPECT_LT(a.evidence->onset_flux, kDefaults.min_onset_flux);
    ASSERT_FALSE(a.warnings.empty());
    EXPECT_NE(a.warnings.front().find("held sound"), std::string::npos) << a.warnings.front();
}
