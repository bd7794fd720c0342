// SPDX-License-Identifier: GPL-3.0-or-later
// The synthetic music's truth is what the audio really contains.
#include "gen/music_synth.h"

#include <gtest/gtest.h>
#include <sndfile.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "gen/drum_patterns.h"
#include "gen/music_corpus.h"
#include "gen/music_truth.h"
#include "support/test_support.h"

using namespace choreoseg::gen;

namespace {
MusicSpec short_spec(double bpm = 120.0) {
    MusicSpec s;
    s.sample_rate = 22050;
    s.duration_s = 9.0;
    s.first_beat_s = 0.7;
    s.tempo = TempoCurve::constant(bpm);
    s.seed = 42;
    return s;
}

// Integral of bpm/60 between two times by Simpson's rule: an independent clock.
double beats_between(const TempoCurve& c, double a, double b) {
    const int n = 2000;
    const double h = (b - a) / n;
    double sum = c.bpm_at(a) + c.bpm_at(b);
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * c.bpm_at(a + i * h);
    return sum * h / 3.0 / 60.0;
}

// Envelope of the low band (< ~150 Hz) of a mono signal: two one-pole low-passes, rectified.
std::vector<double> low_band_envelope(const std::vector<float>& x, int sr) {
    const double a = std::exp(-2.0 * M_PI * 150.0 / sr);
    std::vector<double> env(x.size());
    double y1 = 0, y2 = 0, e = 0;
    const double release = std::exp(-1.0 / (0.01 * sr));
    for (std::size_t i = 0; i < x.size(); ++i) {
        y1 = a * y1 + (1 - a) * x[i];
        y2 = a * y2 + (1 - a) * y1;
        e = std::max(std::abs(y2), e * release);
        env[i] = e;
    }
    return env;
}
}  // namespace

TEST(TempoCurve, ConstantTempoBeatsAreEvenlySpaced) {
    const auto b = beat_times(TempoCurve::constant(125.0), 0.5, 20.0);
    ASSERT_GT(b.size(), 30u);
    EXPECT_DOUBLE_EQ(b.front(), 0.5);
    for (std::size_t i = 1; i < b.size(); ++i) EXPECT_NEAR(b[i] - b[i - 1], 60.0 / 125.0, 1e-9);
    EXPECT_LE(b.back(), 20.0);
    EXPECT_GT(b.back() + 60.0 / 125.0, 20.0);
}

TEST(TempoCurve, RampBeatsAreOneBeatOfTheCurveApart) {
    const TempoCurve c = TempoCurve::ramp(100.0, 130.0, 4.0, 16.0);
    const auto b = beat_times(c, 0.5, 20.0);
    ASSERT_GT(b.size(), 30u);
    for (std::size_t i = 1; i < b.size(); ++i)
        EXPECT_NEAR(beats_between(c, b[i - 1], b[i]), 1.0, 1e-5) << i;
    EXPECT_NEAR(b[1] - b[0], 0.6, 1e-9);                          // 100 bpm before the ramp
    EXPECT_NEAR(b.back() - b[b.size() - 2], 60.0 / 130.0, 1e-6);  // 130 bpm after it
}

TEST(TempoCurve, StepChangesTheIntervalAtTheStep) {
    const TempoCurve c = TempoCurve::step(124.0, 96.0, 10.0);
    const auto b = beat_times(c, 0.4, 20.0);
    int before = 0, after = 0;
    for (std::size_t i = 1; i < b.size(); ++i) {
        if (b[i] < 10.0) {
            EXPECT_NEAR(b[i] - b[i - 1], 60.0 / 124.0, 1e-6);
            ++before;
        }
        if (b[i - 1] > 10.0) {
            EXPECT_NEAR(b[i] - b[i - 1], 60.0 / 96.0, 1e-6);
            ++after;
        }
        EXPECT_NEAR(beats_between(c, b[i - 1], b[i]), 1.0, 2e-4);
    }
    EXPECT_GT(before, 10);
    EXPECT_GT(after, 10);
}

TEST(MusicTruth, DownbeatsEveryMeterBeatsAndEightCountsEveryTwoBars) {
    for (int meter : {3, 4}) {
        for (int pickup = 0; pickup < meter; ++pickup) {
            MusicSpec s = short_spec();
            s.meter = meter;
            s.pickup_beats = pickup;
            s.eight_count_phase = pickup % 2;
            const auto g = grid_for(s);
            ASSERT_FALSE(g.downbeat_indices.empty());
            EXPECT_EQ(g.downbeat_indices.front(), static_cast<std::size_t>(pickup));
            for (std::size_t i = 1; i < g.downbeat_indices.size(); ++i)
                EXPECT_EQ(g.downbeat_indices[i] - g.downbeat_indices[i - 1],
                          static_cast<std::size_t>(meter));
            EXPECT_EQ(g.eight_count_indices.front(),
                      g.downbeat_indices[static_cast<std::size_t>(pickup % 2)]);
            for (std::size_t i = 1; i < g.eight_count_indices.size(); ++i)
                EXPECT_EQ(g.eight_count_indices[i] - g.eight_count_indices[i - 1],
                          static_cast<std::size_t>(2 * meter));
        }
    }
}

TEST(MusicTruth, JsonAndBeatsFileAgreeWithTheGrid) {
    MusicSpec s = short_spec(110.0);
    s.pickup_beats = 1;
    const RenderedMusic m = render_music(s);
    const nlohmann::json j = truth_json(m.truth, "t.wav");
    ASSERT_EQ(j["beats"].size(), m.truth.grid.beats.size());
    EXPECT_NEAR(j["tempo"]["bpm"].get<double>(), 110.0, 1e-6);
    EXPECT_EQ(j["meter"], 4);
    EXPECT_NEAR(j["first_beat_s"].get<double>(), 0.7, 1e-9);
    EXPECT_EQ(j["downbeats"][0].get<double>(), j["beats"][1].get<double>());
    EXPECT_EQ(j["eight_counts"][0].get<double>(), j["downbeats"][0].get<double>());
    std::istringstream lines(beats_file_text(m.truth.grid));
    double t;
    int pos;
    std::size_t i = 0;
    while (lines >> t >> pos) {
        EXPECT_NEAR(t, j["beats"][i].get<double>(), 1e-6);
        // One pickup beat: it is the 4th of its bar, then 1, 2, 3, 4, ...
        EXPECT_EQ(pos, i == 0 ? 4 : static_cast<int>((i - 1) % 4) + 1);
        ++i;
    }
    EXPECT_EQ(i, m.truth.grid.beats.size());
}

TEST(MusicSynth, LowBandEnergyRisesAtEveryBeat) {
    for (DrumPattern p : {DrumPattern::rock, DrumPattern::four_on_floor, DrumPattern::waltz}) {
        MusicSpec s = short_spec(128.0);
        s.pattern = p;
        s.meter = p == DrumPattern::waltz ? 3 : 4;
        s.bass = false;  // the kick alone must mark... every beat that has a kick
        const RenderedMusic m = render_music(s);
        const auto env = low_band_envelope(m.samples, s.sample_rate);
        const auto& beats = m.truth.grid.beats;
        const std::vector<int> pos = m.truth.grid.bar_positions();
        for (std::size_t k = 0; k < beats.size(); ++k) {
            // Rock kicks on 1 and 3; the others kick on 1 (waltz) or every beat.
            const bool kicked = p == DrumPattern::four_on_floor || pos[k] == 1 ||
                                (p == DrumPattern::rock && pos[k] == 3);
            if (!kicked) continue;
            const long b = std::lround(beats[k] * s.sample_rate);
            const long ms = s.sample_rate / 1000;
            const double before = env[static_cast<std::size_t>(b - 3 * ms)];
            double peak = 0;
            long peak_at = b;
            for (long i = b - 3 * ms; i < b + 60 * ms; ++i)
                if (env[static_cast<std::size_t>(i)] > peak) {
                    peak = env[static_cast<std::size_t>(i)];
                    peak_at = i;
                }
            EXPECT_GT(peak, 4.0 * before) << drum_pattern_name(p) << " beat " << k;
            // Half the peak is reached within a few ms of the beat, never before it.
            long half_at = b - 3 * ms;
            while (env[static_cast<std::size_t>(half_at)] < 0.5 * peak) ++half_at;
            EXPECT_GE(half_at, b - 1) << drum_pattern_name(p) << " beat " << k;
            EXPECT_LE(half_at, b + 6 * ms) << drum_pattern_name(p) << " beat " << k;
            EXPECT_LE(peak_at, b + 40 * ms);
        }
    }
}

TEST(MusicSynth, NothingSoundsBeforeTheFirstBeat) {
    MusicSpec s = short_spec();
    s.first_beat_s = 2.0;
    const RenderedMusic m = render_music(s);
    for (long i = 0; i < static_cast<long>(2.0 * s.sample_rate) - 1; ++i)
        ASSERT_EQ(m.samples[static_cast<std::size_t>(i)], 0.0f) << i;
    float peak = 0;
    for (float v : m.samples) peak = std::max(peak, std::abs(v));
    EXPECT_NEAR(peak, 0.89f, 1e-4);
}

TEST(MusicSynth, DownbeatKicksAreLouderWhenAccented) {
    MusicSpec s = short_spec();
    s.pattern = DrumPattern::four_on_floor;
    s.bass = false;
    s.phrase_accent = false;
    const RenderedMusic m = render_music(s);
    const auto env = low_band_envelope(m.samples, s.sample_rate);
    const std::vector<int> pos = m.truth.grid.bar_positions();
    double down = 0, other = 0;
    int nd = 0, no = 0;
    for (std::size_t k = 0; k + 1 < pos.size(); ++k) {
        const long b = std::lround(m.truth.grid.beats[k] * s.sample_rate);
        double peak = 0;
        for (long i = b; i < b + s.sample_rate / 20; ++i)
            peak = std::max(peak, env[static_cast<std::size_t>(i)]);
        // Beat 3 carries a kick and nothing else low, as beat 1 does: compare those.
        if (pos[k] == 2 || pos[k] == 4) continue;
        (pos[k] == 1 ? down : other) += peak;
        (pos[k] == 1 ? nd : no) += 1;
    }
    EXPECT_GT(down / nd, 1.2 * other / no);
}

TEST(MusicSynth, NoiseIsAddedAtTheRequestedSnr) {
    MusicSpec clean = short_spec();
    MusicSpec noisy = clean;
    noisy.snr_db = 10.0;
    const auto c = render_music(clean).samples;
    const auto n = render_music(noisy).samples;
    ASSERT_EQ(c.size(), n.size());
    // Least-squares gain between the two normalised renders; what is left is the noise.
    double cc = 0, cn = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
        cc += double(c[i]) * c[i];
        cn += double(c[i]) * n[i];
    }
    const double a = cn / cc;
    double sig = 0, res = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
        sig += a * a * c[i] * c[i];
        res += (n[i] - a * c[i]) * (n[i] - a * c[i]);
    }
    EXPECT_NEAR(10.0 * std::log10(sig / res), 10.0, 0.3);
}

TEST(MusicSynth, SwingMovesOnlyTheOffBeat) {
    EXPECT_DOUBLE_EQ(swung(0.0, 2.0 / 3.0), 0.0);
    EXPECT_DOUBLE_EQ(swung(0.5, 2.0 / 3.0), 2.0 / 3.0);
    EXPECT_DOUBLE_EQ(swung(1.0, 2.0 / 3.0), 1.0);
    EXPECT_DOUBLE_EQ(swung(0.25, 0.5), 0.25);
}

TEST(MusicSynth, DeterministicForASeedAndDifferentAcrossSeeds) {
    MusicSpec s = short_spec();
    s.chord_pad = true;
    s.snr_db = 20.0;
    const auto a = render_music(s).samples;
    const auto b = render_music(s).samples;
    EXPECT_EQ(a, b);
    s.seed = 43;
    EXPECT_NE(a, render_music(s).samples);
}

TEST(MusicSynth, BeatlessAudioHasNoBeatsInItsTruth) {
    for (BeatlessKind k :
         {BeatlessKind::silence, BeatlessKind::pink_noise, BeatlessKind::sustained_chord}) {
        const RenderedMusic m = render_beatless(k, "x", 3.0, 22050, 1, 5);
        EXPECT_EQ(m.samples.size(), 3u * 22050u);
        const nlohmann::json j = truth_json(m.truth, "x.wav");
        EXPECT_TRUE(j["tempo"].is_null());
        EXPECT_TRUE(j["beats"].empty());
        EXPECT_FALSE(j["has_beats"].get<bool>());
        EXPECT_EQ(beats_file_text(m.truth.grid), "");
        float peak = 0;
        for (float v : m.samples) peak = std::max(peak, std::abs(v));
        if (k == BeatlessKind::silence)
            EXPECT_EQ(peak, 0.0f);
        else
            EXPECT_GT(peak, 0.1f);
    }
}

TEST(MusicSynth, RejectsImpossibleSpecs) {
    MusicSpec s = short_spec();
    s.pickup_beats = 4;
    EXPECT_THROW(render_music(s), std::invalid_argument);
    s = short_spec();
    s.meter = 1;
    EXPECT_THROW(render_music(s), std::invalid_argument);
    s = short_spec();
    s.duration_s = 1.0;
    EXPECT_THROW(render_music(s), std::invalid_argument);
}

TEST(MusicCorpus, CoversTheCasesATrackerMustSurvive) {
    const auto e = music_corpus_entries({});
    std::set<std::string> names;
    int with_beats = 0, beatless = 0, waltz = 0, ramp = 0, step = 0, swing = 0, noisy = 0,
        stereo = 0, trap = 0, late = 0;
    for (const auto& x : e) {
        names.insert(x.name);
        if (x.beatless) {
            ++beatless;
            continue;
        }
        ++with_beats;
        EXPECT_GE(x.spec.duration_s, 20.0);
        EXPECT_LE(x.spec.duration_s, 30.0);
        EXPECT_EQ(x.spec.sample_rate, 44100);
        waltz += x.spec.meter == 3;
        ramp += x.spec.tempo.kind == TempoKind::ramp;
        step += x.spec.tempo.kind == TempoKind::step;
        swing += x.spec.swing > 0.55;
        noisy += x.spec.snr_db.has_value();
        stereo += x.spec.channels == 2;
        trap += x.spec.pattern == DrumPattern::backbeat_heavy;
        late += x.spec.first_beat_s > 3.0;
    }
    EXPECT_EQ(names.size(), e.size());
    EXPECT_GE(with_beats, 12);
    EXPECT_EQ(beatless, 3);
    for (int n : {waltz, ramp, step, swing, noisy, stereo, trap, late}) EXPECT_GE(n, 1);
}

TEST(MusicCorpus, WrittenPieceReadsBackAsTheTruthSays) {
    choreoseg::test::TempDir dir;
    MusicSpec s = short_spec();
    s.channels = 2;
    write_piece(dir.path().string(), "p", render_music(s));
    SF_INFO info{};
    SNDFILE* f = sf_open((dir / "p.wav").c_str(), SFM_READ, &info);
    ASSERT_NE(f, nullptr);
    sf_close(f);
    const auto j = nlohmann::json::parse(choreoseg::test::read_file(dir / "p.json"));
    EXPECT_EQ(info.samplerate, 22050);
    EXPECT_EQ(info.channels, 2);
    EXPECT_EQ(info.format, SF_FORMAT_WAV | SF_FORMAT_PCM_16);
    EXPECT_NEAR(static_cast<double>(info.frames) / info.samplerate,
                j["audio"]["duration_s"].get<double>(), 1e-6);
    EXPECT_EQ(choreoseg::test::read_file(dir / "p.beats"), beats_file_text(grid_for(s)));
}

TEST(MusicCorpus, DeterministicForASeed) {
    const auto a = music_corpus_entries({7, 44100});
    const auto b = music_corpus_entries({7, 44100});
    const auto c = music_corpus_entries({8, 44100});
    ASSERT_EQ(a.size(), b.size());
    bool any_differs = false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].name, b[i].name);
        EXPECT_EQ(a[i].spec.duration_s, b[i].spec.duration_s);
        EXPECT_EQ(a[i].spec.tempo.bpm, b[i].spec.tempo.bpm);
        EXPECT_EQ(a[i].spec.seed, b[i].spec.seed);
        any_differs |= a[i].spec.duration_s != c[i].spec.duration_s ||
                       a[i].spec.tempo.bpm != c[i].spec.tempo.bpm;
    }
    EXPECT_TRUE(any_differs);
}
