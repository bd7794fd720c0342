// SPDX-License-Identifier: GPL-3.0-or-later
#include "grid_decoder.h"

#include <algorithm>
#include <cmath>

#include "bar_analyzer.h"
#include "beat_tracker.h"
#include "onset_gate.h"
#include "tempo.h"
#include "tempo_level_model.h"

namespace choreoseg::audio {

namespace {
TempoParams tempo_params(const TrackerTunables& t) {
    TempoParams p;
    p.prior_center_bpm = t.tempo_prior_center_bpm;
    p.prior_sigma_octaves = t.tempo_prior_width_octaves;
    return p;
}

bool has_onsets(const std::vector<float>& activation) {
    return std::any_of(activation.begin(), activation.end(), [](float v) { return v > 0; });
}

// Beats, bars and 8-counts from beat frames; false when fewer than two beats remain.
bool fill_grid(BeatGrid& g, const std::vector<double>& beat_frames, double fps,
               const OnsetFeatures& f, const std::vector<float>& activation,
               const AnalysisOptions& opts, double offset_s,
               const std::vector<float>* learned_downbeat, const BarPhaseModel* bar_model,
               std::vector<BarCandidate>& bar_candidates) {
    g.beats.clear();
    for (double b : beat_frames) {
        const double t = std::max(0.0, b / fps + offset_s);
        if (g.beats.empty() || t > g.beats.back()) g.beats.push_back(t);
    }
    if (g.beats.size() < 2) {
        g.beats.clear();
        return false;
    }
    std::optional<std::size_t> fd;
    if (opts.first_downbeat_s) fd = *g.nearest_beat(*opts.first_downbeat_s);
    std::vector<double> frames;
    for (double t : g.beats) frames.push_back((t - offset_s) * fps);
    BarParams bp;
    if (learned_downbeat) bp.learned_downbeat_weight = opts.tunables.downbeat_net_weight;
    bp.model = bar_model;
    auto bars = analyse_bars(frames, f, activation, opts.meter, fd, bp, learned_downbeat);
    bar_candidates = std::move(bars.candidates);
    g.meter = bars.meter;
    assign_downbeats(g, bars.first_downbeat);
    assign_eight_counts(g, bars.eight_count_phase);
    g.validate();
    return true;
}

// A given tempo over audio without onsets: the hand-made grid from 0 s, as the reference
// paper built its grids; its phase is unknown and the warning says so.
DecodedGrid manual_fallback(const AnalysisOptions& opts, double duration_s, const char* why) {
    DecodedGrid d;
    ManualGridSpec spec;
    spec.bpm = *opts.bpm;
    spec.meter = opts.meter.value_or(4);
    spec.first_beat_s = 0.0;
    spec.first_downbeat_s = opts.first_downbeat_s;
    spec.end_s = std::max(duration_s, 60.0 / *opts.bpm);
    d.grid = make_manual_grid(spec);
    if (opts.first_downbeat_s) pin_eight_count(d.grid, *opts.first_downbeat_s);
    d.grid.tempo = Tempo{*opts.bpm, 0.0};
    d.warnings.push_back(std::string("no onsets heard (") + why +
                         "): beats laid at the given --bpm from 0 s, phase not from the music");
    return d;
}
}  // namespace

std::vector<float> mix_beat_curve(const std::vector<float>& activation,
                                  const std::vector<float>& learned, double w) {
    if (!(w > 0) || learned.empty()) return activation;
    double sum_a = 0, sum_l = 0;
    for (float v : activation) sum_a += v;
    const std::size_t n = std::min(activation.size(), learned.size());
    for (std::size_t i = 0; i < n; ++i) sum_l += learned[i];
    if (!(sum_l > 0)) return activation;
    // Mean over the shared frames: a learned curve a frame shorter keeps the same scale.
    const double scale = (sum_a / static_cast<double>(activation.size())) /
                         (sum_l / static_cast<double>(n));
    std::vector<float> out = activation;
    for (std::size_t i = 0; i < n; ++i)
        out[i] = static_cast<float>((1 - w) * activation[i] + w * scale * learned[i]);
    return out;
}

TempoBands tempo_bands(const OnsetFeatures& f) {
    const TempoCandidateParams cp;
    const auto window = static_cast<int>(cp.detrend_window_s * f.frame_rate_hz);
    return {band_onsets(f, cp.low_first_band, cp.low_last_band, window),
            band_onsets(f, cp.high_first_band, cp.high_last_band, window)};
}

DecodedGrid decode_grid(const std::vector<float>& activation, const OnsetFeatures& f,
                        const AnalysisOptions& opts, const GridDecoderParams& p,
                        const std::vector<float>* learned_beat,
                        const std::vector<float>* learned_downbeat) {
    const double fps = f.frame_rate_hz;
    const double duration_s = static_cast<double>(activation.size()) / fps;
    if (opts.bpm && !has_onsets(activation)) return manual_fallback(opts, duration_s, "flat");
    DecodedGrid d;
    const auto gate = onset_gate_stats(f);
    d.evidence.onset_flux = gate.onset_flux;
    d.evidence.flux_peakiness = gate.flux_peakiness;
    const auto& tun = opts.tunables;
    const auto model = opts.tempo_model.empty() ? TempoLevelModel::shipped()
                                                : TempoLevelModel::from_file(opts.tempo_model);
    const TempoEstimator tempo(fps, opts.min_bpm, opts.max_bpm, tempo_params(opts.tunables), &model);
    const auto est = tempo.global(activation, opts.bpm, p.hold_global_pct, tempo_bands(f));
    if (!est) {
        if (opts.bpm) return manual_fallback(opts, duration_s, "too short");
        d.warnings.push_back("no beat found (too short for a tempo)");
        return d;
    }
    d.evidence.periodicity = est->periodicity;
    d.tempo_levels = est->levels;
    // The gate judges free listening only: a given tempo is obeyed on any onsets at all.
    if (!opts.bpm) {
        const char* why = nullptr;
        if (gate.onset_flux < tun.min_onset_flux)
            why = "no beat found (no onsets: a held sound)";
        else if (gate.flux_peakiness < tun.min_flux_peakiness)
            why = "no beat found (even, onset-free change: noise)";
        else if (est->periodicity < tun.min_periodicity)
            why = "no beat found (no periodic onsets)";
        if (why) {
            d.warnings.push_back(why);
            return d;
        }
    }
    std::optional<double> hold;
    if (opts.bpm) hold = p.hold_local_pct;
    // A given tempo is the centre of the local path, so drift cannot add to the estimate's offset.
    const auto period = tempo.local_period(activation, opts.bpm.value_or(est->bpm), hold);
    BeatTrackerParams bt;
    if (opts.bpm) {
        bt.min_interval_ratio = 1 - p.held_interval_tolerance_pct / 100;
        bt.max_interval_ratio = 1 + p.held_interval_tolerance_pct / 100;
    }
    const double w = learned_beat ? std::clamp(tun.beat_net_weight, 0.0, 1.0) : 0.0;
    const auto beats = w > 0 ? track_beats(mix_beat_curve(activation, *learned_beat, w), period, f, bt)
                             : track_beats(activation, period, f, bt);
    const double offset_s = (1 - w) * p.beat_offset_s + w * p.learned_beat_offset_s;
    const std::optional<BarPhaseModel> bar_model =
        opts.bar_phase != BarPhase::Learned ? std::nullopt
        : opts.bar_model.empty()            ? std::optional(BarPhaseModel::shipped())
                                            : std::optional(BarPhaseModel::from_file(opts.bar_model));
    if (!fill_grid(d.grid, beats, fps, f, activation, opts, offset_s, learned_downbeat,
                   bar_model ? &*bar_model : nullptr, d.bar_candidates)) {
        if (opts.bpm) return manual_fallback(opts, duration_s, "too few beats");
        d.warnings.push_back("no beat found (too few regular onsets)");
        return d;
    }
    // The global estimate is finer than beat intervals quantised to 10 ms frames.
    d.grid.tempo = Tempo{est->bpm, est->confidence};
    return d;
}

}  // namespace choreoseg::audio
