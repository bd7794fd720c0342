// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/fusion/offset_estimation.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace choreoseg;

namespace {
// A tempo that drifts (an accelerando), so only one offset puts every event on a beat.
std::vector<double> drifting_beats(std::size_t n) {
    std::vector<double> b{0.0};
    for (std::size_t i = 1; i < n; ++i)
        b.push_back(b.back() + 0.6 - 0.002 * static_cast<double>(i));
    return b;
}
}  // namespace

TEST(OffsetEstimation, RecoversTheOffsetOfEventsOnBeats) {
    const auto beats = drifting_beats(150);
    const double true_offset = 7.3;
    std::vector<double> events;
    for (std::size_t i = 20; i < 120; i += 2) {  // every other beat, with a frame of jitter
        const double jitter = (i % 3 == 0 ? 0.01 : -0.01);
        events.push_back(beats[i] - true_offset + jitter);
    }
    fusion::OffsetSearch s;
    s.range_s = 30.0;
    const auto e = fusion::estimate_offset(beats, events, s);
    EXPECT_NEAR(e.offset_s, true_offset, 0.02);
    EXPECT_GT(e.confidence, 0.8);
    EXPECT_LT(e.runner_up_score, e.score);
    // The drift leaves only this offset with every event on a beat: a clear margin.
    EXPECT_GT(e.whole_beat_margin, 0.3);
    EXPECT_NEAR(e.whole_beat_margin, (e.score - e.runner_up_score) / e.score, 1e-12);
}

TEST(OffsetEstimation, RandomPhaseGivesLowConfidence) {
    const auto beats = drifting_beats(150);
    std::vector<double> events;
    // An irrational stride: no offset lines these up with the beats.
    for (int k = 0; k < 100; ++k) events.push_back(5.0 + k * 0.6180339887 * 0.731);
    const auto e = fusion::estimate_offset(beats, events, {});
    EXPECT_LT(e.confidence, 0.35);
}

TEST(OffsetEstimation, ConstantTempoIsAmbiguousByWholeBeatsAndSaysSo) {
    std::vector<double> beats;
    for (int i = 0; i < 200; ++i) beats.push_back(0.5 * i);
    std::vector<double> events;
    for (int i = 10; i < 100; ++i)
        events.push_back(0.5 * i - 2.1);  // true offset 2.1 s (+ k beats)
    fusion::OffsetSearch s;
    s.center_s = 2.0;
    s.range_s = 5.0;
    const auto e = fusion::estimate_offset(beats, events, s);
    EXPECT_NEAR(e.offset_s, 2.1, 0.01);  // the whole-beat shift nearest the centre
    EXPECT_NEAR(e.runner_up_score, e.score, 1e-6);
    EXPECT_LT(e.whole_beat_margin, 1e-6);  // ... and the margin says the whole beat is a guess
}

TEST(OffsetEstimation, RejectsUnusableInput) {
    EXPECT_THROW(fusion::estimate_offset({1.0}, {1.0}), std::invalid_argument);
    EXPECT_THROW(fusion::estimate_offset({1.0, 2.0}, {}), std::invalid_argument);
}

TEST(OffsetEstimation, ActivityEnvelopesPickTheWholeBeatShift) {
    // Constant tempo: phase alone ties every whole-beat shift. The music is quiet for its first
    // 10 s and the dancer stands still for her first 4 s: only offset 6 s lines the starts up.
    std::vector<double> beats;
    for (int i = 0; i < 120; ++i) beats.push_back(0.5 * i);
    std::vector<double> events;
    for (double t = 4.0; t < 30.0; t += 0.5) events.push_back(t);  // mocap time
    fusion::ActivityEnvelope audio{{}, 100.0, 0.0}, motion{{}, 50.0, 0.0};
    for (int k = 0; k < 6000; ++k)
        audio.values.push_back(k < 1000 ? 0.1 : 1.0 + 0.3 * std::sin(k * 0.37));
    for (int k = 0; k < 1500; ++k)
        motion.values.push_back(k < 200 ? 0.0 : 2.0 + 0.5 * std::cos(k * 0.21));
    fusion::OffsetSearch s;
    s.range_s = 10.0;
    const auto plain = fusion::estimate_offset(beats, events, s);
    EXPECT_NEAR(plain.runner_up_score, plain.score, 1e-6);  // ambiguous without envelopes
    const auto e = fusion::estimate_offset(beats, events, s, &audio, &motion);
    EXPECT_NEAR(e.offset_s, 6.0, 0.01);
    EXPECT_LT(e.runner_up_score, e.score);
    EXPECT_GT(fusion::envelope_correlation(audio, motion, 6.0),
              fusion::envelope_correlation(audio, motion, 3.0));
}

TEST(OffsetEstimation, OffsetBetweenScanStepsIsNotRoundedToAStep) {
    // True offsets at a quarter and at half of the 5 ms step: rounded to the scan they would be
    // 1.25 and 2.5 ms off.
    const auto beats = drifting_beats(150);
    for (const double true_offset : {7.30125, 7.3025}) {
        std::vector<double> events;
        for (std::size_t i = 20; i < 120; ++i) events.push_back(beats[i] - true_offset);
        fusion::OffsetSearch s;
        s.center_s = 7.0;
        s.range_s = 1.0;
        ASSERT_NEAR(s.step_s, 0.005, 1e-12);
        const auto e = fusion::estimate_offset(beats, events, s);
        EXPECT_NEAR(e.offset_s, true_offset, 0.0003) << true_offset;
    }
}
