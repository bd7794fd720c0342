// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/fusion/grid_sync.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include "choreoseg/core/median.h"

namespace choreoseg::fusion {

namespace {

double median_period(const std::vector<double>& beats) {
    std::vector<double> p;
    for (std::size_t i = 1; i < beats.size(); ++i) p.push_back(beats[i] - beats[i - 1]);
    if (p.empty()) return 0.0;
    std::nth_element(p.begin(), p.begin() + static_cast<long>(p.size() / 2), p.end());
    return p[p.size() / 2];
}

double bpm_of(const audio::BeatGrid& g) {
    if (g.tempo && g.tempo->bpm > 0.0) return g.tempo->bpm;
    const double p = median_period(g.beats);
    return p > 0.0 ? 60.0 / p : 0.0;
}

// Signed distance, in local periods of `to`, from each of `from` (inside the span of `to`) to
// the nearest beat of `to`.
std::vector<double> deviations(const std::vector<double>& from, const std::vector<double>& to) {
    std::vector<double> out;
    if (to.size() < 2) return out;
    for (double t : from) {
        if (t < to.front() || t > to.back()) continue;
        const auto it = std::lower_bound(to.begin(), to.end(), t);
        const auto i = static_cast<std::size_t>(it - to.begin());
        if (i == 0) {
            out.push_back(0.0);  // exactly on the first beat
            continue;
        }
        const double before = t - to[i - 1], after = to[i] - t, period = to[i] - to[i - 1];
        out.push_back((before <= after ? before : -after) / period);
    }
    return out;
}

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

}  // namespace

GridSync compare_grids(const audio::BeatGrid& heard, const audio::BeatGrid& motion, const OffsetSearch& search,
                       const SyncParams& p) {
    GridSync out;
    out.offset_s = search.center_s;
    out.audio_bpm = bpm_of(heard);
    out.motion_bpm = motion.tempo ? bpm_of(motion) : 0.0;
    if (heard.beats.size() < 2) {
        out.reason = "no beat heard in the music";
        return out;
    }
    if (!motion.tempo || motion.beats.size() < 2) {
        out.reason = "no beat in the motion";
        return out;
    }
    out.ratio = out.motion_bpm / out.audio_bpm;
    // The nearest of half, same and double time.
    double level = 1.0;
    for (double r : {0.5, 2.0})
        if (std::fabs(std::log(out.ratio / r)) < std::fabs(std::log(out.ratio / level))) level = r;
    const bool same_tempo = std::fabs(out.ratio / level - 1.0) <= p.tempo_tolerance;

    const auto est = estimate_offset_from_grids(heard, motion, search);
    out.offset_s = est.offset_s;
    out.confidence = est.confidence;

    // The slower grid's beats against the faster grid's, on the audio clock.
    std::vector<double> shifted = motion.beats;
    for (double& t : shifted) t += out.offset_s;
    const bool motion_slower = out.ratio <= 1.0;
    const auto dev = motion_slower ? deviations(shifted, heard.beats) : deviations(heard.beats, shifted);
    if (dev.empty()) {
        out.reason = "the take does not overlap the music";
        return out;
    }
    std::size_t on = 0;
    for (double d : dev) on += std::fabs(d) <= p.on_beat_tolerance_beats ? 1 : 0;
    out.on_beat_fraction = static_cast<double>(on) / static_cast<double>(dev.size());
    const auto window = static_cast<std::size_t>(std::max(1.0, p.drift_window_beats));
    if (dev.size() >= window) {
        double lo = 1e300, hi = -1e300;
        for (std::size_t s = 0; s + window <= dev.size(); s += window) {
            const double m = median({dev.begin() + static_cast<long>(s), dev.begin() + static_cast<long>(s + window)});
            lo = std::min(lo, m);
            hi = std::max(hi, m);
        }
        out.drift_beats = hi - lo;
    }
    out.follows_audio =
        same_tempo && out.on_beat_fraction >= p.min_on_beat_fraction && out.drift_beats <= p.max_drift_beats;
    if (!same_tempo)
        out.reason = "different tempo (ratio " + fmt("%.3f", out.ratio) + ")";
    else if (!out.follows_audio)
        out.reason = "only " + fmt("%.0f", 100.0 * out.on_beat_fraction) + "% of the beats land together, drift " +
                     fmt("%.2f", out.drift_beats) + " beats";
    return out;
}

}  // namespace choreoseg::fusion
