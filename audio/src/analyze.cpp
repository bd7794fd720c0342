// SPDX-License-Identifier: GPL-3.0-or-later
// The pipeline: decode -> onset features -> novelty -> tempo -> beats -> bars.
#include "choreoseg/audio/analyze.h"

#include <algorithm>
#include <cmath>

#include "aubio_tracker.h"
#include "beat_activation_tracker.h"
#include "decoder.h"
#include "grid_decoder.h"
#include "log_filterbank.h"
#include "novelty.h"
#include "onset_features.h"
#include "peak_envelope.h"

namespace choreoseg::audio {

namespace {
struct PipelineParams {
    // Mean-square frame energy below this everywhere is digital silence or dither (-70 dBFS).
    double silence_mean_square = 1e-7;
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
    const auto& t = o.tunables;
    if (!(t.novelty_smooth_s >= 0) || !(t.novelty_smooth_s <= 1))
        throw std::invalid_argument("--novelty-smooth-s must be in [0, 1]");
    if (!(t.tempo_prior_center_bpm > 0) || !std::isfinite(t.tempo_prior_center_bpm))
        throw std::invalid_argument("--tempo-prior-center-bpm must be positive");
    if (!(t.tempo_prior_width_octaves > 0) || !std::isfinite(t.tempo_prior_width_octaves))
        throw std::invalid_argument("--tempo-prior-width-octaves must be positive");
    if (!(t.min_periodicity >= -1) || !(t.min_periodicity < 1))
        throw std::invalid_argument("--min-periodicity must be in [-1, 1)");
    if (!(t.min_onset_flux >= 0) || !std::isfinite(t.min_onset_flux))
        throw std::invalid_argument("--min-onset-flux must be >= 0");
    if (!(t.min_flux_peakiness >= 0) || !std::isfinite(t.min_flux_peakiness))
        throw std::invalid_argument("--min-flux-peakiness must be >= 0");
    if (!(o.envelope_step_s >= 0) || !std::isfinite(o.envelope_step_s))
        throw std::invalid_argument("envelope step must be a time >= 0");
    if (!(t.beat_net_weight >= 0) || !(t.beat_net_weight <= 1))
        throw std::invalid_argument("--beat-net-weight must be in [0, 1]");
    if (!(t.downbeat_net_weight >= 0) || !std::isfinite(t.downbeat_net_weight))
        throw std::invalid_argument("--downbeat-net-weight must be >= 0");
}

// `learned`: the network's activations when the options mix them into the beat tracking or
// the bar decision (tunables.*_net_weight > 0), else nullptr.
AudioAnalysis analyse_features(AudioAnalysis a, OnsetFeatures f, const AnalysisOptions& opts,
                               const BeatActivations* learned = nullptr) {
    const PipelineParams pp;
    a.frame_rate_hz = f.frame_rate_hz;
    const double loudest = f.frame_energy.empty()
                               ? 0.0
                               : *std::max_element(f.frame_energy.begin(), f.frame_energy.end());
    NoveltyParams np;
    np.smooth_sd_s = opts.tunables.novelty_smooth_s;
    a.novelty = combine_novelty(f, np);
    if (loudest < pp.silence_mean_square) {
        if (opts.bpm) std::fill(a.novelty.begin(), a.novelty.end(), 0.0f);  // dither is not onsets
        else {
            a.warnings.push_back(a.info.path + ": no beat found (silence)");
            return a;
        }
    }
    auto d = learned ? decode_grid(a.novelty, f, opts, {}, &learned->beat, &learned->downbeat)
                     : decode_grid(a.novelty, f, opts);
    a.grid = std::move(d.grid);
    a.evidence = d.evidence;
    if (!a.grid.empty()) a.tempo_levels = std::move(d.tempo_levels);
    if (!a.grid.empty()) a.bar_candidates = std::move(d.bar_candidates);
    for (auto& w : d.warnings) a.warnings.push_back(a.info.path + ": " + w);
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

// The onset features and the filterbank the network reads, fed by one transform of each
// frame when their framing agrees (it does by default: a second FFT was a fifth of the run).
class LearnedFrontEnd {
  public:
    LearnedFrontEnd()
        : shared_(fb_.shares_frames_with(onsets_.params().frame_samples, onsets_.params().hop_samples,
                                         onsets_.params().sample_rate_hz)) {
        if (shared_) onsets_.on_frame([this](const FrameSpectrum& s) { fb_.add_frame(s); });
    }
    LearnedFrontEnd(const LearnedFrontEnd&) = delete;
    LearnedFrontEnd& operator=(const LearnedFrontEnd&) = delete;
    int sample_rate_hz() const { return onsets_.params().sample_rate_hz; }
    void push(const float* s, std::size_t n) {
        onsets_.push(s, n);
        if (!shared_) fb_.push(s, n);
    }
    // Onset features first: their padding flushes the shared filterbank's last frames.
    OnsetFeatures finish_onsets() { return onsets_.finish(); }
    Spectrogram finish_filterbank() { return shared_ ? fb_.take() : fb_.finish(); }

  private:
    OnsetAnalyzer onsets_;
    LogFilterbank fb_;
    bool shared_;
};

bool mixes_learned_beat(const AnalysisOptions& opts) {
    return opts.tracker == Tracker::Choreoseg &&
           (opts.tunables.beat_net_weight > 0 || opts.tunables.downbeat_net_weight > 0);
}

bool needs_beat_model(const AnalysisOptions& opts) {
    return opts.tracker == Tracker::Net || mixes_learned_beat(opts);
}

AudioAnalysis analyse_net(AudioAnalysis a, const BeatActivationModel& model, OnsetFeatures f,
                          const Spectrogram& s, const AnalysisOptions& opts) {
    if (mixes_learned_beat(opts)) {
        const auto act = model.run(s);
        return analyse_features(std::move(a), std::move(f), opts, &act);
    }
    analyse_activations(a, model.run(s), f, opts);
    return a;
}

DecodeParams decode_params(const AnalysisOptions& opts) {
    DecodeParams p;
    p.envelope_step_s = opts.envelope_step_s;
    return p;
}

// Runs the chosen tracker on whatever `decode(rate, sink, warnings, envelope)` delivers; the
// envelope pointer is null unless the options ask for one.
template <class Decode>
AudioAnalysis analyse_decoded(const std::string& name, const AnalysisOptions& opts, Decode decode) {
    check_options(opts);
    try {
        AudioAnalysis a;
        PeakEnvelope* envelope = opts.envelope_step_s > 0 ? &a.envelope : nullptr;
        if (opts.tracker == Tracker::Aubio) {
            AubioTracker tracker;
            a.info = decode(
                AubioTrackerParams{}.sample_rate_hz,
                [&](const float* s, std::size_t n) { tracker.push(s, n); }, a.warnings, envelope);
            return analyse_aubio(std::move(a), tracker.finish(), opts);
        }
        if (needs_beat_model(opts)) {
            // The model loads first: a bad weights file fails before any decoding.
            const auto model = load_beat_model(opts);
            LearnedFrontEnd fe;
            a.info = decode(
                fe.sample_rate_hz(), [&](const float* s, std::size_t n) { fe.push(s, n); },
                a.warnings, envelope);
            auto f = fe.finish_onsets();
            return analyse_net(std::move(a), model, std::move(f), fe.finish_filterbank(), opts);
        }
        OnsetAnalyzer onsets;
        a.info = decode(
            onsets.params().sample_rate_hz,
            [&](const float* s, std::size_t n) { onsets.push(s, n); }, a.warnings, envelope);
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
                           [&](int rate, const SampleSink& sink, std::vector<std::string>& w,
                               PeakEnvelope* envelope) {
                               return decode_file(path, rate, sink, w, decode_params(opts), envelope);
                           });
}

AudioAnalysis analyze_encoded(const void* data, std::size_t size, const std::string& name,
                              const AnalysisOptions& opts) {
    return analyse_decoded(name, opts,
                           [&](int rate, const SampleSink& sink, std::vector<std::string>& w,
                               PeakEnvelope* envelope) {
                               return decode_memory(data, size, name, rate, sink, w, decode_params(opts),
                                                    envelope);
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
    if (opts.envelope_step_s > 0) {
        PeakEnvelopeMeter meter(opts.envelope_step_s, sample_rate);
        meter.push(samples, n, 1);
        a.envelope = meter.finish();
    }
    if (opts.tracker == Tracker::Aubio) {
        AubioTracker tracker;
        StreamResampler rs(sample_rate, AubioTrackerParams{}.sample_rate_hz);
        const SampleSink sink = [&](const float* s, std::size_t k) { tracker.push(s, k); };
        rs.push(samples, n, sink);
        rs.finish(sink);
        return analyse_aubio(std::move(a), tracker.finish(), opts);
    }
    if (needs_beat_model(opts)) {
        const auto model = load_beat_model(opts);
        LearnedFrontEnd fe;
        StreamResampler rs(sample_rate, fe.sample_rate_hz());
        const SampleSink sink = [&](const float* s, std::size_t k) { fe.push(s, k); };
        rs.push(samples, n, sink);
        rs.finish(sink);
        auto f = fe.finish_onsets();
        return analyse_net(std::move(a), model, std::move(f), fe.finish_filterbank(), opts);
    }
    OnsetAnalyzer onsets;
    StreamResampler rs(sample_rate, onsets.params().sample_rate_hz);
    const SampleSink sink = [&](const float* s, std::size_t k) { onsets.push(s, k); };
    rs.push(samples, n, sink);
    rs.finish(sink);
    return analyse_features(std::move(a), onsets.finish(), opts);
}

}  // namespace choreoseg::audio
