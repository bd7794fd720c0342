// SPDX-License-Identifier: GPL-3.0-or-later
// The peak envelope comes out of the one decode that hears the song: per step of whole
// samples at the file's own rate, over every channel before the mix to mono.
#include <gtest/gtest.h>

#include <sndfile.h>

#include <algorithm>
#include <vector>

#include "choreoseg/audio/analyze.h"
#include "support/test_support.h"

using namespace choreoseg;

namespace {

constexpr int kStereoRateHz = 44100;

// Two channels of 32-bit float (exact values), interleaved.
void write_stereo_float(const std::string& path, const std::vector<float>& left, const std::vector<float>& right) {
    SF_INFO info{};
    info.samplerate = kStereoRateHz;
    info.channels = 2;
    info.format = SF_FORMAT_WAV | SF_FORMAT_FLOAT;
    SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
    ASSERT_NE(f, nullptr) << sf_strerror(nullptr);
    std::vector<float> inter(2 * left.size());
    for (std::size_t i = 0; i < left.size(); ++i) inter[2 * i] = left[i], inter[2 * i + 1] = right[i];
    EXPECT_EQ(sf_writef_float(f, inter.data(), static_cast<sf_count_t>(left.size())),
              static_cast<sf_count_t>(left.size()));
    sf_close(f);
}

audio::AnalysisOptions with_envelope() {
    audio::AnalysisOptions o;
    o.envelope_step_s = 0.01;
    return o;
}

}  // namespace

TEST(PeakEnvelope, IsTheLargestSampleOfEitherChannelPerStepAtTheFilesRate) {
    // 1 s and 100 frames: more than a decode block (8192), and a last step of 100 frames.
    const std::size_t frames = kStereoRateHz + 100;
    std::vector<float> left(frames, 0.0f), right(frames, 0.0f);
    left[1000] = -0.5f;    // step 2 (441 frames a step): a negative peak counts by its size
    right[30000] = 0.75f;  // step 68: on the right only, so a mono mix would halve it
    left[44150] = 0.25f;   // the partial last step, 100
    test::TempDir dir;
    const auto path = (dir / "stereo.wav").string();
    write_stereo_float(path, left, right);

    const auto a = audio::analyze_file(path, with_envelope());
    EXPECT_DOUBLE_EQ(a.envelope.step_s, 441.0 / kStereoRateHz);
    ASSERT_EQ(a.envelope.peaks.size(), 101u);
    EXPECT_FLOAT_EQ(a.envelope.peaks[2], 0.5f);
    EXPECT_FLOAT_EQ(a.envelope.peaks[68], 0.75f);
    EXPECT_FLOAT_EQ(a.envelope.peaks[100], 0.25f);
    const auto nonzero = std::count_if(a.envelope.peaks.begin(), a.envelope.peaks.end(), [](float v) { return v != 0.0f; });
    EXPECT_EQ(nonzero, 3);
}

TEST(PeakEnvelope, StepsAreWholeSamplesOfTheFileRate) {
    // 22.05 kHz: 10 ms is 220.5 samples, so a step is 221 of them (10.02 ms).
    std::vector<float> x(22050, 0.0f);
    x[221 * 7 + 3] = 0.4f;
    const auto a = audio::analyze_samples(x.data(), x.size(), 22050, with_envelope());
    EXPECT_DOUBLE_EQ(a.envelope.step_s, 221.0 / 22050.0);
    ASSERT_EQ(a.envelope.peaks.size(), 100u);  // 99 whole steps and a partial one
    EXPECT_FLOAT_EQ(a.envelope.peaks[7], 0.4f);
}

TEST(PeakEnvelope, IsMeasuredOnlyWhenAskedFor) {
    std::vector<float> x(22050, 0.1f);
    EXPECT_TRUE(audio::analyze_samples(x.data(), x.size(), 22050).envelope.peaks.empty());
    audio::AnalysisOptions bad;
    bad.envelope_step_s = -1.0;
    EXPECT_THROW(audio::analyze_samples(x.data(), x.size(), 22050, bad), std::invalid_argument);
}
