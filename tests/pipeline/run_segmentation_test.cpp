// SPDX-License-Identifier: GPL-3.0-or-later
// run_segmentation called directly with typed requests on the generated sample: the grid it
// chose, the clocks, the boundaries against the sample's exact truth, warnings and errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "choreoseg/eval/boundary_metrics.h"
#include "choreoseg/pipeline/pipeline_error.h"
#include "choreoseg/pipeline/run_segmentation.h"
#include "gen/music_synth.h"
#include "generated_take.h"

namespace choreoseg::pipeline {
namespace {

using test::generated_take;

SegmentRequest request_with_song() {
    SegmentRequest r;
    r.mocap.path = generated_take().bvh;
    r.audio = generated_take().wav;
    r.offset_s = generated_take().options.offset_s;
    return r;
}

double f1_against_truth(const SegmentResult& r) {
    std::vector<double> predicted;
    for (const auto& b : r.segmentation.boundaries) predicted.push_back(b.audio_time_s);
    const auto& truth = generated_take().truth_audio_s;
    return fusion::score_boundaries(truth, predicted, fusion::beat_tolerances_s(r.music.grid, truth, 0.5)).f1;
}

bool has_time_near(const std::vector<double>& ts, double t, double tol_s) {
    return std::any_of(ts.begin(), ts.end(), [&](double x) { return std::abs(x - t) <= tol_s; });
}

// A generated song (22.05 kHz mono, 40 s) written into dir: the sample's dancer is played
// against music other than its own.
std::string write_song(gen::MusicSpec spec, const test::TempDir& dir, const std::string& name) {
    spec.duration_s = 40.0;
    spec.sample_rate = 22050;
    const auto song = gen::render_music(spec);
    const auto wav = dir.path() / (name + ".wav");
    test::write_wav_pcm16(wav, song.samples, spec.sample_rate);
    return wav.string();
}

TEST(RunSegmentation, HeardGridOnTheSampleFindsItsBoundaries) {
    const auto r = run_segmentation(request_with_song());
    EXPECT_EQ(r.music.source, GridSource::Audio);
    EXPECT_EQ(r.music.tracker, "choreoseg");
    ASSERT_TRUE(r.music.grid.tempo);
    EXPECT_NEAR(r.music.grid.tempo->bpm, generated_take().options.bpm, 1.0);
    ASSERT_TRUE(r.music.audio);
    EXPECT_GT(r.music.audio->duration_s, 30.0);
    EXPECT_FALSE(r.music.novelty.empty());
    ASSERT_TRUE(r.song);  // what the run heard, for drawing
    EXPECT_EQ(r.song->novelty, r.music.novelty);
    EXPECT_TRUE(r.song->envelope.peaks.empty()) << "not asked for";
    EXPECT_DOUBLE_EQ(r.offset_s, generated_take().options.offset_s);
    EXPECT_EQ(r.offset_source, OffsetSource::Given);
    EXPECT_EQ(r.method, fusion::Method::Okada);
    EXPECT_EQ(r.description.format, "bvh");
    EXPECT_EQ(r.description.frames, r.take.motion.frame_count());
    ASSERT_TRUE(r.sync);
    EXPECT_TRUE(r.sync->follows_audio) << r.sync->reason;
    EXPECT_TRUE(r.warnings.empty());
    // The sample's truth is exact; the default method finds nearly all of it.
    EXPECT_GT(f1_against_truth(r), 0.9);
    // Every boundary sits on the segmented grid's beats, audio clock = mocap clock + offset.
    for (const auto& b : r.segmentation.boundaries) {
        ASSERT_TRUE(b.beat);
        EXPECT_NEAR(b.audio_time_s, r.music.grid.beats[*b.beat], 1e-9);
        EXPECT_NEAR(b.audio_time_s - b.time_s, r.offset_s, 1e-9);
    }
}

TEST(RunSegmentation, HandGridStartsItsEightCountsAtTheFirstBeat) {
    SegmentRequest r;
    r.mocap.path = generated_take().bvh;
    r.bpm = generated_take().options.bpm;
    r.first_beat_s = generated_take().options.first_beat_s;
    r.offset_s = generated_take().options.offset_s;
    r.method = fusion::Method::Beats8;
    const auto out = run_segmentation(r);
    EXPECT_EQ(out.music.source, GridSource::Hand);
    EXPECT_EQ(out.music.tracker, "manual");
    EXPECT_FALSE(out.music.audio);
    EXPECT_FALSE(out.sync);  // nothing heard to compare the dancer with
    const auto& beats = out.music.grid.beats;
    ASSERT_GT(beats.size(), 60u);
    for (std::size_t i = 1; i < beats.size(); ++i) EXPECT_NEAR(beats[i] - beats[i - 1], 0.5, 1e-9);
    // The grid reaches back to audio time 0 by whole 8-counts, so the phase holds.
    EXPECT_LE(beats.front(), 0.0);
    EXPECT_TRUE(has_time_near(out.music.grid.eight_count_times(), r.first_beat_s, 1e-9));
    // beats8 cuts at every 8-count start inside the take: 4 s apart at 120 BPM.
    const auto& bs = out.segmentation.boundaries;
    ASSERT_GE(bs.size(), 8u);
    for (std::size_t i = 1; i < bs.size(); ++i) EXPECT_NEAR(bs[i].audio_time_s - bs[i - 1].audio_time_s, 4.0, 1e-6);
    EXPECT_TRUE(has_time_near({bs.front().audio_time_s}, r.first_beat_s, 4.0));
}

TEST(RunSegmentation, AutoOffsetOnTheHeardGridRecoversTheSampleOffset) {
    auto r = request_with_song();
    r.offset_s.reset();
    r.auto_offset = true;
    const auto out = run_segmentation(r);
    EXPECT_EQ(out.offset_source, OffsetSource::Default);
    ASSERT_TRUE(out.offset_decision);
    EXPECT_EQ(out.offset_decision->basis, OffsetDecision::Basis::Beats);
    ASSERT_TRUE(out.offset_decision->estimate);
    EXPECT_TRUE(out.offset_decision->accepted);
    EXPECT_NEAR(out.offset_s, generated_take().options.offset_s, 0.05);
}

TEST(RunSegmentation, AutoOffsetOnAHandGridPutsTheDancersEventsOnItsBeats) {
    SegmentRequest r;
    r.mocap.path = generated_take().bvh;
    r.bpm = generated_take().options.bpm;
    r.first_beat_s = generated_take().options.first_beat_s;
    r.auto_offset = true;
    r.offset_range_s = 2.0;
    const auto out = run_segmentation(r);
    ASSERT_TRUE(out.offset_decision);
    EXPECT_EQ(out.offset_decision->basis, OffsetDecision::Basis::Events);
    EXPECT_TRUE(out.offset_decision->accepted);
    // Events on beats fix the offset up to whole beats (0.5 s here): the phase is the truth's.
    const double period_s = 60.0 / generated_take().options.bpm;
    const double phase = std::remainder(out.offset_s - generated_take().options.offset_s, period_s);
    EXPECT_NEAR(phase, 0.0, 0.03);
}

TEST(RunSegmentation, WithoutSongOrTempoTheDancersOwnGridIsUsedAndSaidSo) {
    SegmentRequest r;
    r.mocap.path = generated_take().bvh;
    std::vector<std::string> seen;
    r.on_warning = [&seen](const std::string& w) { seen.push_back(w); };
    const auto out = run_segmentation(r);
    EXPECT_EQ(out.music.source, GridSource::Motion);
    ASSERT_TRUE(out.music.grid.tempo);
    EXPECT_NEAR(out.music.grid.tempo->bpm, generated_take().options.bpm, 2.4);
    ASSERT_EQ(out.warnings.size(), 1u);
    EXPECT_NE(out.warnings[0].find("segmenting on the beat seen in the motion"), std::string::npos);
    EXPECT_EQ(seen, out.warnings);  // the sink hears each warning as the result records it
    // offset 0: the dancer's grid is on the mocap clock unshifted.
    EXPECT_EQ(out.music.grid.beats, out.dancer.grid.beats);
}

TEST(RunSegmentation, MotionGridIsShiftedOntoTheAudioClockByTheOffset) {
    auto r = request_with_song();
    r.grid_from = GridChoice::Motion;
    const auto out = run_segmentation(r);
    EXPECT_EQ(out.music.source, GridSource::Motion);
    ASSERT_EQ(out.music.grid.beats.size(), out.dancer.grid.beats.size());
    for (std::size_t i = 0; i < out.music.grid.beats.size(); ++i)
        EXPECT_NEAR(out.music.grid.beats[i], out.dancer.grid.beats[i] + out.offset_s, 1e-12);
}

// A report segments on the dancer's grid and still draws the song: the run keeps what it
// heard, with the envelope measured by the same decode.
TEST(RunSegmentation, KeepsTheHeardSongAndItsEnvelopeWhenSegmentingOnTheMotionGrid) {
    auto r = request_with_song();
    r.grid_from = GridChoice::Motion;
    r.hearing.envelope_step_s = 0.01;
    const auto out = run_segmentation(r);
    EXPECT_EQ(out.music.source, GridSource::Motion);
    ASSERT_TRUE(out.song);
    EXPECT_FALSE(out.song->novelty.empty());
    EXPECT_GT(out.song->novelty_rate_hz, 0.0);
    const auto& env = out.song->envelope;
    const double rate = out.song->info.sample_rate;
    EXPECT_DOUBLE_EQ(env.step_s, std::round(rate * 0.01) / rate);
    EXPECT_NEAR(static_cast<double>(env.peaks.size()) * env.step_s, out.song->info.duration_s, env.step_s);
    EXPECT_GT(*std::max_element(env.peaks.begin(), env.peaks.end()), 0.1f) << "the drums are loud";
}

// The sample's dancer on a song whose bars start one beat before the dancer's "one" (a
// pickup the dance does not take): the heard bar lines are the music's, the dancer's count
// decides where the 8-counts start, and the units are found again.
TEST(RunSegmentation, CountsTheEightCountsFromTheDancersOneWhereTheDancerFollows) {
    const auto& take = generated_take();
    const double period_s = 60.0 / take.options.bpm;
    gen::MusicSpec spec;
    spec.tempo = gen::TempoCurve::constant(take.options.bpm);
    spec.first_beat_s = take.options.first_beat_s - period_s;
    spec.chord_pad = true;
    test::TempDir dir;
    auto r = request_with_song();
    r.audio = write_song(spec, dir, "early_bars");
    r.count_with_dancer = false;
    const auto as_heard = run_segmentation(r);
    const auto heard_ones = as_heard.music.grid.eight_count_times();
    ASSERT_TRUE(has_time_near(heard_ones, spec.first_beat_s + 8 * period_s, 0.05)) << "the music's phase is heard";
    ASSERT_FALSE(has_time_near(heard_ones, take.options.first_beat_s + 8 * period_s, 0.05));
    EXPECT_FALSE(as_heard.dancer_count);

    r.count_with_dancer = true;
    const auto counted = run_segmentation(r);
    ASSERT_TRUE(counted.sync && counted.sync->follows_audio) << (counted.sync ? counted.sync->reason : "no sync");
    ASSERT_TRUE(counted.dancer_count && counted.dancer_count->moved_beats);
    EXPECT_EQ(*counted.dancer_count->moved_beats, 1);
    EXPECT_FALSE(counted.dancer_count->heard_bpm) << "same tempo: not heard again";
    EXPECT_TRUE(has_time_near(counted.music.grid.eight_count_times(), take.options.first_beat_s + 8 * period_s, 0.05));
    EXPECT_EQ(counted.music.grid.beats, as_heard.music.grid.beats) << "only the count moves";
    ASSERT_EQ(counted.warnings.size(), 1u);
    EXPECT_NE(counted.warnings[0].find("count one is 1 beat after the heard one"), std::string::npos) << counted.warnings[0];
    EXPECT_GT(f1_against_truth(counted), 0.9);
    EXPECT_GT(f1_against_truth(counted), f1_against_truth(as_heard) + 0.2);

    // A count one given by hand wins over the dancer's.
    r.first_downbeat_s = spec.first_beat_s;
    const auto pinned = run_segmentation(r);
    ASSERT_TRUE(pinned.dancer_count);
    EXPECT_FALSE(pinned.dancer_count->moved_beats);
    EXPECT_TRUE(has_time_near(pinned.music.grid.eight_count_times(), spec.first_beat_s + 8 * period_s, 0.05));
}

// The sample's dancer (120 BPM) on a song at 60 BPM whose beats fall on every other one of
// the dancer's: the song is heard at 60, the dancer keeps double that, and the song is heard
// again at the dancer's tempo.
TEST(RunSegmentation, HearsTheSongAgainAtTheDancersTempoLevel) {
    const auto& take = generated_take();
    gen::MusicSpec spec;
    spec.tempo = gen::TempoCurve::constant(take.options.bpm / 2);
    spec.first_beat_s = take.options.first_beat_s;
    test::TempDir dir;
    auto r = request_with_song();
    r.audio = write_song(spec, dir, "half_time");
    r.count_with_dancer = false;
    const auto as_heard = run_segmentation(r);
    ASSERT_TRUE(as_heard.music.grid.tempo);
    ASSERT_NEAR(as_heard.music.grid.tempo->bpm, take.options.bpm / 2, 1.0) << "the song's own level is heard";

    r.count_with_dancer = true;
    const auto counted = run_segmentation(r);
    ASSERT_TRUE(counted.dancer_count && counted.dancer_count->heard_bpm);
    EXPECT_NEAR(*counted.dancer_count->heard_bpm, take.options.bpm / 2, 1.0);
    ASSERT_TRUE(counted.music.grid.tempo);
    EXPECT_NEAR(counted.music.grid.tempo->bpm, take.options.bpm, 1.0);
    ASSERT_TRUE(counted.song && counted.song->analysis.bpm);
    EXPECT_NEAR(*counted.song->analysis.bpm, take.options.bpm, 1.0) << "the report knows how it was heard";
    ASSERT_TRUE(counted.sync);
    EXPECT_TRUE(counted.sync->follows_audio) << counted.sync->reason;
    ASSERT_FALSE(counted.warnings.empty());
    EXPECT_NE(counted.warnings[0].find("heard again at"), std::string::npos) << counted.warnings[0];
    EXPECT_GT(f1_against_truth(counted), 0.9);
    // Every bar line of the dancer's is one of the segmented grid's (on the 60 BPM grid only
    // every other one is).
    const auto bars = counted.music.grid.downbeat_times();
    for (double t : counted.dancer.grid.downbeat_times()) {
        const double at = t + counted.offset_s;
        if (at > bars.front() && at < bars.back()) {
            EXPECT_TRUE(has_time_near(bars, at, 0.05)) << at;
        }
    }

    // A tempo given by hand wins: the song is held at it, not re-heard.
    r.bpm = take.options.bpm / 2;
    const auto held = run_segmentation(r);
    ASSERT_TRUE(held.dancer_count);
    EXPECT_FALSE(held.dancer_count->heard_bpm);
    ASSERT_TRUE(held.music.grid.tempo);
    EXPECT_NEAR(held.music.grid.tempo->bpm, take.options.bpm / 2, 1.0);
}

TEST(RunSegmentation, OkadaPaperRecordsThePapersParameters) {
    auto r = request_with_song();
    r.method = fusion::Method::OkadaPaper;
    r.params.min_segment_beats = 3.0;  // the paper has no minimum: replaced
    const auto out = run_segmentation(r);
    EXPECT_EQ(out.params.min_segment_beats, 0.0);
    EXPECT_FALSE(out.params.learned_decision);
}

TEST(RunSegmentation, AudioEndingBeforeTheTakeIsAWarningNotAnError) {
    auto r = request_with_song();
    r.offset_s = 5.0;
    const auto out = run_segmentation(r);
    ASSERT_EQ(out.warnings.size(), 1u);
    EXPECT_NE(out.warnings[0].find("ends before the take does"), std::string::npos) << out.warnings[0];
    EXPECT_EQ(out.warnings[0].rfind(generated_take().wav, 0), 0u) << "names the song";
}

template <typename Error>
Error error_of(const SegmentRequest& r) {
    try {
        run_segmentation(r);
    } catch (const Error& e) {
        return e;
    }
    ADD_FAILURE() << "expected an error";
    return Error("", "");
}

TEST(RunSegmentationErrors, ContradictoryChoicesAreUsageErrorsNamingTheOption) {
    auto both = request_with_song();
    both.grid_file = generated_take().wav;  // readable; refused before it is read
    const auto e = error_of<UsageError>(both);
    EXPECT_EQ(e.kind(), ErrorKind::Usage);
    EXPECT_EQ(e.option(), "--grid");

    SegmentRequest heard_without_song;
    heard_without_song.mocap.path = generated_take().bvh;
    heard_without_song.grid_from = GridChoice::Heard;
    EXPECT_EQ(error_of<UsageError>(heard_without_song).option(), "--grid-from");

    auto bad_joint = request_with_song();
    bad_joint.mocap.joints = {"no-equals-sign"};
    EXPECT_EQ(error_of<UsageError>(bad_joint).option(), "--joint");

    auto bad_format = request_with_song();
    bad_format.mocap.format = "nope";
    EXPECT_EQ(error_of<UsageError>(bad_format).option(), "--mocap-format");
}

TEST(RunSegmentationErrors, InputsThatCannotBeProcessedAreInputErrorsNamingTheFile) {
    auto missing = request_with_song();
    missing.mocap.path = (generated_take().dir / "absent.bvh").string();
    try {
        run_segmentation(missing);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        EXPECT_EQ(std::string(e.what()).rfind(missing.mocap.path + ":", 0), 0u) << e.what();
    }

    auto outside = request_with_song();
    outside.offset_s = 100.0;
    try {
        run_segmentation(outside);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("outside the audio"), std::string::npos) << e.what();
    }

    auto not_audio = request_with_song();
    not_audio.audio = generated_take().bvh;
    EXPECT_THROW(run_segmentation(not_audio), InputError);

    auto unknown_joint = request_with_song();
    unknown_joint.mocap.joints = {"left_elbow=NoSuchJoint"};
    EXPECT_THROW(run_segmentation(unknown_joint), InputError);
}

}  // namespace
}  // namespace choreoseg::pipeline
