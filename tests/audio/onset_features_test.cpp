// SPDX-License-Identifier: GPL-3.0-or-later
// The frame features alone (spectral flux per band, kick-band energy, frame energy, chroma),
// computed from generated signals at the analysis rate.
#include "onset_features.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "audio/test_signals.h"

using namespace choreoseg;
using namespace choreoseg::audio;

namespace {
constexpr int kOnsetTestRate = 16000;  // the analysis rate: no resampling in front
constexpr double kOnsetTestFps = 100.0;
// A frame spans 64 ms, so an onset shows in the flux of the frames whose window reaches it.
constexpr int kOnsetWindowFrames = 4;

OnsetFeatures features_of_signal(const std::vector<float>& x) {
    OnsetAnalyzer a;
    a.push(x.data(), x.size());
    return a.finish();
}

// A plucked note (fundamental and two harmonics, decaying) starting at each time.
std::vector<float> plucked_notes(const std::vector<double>& onsets_s, double f0_hz,
                                 double duration_s) {
    std::vector<float> x(static_cast<std::size_t>(duration_s * kOnsetTestRate), 0.0f);
    for (double t0 : onsets_s)
        for (auto k = static_cast<std::size_t>(t0 * kOnsetTestRate);
             k < x.size() && k < static_cast<std::size_t>((t0 + 0.6) * kOnsetTestRate); ++k) {
            const double s = static_cast<double>(k) / kOnsetTestRate - t0;
            const double w = 2 * std::numbers::pi * f0_hz * s;
            x[k] += static_cast<float>(0.3 * std::exp(-4 * s) *
                                       (std::sin(w) + 0.5 * std::sin(2 * w) + 0.25 * std::sin(3 * w)));
        }
    return x;
}

std::vector<float> steady_tone(double f_hz, double duration_s) {
    std::vector<float> x(static_cast<std::size_t>(duration_s * kOnsetTestRate));
    for (std::size_t k = 0; k < x.size(); ++k)
        x[k] = static_cast<float>(
            0.3 * std::sin(2 * std::numbers::pi * f_hz * static_cast<double>(k) / kOnsetTestRate));
    return x;
}

std::vector<float> summed_flux(const OnsetFeatures& f) {
    std::vector<float> s(f.frames(), 0.0f);
    for (std::size_t k = 0; k < f.frames(); ++k)
        for (int b = 0; b < kBands; ++b) s[k] += f.band_flux[k * kBands + static_cast<std::size_t>(b)];
    return s;
}

// Largest value of x within +-r frames of time t.
float peak_near(const std::vector<float>& x, double t_s, int r) {
    const long c = std::lround(t_s * kOnsetTestFps);
    float m = 0;
    for (long k = c - r; k <= c + r; ++k)
        if (k >= 0 && k < static_cast<long>(x.size())) m = std::max(m, x[static_cast<std::size_t>(k)]);
    return m;
}

std::size_t argmax_near(const std::vector<float>& x, double t_s, int r) {
    const long c = std::lround(t_s * kOnsetTestFps);
    std::size_t best = static_cast<std::size_t>(std::max(0L, c - r));
    for (long k = c - r; k <= c + r; ++k)
        if (k >= 0 && k < static_cast<long>(x.size()) &&
            x[static_cast<std::size_t>(k)] > x[best])
            best = static_cast<std::size_t>(k);
    return best;
}
}  // namespace

TEST(OnsetFeatures, OneFrameEvery10msCentredOnItsHop) {
    const auto f = features_of_signal(std::vector<float>(2 * kOnsetTestRate, 0.0f));
    EXPECT_DOUBLE_EQ(f.frame_rate_hz, kOnsetTestFps);
    // Frames centred on samples 0, 160, ..., 32000: the last real sample is inside one.
    EXPECT_EQ(f.frames(), 201u);
    EXPECT_EQ(f.band_flux.size(), f.frames() * kBands);
    EXPECT_EQ(f.chroma.size(), f.frames() * 12);
    EXPECT_EQ(f.frame_energy.size(), f.frames());
}

TEST(OnsetFeatures, FluxPeaksAtNoteOnsetsAndStaysLowWhileTheyRing) {
    const std::vector<double> onsets = {0.5, 1.3, 2.0, 2.9, 3.6};
    const auto flux = summed_flux(features_of_signal(plucked_notes(onsets, 330.0, 4.5)));
    for (double t : onsets) {
        const auto at = argmax_near(flux, t, 2 * kOnsetWindowFrames);
        EXPECT_NEAR(static_cast<double>(at) / kOnsetTestFps, t,
                    kOnsetWindowFrames / kOnsetTestFps)
            << "onset at " << t << " s";
        // 200 ms into the note it still rings, but nothing new starts.
        EXPECT_GT(peak_near(flux, t, kOnsetWindowFrames), 10 * peak_near(flux, t + 0.2, 2))
            << "onset at " << t << " s";
    }
}

TEST(OnsetFeatures, KicksFillTheLowBandAndHatsTheTopBand) {
    std::vector<float> x(3 * kOnsetTestRate, 0.0f);
    std::mt19937 rng(3);
    test::add_kick(x, kOnsetTestRate, 1.0, 0.6f);
    test::add_hat(x, kOnsetTestRate, 2.0, 0.5f, rng);
    const auto f = features_of_signal(x);
    EXPECT_GT(peak_near(f.low_energy, 1.0, kOnsetWindowFrames),
              100 * peak_near(f.low_energy, 2.0, kOnsetWindowFrames));
    std::vector<float> top(f.frames());
    for (std::size_t k = 0; k < f.frames(); ++k)
        top[k] = f.band_flux[k * kBands + kBands - 1];
    EXPECT_GT(peak_near(top, 2.0, kOnsetWindowFrames),
              10 * peak_near(top, 1.0, kOnsetWindowFrames));
}

TEST(OnsetFeatures, ChromaOfASteadyToneIsItsPitchClass) {
    // Pitch classes count from A (440 Hz) in semitones.
    const struct {
        double hz;
        std::size_t pitch_class;
    } tones[] = {{440.0, 0}, {523.25, 3}, {392.0, 10}};
    for (const auto& tone : tones) {
        const auto f = features_of_signal(steady_tone(tone.hz, 1.0));
        const std::size_t k = f.frames() / 2;
        const auto* c = &f.chroma[k * 12];
        EXPECT_EQ(static_cast<std::size_t>(std::max_element(c, c + 12) - c), tone.pitch_class)
            << tone.hz << " Hz";
    }
}

TEST(OnsetFeatures, SilenceHasNoEnergyAndNoFlux) {
    const auto f = features_of_signal(std::vector<float>(kOnsetTestRate, 0.0f));
    EXPECT_EQ(*std::max_element(f.frame_energy.begin(), f.frame_energy.end()), 0.0f);
    EXPECT_EQ(*std::max_element(f.band_flux.begin(), f.band_flux.end()), 0.0f);
}
