// SPDX-License-Identifier: GPL-3.0-or-later
// The pipeline: decode -> onset features -> novelty -> tempo -> beats -> bars.
#include "choreoseg/audio/analyze.h"

#include <algorithm>
#include <cmath>

#include "aubio_tracker.h"
#include "beat_activation_tracker.h"
#include "bar_analyzer.h"
#include "beat_tracker.h"
#include "decoder.h"
#include "log_filterbank.h"
#include "novelty.h"
#include "onset_features.h"
#include "tempo.h"

namespace choreoseg::audio {

namespace {
struct PipelineParams {
    // Mean-square frame energy below this everywhere is digital silence or dither (-70 dBFS).
    double silence_mean_square = 1e-7;
    // --bpm holds the tempo within this percentage of the given value.
    double hold_bpm_pct = 4.0;
    // Log flux rises as soon as an onset enters the 64 ms window, so novelty peaks lead the
    // onset; measured on the synthetic corpus (exact truth): -7 ms. See docs/beat-accuracy.md.
    double beat_offset_s = 0.007;
};

void check_options(const AnalysisOptions& o) {
    if (!(o.min_bpm > 0) || !(o.max_bpm > o.min_bpm) || !std::isfinite(o.max_bpm))
        throw std::invalid_argument("--min-bpm/--max-bpm: need 0 < min < max");
    if (o.bpm && (!(*o.bpm > 0) || !std::isfinite(*o.bpm)))
        throw std::invalid_argument("--bpm must be positive");
    if (o.meter && (*o.meter < 1 || *o.meter > 16))
        throw std::invalid_argument("--meter must be 1..16");
    if (o.first_downbeat_s && (!std::isfinite(*o.first_downbeat_s) || *o.first_downbeat_s < 0))
        throw std::invalid_argument("--first-downbeat must be a time >= 0");
}

void grid_from_beats(AudioAnalysis& a, const std::vector<double>& beat_frames, double fps,
                     const OnsetFeatures& f, const std::vector<float>& novelty,
                     const AnalysisOptions& opts, const TempoEstimate& est, double offset_s) {
    BeatGrid& g = a.grid;
    g.beats.clear();
    for (double b : beat_frames) {
        const double t = std::max(0.0, b / fps + offset_s);
        if (g.beats.empty() || t > g.beats.back()) g.beats.push_back(t);
    }
    if (g.beats.size() < 2) {
        g.beats.clear();
        a.warnings.push_back(a.info.path + ": no beat found (too few regular onsets)");
        return;
    }
    // The global estimate is finer than beat intervals quantised to 10 ms frames.
    g.tempo = Tempo{est.bpm, est.confidence};
    std::optional<std::size_t> fd;
    if (opts.first_downbeat_s) fd = *g.nearest_beat(*opts.first_downbeat_s);
    std::vector<double> frames;
    for (double t : g.beats) frames.push_back((t - offset_s) * fps);
    const auto bars = analyse_bars(frames, f, novelty, opts.meter, fd);
    g.meter = bars.meter;
    assign_downbeats(g, bars.first_downbeat);
    assign_eight_counts(g, bars.eight_count_phase);
    g.validate();
}

AudioAnalysis analyse_features(AudioAnalysis a, OnsetFeatures f, const AnalysisOptions& opts) {
    const PipelineParams pp;
    const double fps = f.frame_rate_hz;
    a.frame_rate_hz = fps;
    const double loudest = f.frame_energy.empty()
                               ? 0.0
                               : *std::max_element(f.frame_energy.begin(), f.frame_energy.end());
    if (loudest < pp.silence_mean_square) {
        a.warnings.push_back(a.info.path + ": no beat found (silence)");
        return a;
    }
    a.novelty = combine_novelty(f);
    const TempoEstimator tempo(fps, opts.min_bpm, opts.max_bpm);
    const auto est = tempo.global(a.novelty, opts.bpm, pp.hold_bpm_pct);
    if (!est) {
        a.warnings.push_back(
            a.info.path +
            ": no beat found (no periodic onsets: noise, a held sound, or too short)");
        return a;
    }
    std::optional<double> hold;
    if (opts.bpm) hold = pp.hold_bpm_pct;
    const auto period = tempo.local_period(a.novelty, est->bpm, hold);
    const auto beats = track_beats(a.novelty, period, f);
    grid_from_beats(a, beats, fps, f, a.novelty, opts, *est, pp.beat_offset_s);
    return a;
}

AudioAnalysis analyse_aubio(AudioAnalysis a, BeatGrid g, const AnalysisOptions& opts) {
    if (g.beats.size() < 2) {
        a.warnings.push_back(a.info.path + ": no beat found (aubio)");
        return a;
    }
    if (opts.meter) g.meter = *opts.meter;
    assign_downbeats(g, 0);
    assign_eight_counts(g, 0);
    if (opts.first_downbeat_s) pin_eight_count(g, *opts.first_downbeat_s);
    a.grid = std::move(g);
    return a;
}
}  // namespace

namespace {
BeatActivationModel load_beat_model(const AnalysisOptions& opts) {
    return opts.beat_model.empty() ? BeatActivationModel::shipped()
                                   : BeatActivationModel::from_file(opts.beat_model);
}

AudioAnalysis analyse_net(AudioAnalysis a, const BeatActivationModel& model, OnsetFeatures f,
                          const Spectrogram& s, const AnalysisOptions& opts) {
    analyse_activations(a, model.run(s), f, opts);
    return a;
}

// Runs the chosen tracker on whatever `decode(rate, sink, warnings)` delivers.
template <class Decode>
AudioAnalysis analyse_decoded(const std::string& name, const AnalysisOptions& opts, Decode decode) {
    check_options(opts);
    try {
        AudioAnalysis a;
        if (opts.tracker == Tracker::Aubio) {
            AubioTracker tracker;
            a.info = decode(
                AubioTrackerParams{}.sample_rate_hz,
                [&](const float* s, std::size_t n) { tracker.push(s, n); }, a.warnings);
            return analyse_aubio(std::move(a), tracker.finish(), opts);
        }
        if (opts.tracker == Tracker::Net) {
            // The model loads first: a bad weights file fails before any decoding.
            const auto model = load_beat_model(opts);
            OnsetAnalyzer onsets;
            LogFilterbank fb;
            a.info = decode(
                onsets.params().sample_rate_hz,
                [&](const float* s, std::size_t n) { onsets.push(s, n), fb.push(s, n); },
                a.warnings);
            return analyse_net(std::move(a), model, onsets.finish(), fb.finish(), opts);
        }
        OnsetAnalyzer onsets;
        a.info = decode(
            onsets.params().sample_rate_hz,
            [&](const float* s, std::size_t n) { onsets.push(s, n); }, a.warnings);
        return analyse_features(std::move(a), onsets.finish(), opts);
    } catch (const DecodeError&) {
        throw;
    } catch (const std::runtime_error& e) {
        // Resampler or aubio failures still name the file, as every input error must.
        throw DecodeError(name + ": " + e.what());
    }
}
}  // namespace

AudioAnalysis analyze_file(const std::string& path, const AnalysisOptions& opts) {
    return analyse_decoded(path, opts,
                           [&](int rate, const SampleSink& sink, std::vector<std::string>& w) {
                               return decode_file(path, rate, sink, w);
                           });
}

AudioAnalysis analyze_encoded(const void* data, std::size_t size, const std::string& name,
                              const AnalysisOptions& opts) {
    return analyse_decoded(name, opts,
                           [&](int rate, const SampleSink& sink, std::vector<std::string>& w) {
                               return decode_memory(data, size, name, rate, sink, w);
                           });
}

AudioAnalysis analyze_samples(const float* samples, std::size_t n, int sample_rate,
                              const AnalysisOptions& opts, const std::string& name) {
    check_options(opts);
    if (sample_rate < kMinRateHz || sample_rate > kMaxRateHz)
        throw DecodeError(name + ": unsupported sample rate " + std::to_string(sample_rate) +
                          " Hz");
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(samples[i]))
            throw DecodeError(name + ": sample " + std::to_string(i) + " is NaN or infinite");
    AudioAnalysis a;
    a.info = AudioInfo{name, sample_rate, 1, static_cast<double>(n) / sample_rate};
    if (n == 0) throw DecodeError(name + ": no audio samples (zero-length audio)");
    if (opts.tracker == Tracker::Aubio) {
        AubioTracker tracker;
        StreamResampler rs(sample_rate, AubioTrackerParams{}.sample_rate_hz);
        const SampleSink sink = [&](const float* s, std::size_t k) { tracker.push(s, k); };
        rs.push(samples, n, sink);
        rs.finish(sink);
        return analyse_aubio(std::move(a), tracker.finish(), opts);
    }
    if (opts.tracker == Tracker::Net) {
        const auto model = load_beat_model(opts);
        OnsetAnalyzer onsets;
        LogFilterbank fb;
        StreamResampler rs(sample_rate, onsets.params().sample_rate_hz);
        const SampleSink sink = [&](const float* s, std::size_t k) {
            onsets.push(s, k), fb.push(s, k);
        };
        rs.push(samples, n, sink);
        rs.finish(sink);
        return analyse_net(std::move(a), model, onsets.finish(), fb.finish(), opts);
    }
    OnsetAnalyzer onsets;
    StreamResampler rs(sample_rate, onsets.params().sample_rate_hz);
    const SampleSink sink = [&](const float* s, std::size_t k) { onsets.push(s, k); };
    rs.push(samples, n, sink);
    rs.finish(sink);
    return analyse_features(std::move(a), onsets.finish(), opts);
}

}  // namespace choreoseg::audio
