// SPDX-License-Identifier: GPL-3.0-or-later
// The per-sample kernels of the audio front end (frame ring, anti-alias low-pass, bass
// decimator, autocorrelation) against plain reference loops and against themselves fed in
// other block sizes: their fast forms must give the same values to the bit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "bass_chroma.h"
#include "decoder.h"
#include "frame_spectrum.h"
#include "onset_features.h"
#include "tempo.h"

using namespace choreoseg::audio;

namespace {
constexpr int kKernelRateHz = 16000;

std::vector<float> kernel_noise(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-0.5f, 0.5f);
    std::vector<float> x(n);
    for (auto& v : x) v = u(rng);
    return x;
}

// Bass note plus noise: something for every band and the bass chroma to see.
std::vector<float> kernel_music(double seconds) {
    auto x = kernel_noise(static_cast<std::size_t>(seconds * kKernelRateHz), 7);
    for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = 0.1f * x[i] +
               static_cast<float>(0.6 * std::sin(2 * std::numbers::pi * 110.0 *
                                                 static_cast<double>(i) / kKernelRateHz));
    return x;
}

// Pushes x in blocks of the given sizes, cycling through them.
template <class Push>
void push_in_blocks(const std::vector<float>& x, const std::vector<std::size_t>& sizes, Push push) {
    std::size_t at = 0;
    for (std::size_t k = 0; at < x.size(); ++k) {
        const std::size_t n = std::min(sizes[k % sizes.size()], x.size() - at);
        push(x.data() + at, n);
        at += n;
    }
}

// The textbook cascade: RBJ low-pass biquads at the Butterworth qualities, transposed
// direct form II in double, one sample through all stages at a time.
std::vector<float> reference_butterworth(std::vector<float> x, double cutoff_hz, double rate_hz,
                                         int order) {
    struct Stage {
        double b0, b1, b2, a1, a2, z1 = 0, z2 = 0;
    };
    std::vector<Stage> stages;
    const double w0 = 2 * std::numbers::pi * cutoff_hz / rate_hz;
    for (int k = 0; k < order / 2; ++k) {
        const double q = 1.0 / (2.0 * std::sin((2 * k + 1) * std::numbers::pi / (2.0 * order)));
        const double alpha = std::sin(w0) / (2 * q), a0 = 1 + alpha, c = std::cos(w0);
        stages.push_back(
            {(1 - c) / 2 / a0, (1 - c) / a0, (1 - c) / 2 / a0, -2 * c / a0, (1 - alpha) / a0});
    }
    for (auto& v : x) {
        double s = v;
        for (auto& st : stages) {
            const double out = st.b0 * s + st.z1;
            st.z1 = st.b1 * s - st.a1 * out + st.z2;
            st.z2 = st.b2 * s - st.a2 * out;
            s = out;
        }
        v = static_cast<float>(s);
    }
    return x;
}

std::vector<double> reference_autocorrelation(const std::vector<float>& x, std::size_t max_lag) {
    const std::size_t n = x.size();
    std::vector<double> acf(max_lag + 1, 0.0);
    if (n < 2) return acf;
    double mean = 0;
    for (float v : x) mean += v;
    mean /= static_cast<double>(n);
    std::vector<double> y(n);
    for (std::size_t i = 0; i < n; ++i) y[i] = x[i] - mean;
    for (std::size_t l = 0; l <= max_lag && l < n; ++l) {
        double s = 0;
        for (std::size_t i = 0; i + l < n; ++i) s += y[i] * y[i + l];
        acf[l] = s / static_cast<double>(n - l);
    }
    const double r0 = acf[0];
    for (auto& v : acf) v /= r0;
    return acf;
}
}  // namespace

TEST(FrameSpectrumRing, FramesCompleteEveryHopCentredOnTheirSample) {
    // Frame k is centred on sample k * hop: an impulse there sits at the window's peak
    // (Hann = 1 at the centre), so every bin of that frame has power 1, and no other frame's.
    constexpr int kFrame = 64, kHop = 10, kImpulseFrame = 5;
    FrameSpectrum spec(kFrame, kHop);
    std::vector<float> x(400, 0.0f);
    x[kImpulseFrame * kHop] = 1.0f;
    std::vector<std::size_t> completed_at;
    std::vector<float> bin3_power;
    for (std::size_t i = 0; i < x.size(); ++i)
        if (spec.push(x[i])) completed_at.push_back(i), bin3_power.push_back(spec.power(3));
    ASSERT_GT(completed_at.size(), static_cast<std::size_t>(kImpulseFrame));
    // Frame k needs the samples up to k * hop + frame / 2 - 1.
    for (std::size_t k = 0; k < completed_at.size(); ++k)
        EXPECT_EQ(completed_at[k], k * kHop + kFrame / 2 - 1) << "frame " << k;
    EXPECT_NEAR(bin3_power[kImpulseFrame], 1.0f, 1e-5f);
    EXPECT_LT(bin3_power[kImpulseFrame - 1], 0.95f);
    EXPECT_LT(bin3_power[kImpulseFrame + 1], 0.95f);
}

TEST(AntiAliasLowpass, EqualsTheTextbookCascadeInAnyBlockSize) {
    const auto x = kernel_noise(20000, 1);
    for (int order : {8, 4, 6}) {  // four stages (the default), two, three
        const auto want = reference_butterworth(x, 7200.0, 44100.0, order);
        for (const std::vector<std::size_t>& blocks :
             {std::vector<std::size_t>{x.size()}, {1}, {3, 8192, 2}, {4096}}) {
            ButterworthLowpass lp(7200.0, 44100.0, order);
            std::vector<float> got;
            push_in_blocks(x, blocks, [&](const float* s, std::size_t n) {
                std::vector<float> b(s, s + n);
                lp.process(b.data(), n);
                got.insert(got.end(), b.begin(), b.end());
            });
            ASSERT_EQ(got.size(), want.size());
            std::size_t differing = 0;
            for (std::size_t i = 0; i < got.size(); ++i) differing += got[i] != want[i];
            EXPECT_EQ(differing, 0u) << "order " << order << ", first block " << blocks[0];
        }
    }
}

TEST(AntiAliasLowpass, DigitalSilenceAfterSoundGivesTheTextbookValues) {
    // After a burst, the states decay through the subnormal doubles, which the filter flushes
    // to zero for speed: the float output must not change (value for value).
    auto x = kernel_noise(4000, 2);
    x.resize(4000 + 3 * 44100, 0.0f);
    const auto want = reference_butterworth(x, 7200.0, 44100.0, 8);
    ButterworthLowpass lp(7200.0, 44100.0, 8);
    auto got = x;
    lp.process(got.data(), got.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < got.size(); ++i) differing += !(got[i] == want[i]);
    EXPECT_EQ(differing, 0u);
    EXPECT_EQ(got.back(), 0.0f) << "silence ends as silence";
}

TEST(Autocorrelation, EqualsThePlainSumToTheBitForEveryLag) {
    for (std::size_t n : {2u, 7u, 9u, 17u, 300u, 1001u}) {
        const auto x = kernel_noise(n, static_cast<unsigned>(n));
        for (std::size_t max_lag : {0u, 1u, 7u, 8u, 15u, 250u, 2000u}) {
            const auto got = autocorrelation(x.data(), x.size(), max_lag);
            const auto want = reference_autocorrelation(x, max_lag);
            ASSERT_EQ(got.size(), want.size());
            for (std::size_t l = 0; l < got.size(); ++l)
                ASSERT_EQ(got[l], want[l]) << "n " << n << ", lag " << l << " of " << max_lag;
        }
    }
}

TEST(BassChromaDecimator, SameChromaInAnyBlockSizeAndTheNotesPitchClassWins) {
    const auto x = kernel_music(4.0);
    BassChroma whole;
    {
        BassChromaAnalyzer a(kKernelRateHz);
        a.push(x.data(), x.size());
        whole = a.finish();
    }
    ASSERT_GT(whole.frames(), 60u);
    for (const std::vector<std::size_t>& blocks :
         {std::vector<std::size_t>{1}, {15, 16, 17}, {2970}, {100, 1}}) {
        BassChromaAnalyzer a(kKernelRateHz);
        push_in_blocks(x, blocks, [&](const float* s, std::size_t n) { a.push(s, n); });
        const auto got = a.finish();
        EXPECT_EQ(got.chroma, whole.chroma) << "first block " << blocks[0];
    }
    // 110 Hz is A2: pitch class 0 (counted from A) holds the most energy mid-song.
    const std::size_t mid = whole.frames() / 2;
    const float* c = &whole.chroma[mid * 12];
    EXPECT_EQ(std::max_element(c, c + 12) - c, 0);
}

TEST(OnsetFrameFeatures, SameFeaturesInAnyBlockSize) {
    const auto x = kernel_music(3.0);
    OnsetAnalyzer whole;
    whole.push(x.data(), x.size());
    const auto want = whole.finish();
    ASSERT_GT(want.frames(), 250u);
    for (const std::vector<std::size_t>& blocks :
         {std::vector<std::size_t>{1}, {159, 161}, {8192}}) {
        OnsetAnalyzer a;
        push_in_blocks(x, blocks, [&](const float* s, std::size_t n) { a.push(s, n); });
        const auto got = a.finish();
        EXPECT_EQ(got.band_flux, want.band_flux);
        EXPECT_EQ(got.low_energy, want.low_energy);
        EXPECT_EQ(got.frame_energy, want.frame_energy);
        EXPECT_EQ(got.chroma, want.chroma);
        EXPECT_EQ(got.bass.chroma, want.bass.chroma);
    }
}
