// SPDX-License-Identifier: GPL-3.0-or-later
// The dynamic-programming beat tracker alone: a novelty curve, a target period per frame and
// the frame features in, beat frames out. Its inputs are built by hand (clicks as bumps in
// the novelty) or computed from rendered drums; the tempo stage is not involved.
#include "beat_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "audio/test_signals.h"
#include "novelty.h"
#include "audio/flat_onset_features.h"
#include "onset_features.h"

using namespace choreoseg;
using namespace choreoseg::audio;
using namespace choreoseg::test;

namespace {
// The onset features' frame rate (10 ms hop at 16 kHz), the unit of the tracker's frames.
constexpr double kTrackerFps = 100.0;
// A beat within this of its click counts as on it: one frame and a half of rounding.
constexpr double kTrackerTolS = 0.015;

// Clicks at a_bpm until change_s, then at b_bpm until end_s.
std::vector<double> clicks_with_tempo_change(double first_s, double change_s, double end_s,
                                             double a_bpm, double b_bpm) {
    std::vector<double> t;
    for (double x = first_s; x < end_s; x += 60.0 / (x < change_s ? a_bpm : b_bpm)) t.push_back(x);
    return t;
}

// Novelty with a Gaussian bump (sd 1 frame, peak `height`) at each time.
std::vector<float> click_novelty(const std::vector<double>& times_s, std::size_t frames,
                                 float height = 1.0f) {
    std::vector<float> x(frames, 0.0f);
    for (double t : times_s) {
        const long c = std::lround(t * kTrackerFps);
        for (long k = c - 4; k <= c + 4; ++k)
            if (k >= 0 && k < static_cast<long>(frames)) {
                const double z = static_cast<double>(k) - t * kTrackerFps;
                x[static_cast<std::size_t>(k)] += height * static_cast<float>(std::exp(-0.5 * z * z));
            }
    }
    return x;
}

// The true beat period (frames) at every frame: the interval of the clicks around it.
std::vector<double> true_period_frames(const std::vector<double>& clicks_s, std::size_t frames) {
    std::vector<double> p(frames);
    std::size_t i = 0;
    for (std::size_t k = 0; k < frames; ++k) {
        const double t = static_cast<double>(k) / kTrackerFps;
        while (i + 2 < clicks_s.size() && clicks_s[i + 1] <= t) ++i;
        p[k] = (clicks_s[i + 1] - clicks_s[i]) * kTrackerFps;
    }
    return p;
}

// Flat features whose frames are silent (frame energy 0) outside first..last.
audio::OnsetFeatures audible_between(std::size_t frames, std::size_t first, std::size_t last) {
    auto f = flat_onset_features(frames, kTrackerFps);
    for (std::size_t k = 0; k < frames; ++k)
        if (k < first || k > last) f.frame_energy[k] = 0.0f;
    return f;
}

std::vector<double> frames_to_s(const std::vector<double>& frames) {
    std::vector<double> s;
    for (double f : frames) s.push_back(f / kTrackerFps);
    return s;
}
}  // namespace

TEST(BeatTracker, FollowsAClickTrainThroughATempoChange) {
    const auto clicks = clicks_with_tempo_change(0.5, 10.0, 20.0, 120.0, 150.0);
    const std::size_t frames = 2100;
    const auto beats = frames_to_s(track_beats(click_novelty(clicks, frames),
                                               true_period_frames(clicks, frames),
                                               flat_onset_features(frames, kTrackerFps)));
    ASSERT_EQ(beats.size(), clicks.size());
    for (std::size_t i = 0; i < clicks.size(); ++i)
        EXPECT_NEAR(beats[i], clicks[i], kTrackerTolS) << "beat " << i;
}

TEST(BeatTracker, RenderedDrumsWithATempoChangeAreTrackedBeatForBeat) {
    DrumSpec spec;
    spec.rate = OnsetParams{}.sample_rate_hz;
    spec.duration_s = 16.0;
    spec.beats = clicks_with_tempo_change(0.5, 8.0, 15.5, 110.0, 140.0);
    const auto x = render_drums(spec);
    OnsetAnalyzer onsets;
    onsets.push(x.data(), x.size());
    const auto features = onsets.finish();
    const auto novelty = combine_novelty(features);
    const auto beats = frames_to_s(track_beats(
        novelty, true_period_frames(spec.beats, novelty.size()), features));
    EXPECT_GE(hit_rate(spec.beats, beats, 0.03), 0.95);
    // Every beat is a drum hit: none in between, none made up past either end.
    EXPECT_GE(hit_rate(beats, spec.beats, 0.03), 0.95);
    EXPECT_LE(beats.size(), spec.beats.size() + 1);
}

TEST(BeatTracker, NoBeatsRunOnIntoSilence) {
    // Clicks from 3 s to 12 s of a 15 s piece that is silent outside them: the chain could
    // run on at the tempo for free, but beats there have no onset of their own.
    const auto clicks = clicks_with_tempo_change(3.0, 100.0, 12.0, 120.0, 120.0);
    const std::size_t frames = 1500;
    const auto beats = frames_to_s(track_beats(click_novelty(clicks, frames), std::vector<double>(frames, 50.0),
                                               audible_between(frames, 290, 1210)));
    ASSERT_FALSE(beats.empty());
    EXPECT_NEAR(beats.front(), clicks.front(), kTrackerTolS);
    EXPECT_NEAR(beats.back(), clicks.back(), kTrackerTolS);
    EXPECT_EQ(beats.size(), clicks.size());
}

TEST(BeatTracker, ClicksFarBelowTheLoudPartAreNotBeats) {
    // Clicks over the whole 15 s, but from 3 s to 12 s only is there sound above the -50 dB
    // floor: the clicks outside are onsets of something inaudible, and get no beat.
    const auto clicks = clicks_with_tempo_change(0.5, 100.0, 14.6, 120.0, 120.0);
    const std::size_t frames = 1500;
    const auto beats = frames_to_s(track_beats(click_novelty(clicks, frames), std::vector<double>(frames, 50.0),
                                               audible_between(frames, 290, 1210)));
    ASSERT_FALSE(beats.empty());
    // A beat is audible when sound lies within half a period of it: 3.0 s and 12.0 s are.
    EXPECT_NEAR(beats.front(), 3.0, kTrackerTolS);
    EXPECT_NEAR(beats.back(), 12.0, kTrackerTolS);
    EXPECT_EQ(beats.size(), 19u);
}

TEST(BeatTracker, KicksOnTheBeatOutvoteLouderOffbeatOnsets) {
    // The novelty is strongest half a beat late (loud hats); the kick band says where the
    // beat is. Without the anti-phase check the tracker would sit on the hats.
    const auto kicks = clicks_with_tempo_change(1.0, 100.0, 11.0, 120.0, 120.0);
    const auto hats = shift_to_offbeats(kicks);
    const std::size_t frames = 1200;
    auto novelty = click_novelty(hats, frames, 3.0f);
    const auto kick_novelty = click_novelty(kicks, frames, 1.0f);
    for (std::size_t k = 0; k < frames; ++k) novelty[k] += kick_novelty[k];
    auto f = flat_onset_features(frames, kTrackerFps);
    for (double t : kicks) {  // kick-band energy steps up at each kick, then decays
        const auto c = static_cast<std::size_t>(std::lround(t * kTrackerFps));
        for (std::size_t k = c; k < std::min(frames, c + 10); ++k)
            f.low_energy[k] += static_cast<float>(std::exp(-0.3 * static_cast<double>(k - c)));
    }
    const auto beats =
        frames_to_s(track_beats(novelty, std::vector<double>(frames, 50.0), f));
    ASSERT_GE(beats.size(), kicks.size() - 2);
    EXPECT_GE(hit_rate(kicks, beats, kTrackerTolS), 0.9);
    EXPECT_EQ(hit_rate(hats, beats, kTrackerTolS), 0.0);
}

TEST(BeatTracker, EmptyNoveltyHasNoBeats) {
    EXPECT_TRUE(track_beats({}, {}, OnsetFeatures{}).empty());
}

TEST(BeatTracker, OffbeatsAreTheMidpointsOfConsecutiveBeats) {
    EXPECT_EQ(shift_to_offbeats({0.0, 10.0, 30.0}), (std::vector<double>{5.0, 20.0}));
    EXPECT_TRUE(shift_to_offbeats({7.0}).empty());
}
