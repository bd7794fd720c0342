// SPDX-License-Identifier: GPL-3.0-or-later
#include "beat_activation_tracker.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "bar_analyzer.h"
#include "beat_tracker.h"
#include "novelty.h"
#include "tempo.h"

namespace choreoseg::audio {

namespace {
constexpr int kPeakSearchFrames = 2;  // +-20 ms around a beat when reading the downbeat peak

float peak_near(const std::vector<float>& x, double frame) {
    const long c = std::lround(frame);
    float m = 0;
    for (long i = c - kPeakSearchFrames; i <= c + kPeakSearchFrames; ++i)
        if (i >= 0 && i < static_cast<long>(x.size())) m = std::max(m, x[static_cast<std::size_t>(i)]);
    return m;
}

// Mean downbeat activation on beats phase, phase+meter, ... minus the mean on the others.
double contrast(const std::vector<float>& at_beat, int meter, std::size_t phase) {
    double on = 0, off = 0;
    std::size_t n_on = 0, n_off = 0;
    for (std::size_t i = 0; i < at_beat.size(); ++i) {
        if (i % static_cast<std::size_t>(meter) == phase) on += at_beat[i], ++n_on;
        else off += at_beat[i], ++n_off;
    }
    if (n_on == 0 || n_off == 0) return 0;
    return on / static_cast<double>(n_on) - off / static_cast<double>(n_off);
}
}  // namespace

DownbeatChoice choose_downbeats(const std::vector<double>& beat_frames,
                                const std::vector<float>& downbeat_activation,
                                std::optional<int> meter, const ActivationTrackerParams& p) {
    std::vector<float> at_beat;
    for (double b : beat_frames) at_beat.push_back(peak_near(downbeat_activation, b));
    auto best_phase = [&](int m, double& score) {
        std::size_t arg = 0;
        score = -1e9;
        for (std::size_t ph = 0; ph < static_cast<std::size_t>(m); ++ph) {
            const double s = contrast(at_beat, m, ph);
            if (s > score) score = s, arg = ph;
        }
        return arg;
    };
    DownbeatChoice c;
    double s4 = 0;
    if (meter) {
        c.meter = *meter;
        c.first_downbeat = *meter > 1 ? best_phase(*meter, s4) : 0;
        return c;
    }
    double s3 = 0;
    const std::size_t p4 = best_phase(4, s4), p3 = best_phase(3, s3);
    if (s3 > s4 + p.triple_margin) c.meter = 3, c.first_downbeat = p3;
    else c.meter = 4, c.first_downbeat = p4;
    return c;
}

void analyse_activations(AudioAnalysis& a, const BeatActivations& act, const OnsetFeatures& f,
                         const AnalysisOptions& opts, const ActivationTrackerParams& p) {
    const double fps = act.frame_rate_hz;
    a.frame_rate_hz = fps;
    const double loudest = f.frame_energy.empty()
                               ? 0.0
                               : *std::max_element(f.frame_energy.begin(), f.frame_energy.end());
    if (loudest < p.silence_mean_square) {
        a.warnings.push_back(a.info.path + ": no beat found (silence)");
        return;
    }
    const float peak = act.beat.empty() ? 0.0f : *std::max_element(act.beat.begin(), act.beat.end());
    const double mean = act.beat.empty() ? 0.0
                                         : std::accumulate(act.beat.begin(), act.beat.end(), 0.0) /
                                               static_cast<double>(act.beat.size());
    if (peak < p.min_peak_activation || !(mean > 0)) {
        a.warnings.push_back(a.info.path + ": no beat found (no beat activation)");
        return;
    }
    a.novelty.resize(act.beat.size());
    for (std::size_t i = 0; i < act.beat.size(); ++i)
        a.novelty[i] = static_cast<float>(act.beat[i] * p.novelty_mean / mean);
    TempoParams tp;
    tp.subdivision_weight = p.subdivision_weight;
    const TempoEstimator tempo(fps, opts.min_bpm, opts.max_bpm, tp);
    const auto est = tempo.global(a.novelty, opts.bpm, p.hold_bpm_pct);
    if (!est || (!opts.bpm && est->periodicity < p.min_periodicity)) {
        a.warnings.push_back(a.info.path +
                             ": no beat found (no periodic onsets: noise, a held sound, or too short)");
        return;
    }
    std::optional<double> hold;
    if (opts.bpm) hold = p.hold_bpm_pct;
    const auto period = tempo.local_period(a.novelty, est->bpm, hold);
    BeatTrackerParams bp;
    bp.antiphase_margin = p.antiphase_margin;
    const auto frames = track_beats(a.novelty, period, f, bp);

    BeatGrid& g = a.grid;
    g.beats.clear();
    std::vector<double> kept;
    for (double b : frames) {
        const double t = std::max(0.0, b / fps + p.beat_offset_s);
        if (g.beats.empty() || t > g.beats.back()) g.beats.push_back(t), kept.push_back(b);
    }
    if (g.beats.size() < 2) {
        g.beats.clear();
        a.warnings.push_back(a.info.path + ": no beat found (too few regular onsets)");
        return;
    }
    g.tempo = Tempo{est->bpm, est->confidence};
    std::optional<std::size_t> fd;
    if (opts.first_downbeat_s) fd = *g.nearest_beat(*opts.first_downbeat_s);
    // Bars: the DSP bar analyser's cues on the network's beats, unless the downbeat output
    // is asked for (see downbeats_from_network); it keeps a given meter and phase either way.
    std::optional<int> meter = opts.meter;
    if (p.downbeats_from_network && !fd) {
        const auto choice = choose_downbeats(kept, act.downbeat, opts.meter, p);
        meter = choice.meter;
        fd = choice.first_downbeat;
    }
    const auto bars = analyse_bars(kept, f, combine_novelty(f), meter, fd);
    g.meter = bars.meter;
    assign_downbeats(g, bars.first_downbeat);
    assign_eight_counts(g, bars.eight_count_phase);
    g.validate();
}

}  // namespace choreoseg::audio
