// SPDX-License-Identifier: GPL-3.0-or-later
#include "beat_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "novelty.h"

namespace choreoseg::audio {

namespace {
double kick_evidence(const std::vector<float>& kick, double frame, int radius) {
    const long c = std::lround(frame);
    float m = 0;
    for (long i = c - radius; i <= c + radius; ++i)
        if (i >= 0 && i < static_cast<long>(kick.size()))
            m = std::max(m, kick[static_cast<std::size_t>(i)]);
    return m;
}
}  // namespace

std::vector<double> shift_to_offbeats(const std::vector<double>& beats) {
    std::vector<double> out;
    for (std::size_t i = 0; i + 1 < beats.size(); ++i)
        out.push_back(0.5 * (beats[i] + beats[i + 1]));
    return out;
}

std::vector<double> track_beats(const std::vector<float>& novelty,
                                const std::vector<double>& period, const OnsetFeatures& features,
                                const BeatTrackerParams& p) {
    const std::size_t n = novelty.size();
    if (n == 0) return {};
    std::vector<double> score(n, 0.0);
    std::vector<long> back(n, -1);
    // The penalty of each interval d for the period T, kept while T stays the same: a flat
    // stretch of the local tempo path repeats T exactly, and `log` was most of this loop.
    std::vector<double> penalty;  // penalty[d - first_d]
    double penalty_T = std::numeric_limits<double>::quiet_NaN();
    long first_d = 1, shortest = 0, longest = 0;
    for (std::size_t t = 0; t < n; ++t) {
        const double T = period[t];
        if (!(T == penalty_T)) {
            // Whole-frame intervals inside [min, max] x T (a narrow window keeps at least the
            // frames either side of T), so a held tempo's beats cannot round their way off it.
            shortest = static_cast<long>(std::ceil(p.min_interval_ratio * T - 1e-9));
            longest = static_cast<long>(std::floor(p.max_interval_ratio * T + 1e-9));
            if (shortest > longest) {
                shortest = static_cast<long>(std::floor(T));
                longest = static_cast<long>(std::ceil(T));
            }
            first_d = std::max(1L, shortest);
            penalty.clear();
            for (long d = first_d; d <= longest; ++d) {
                const double r = std::log(static_cast<double>(d) / T);
                penalty.push_back(p.tightness * r * r);
            }
            penalty_T = T;
        }
        const long a = static_cast<long>(t) - longest;
        const long b = static_cast<long>(t) - first_d;
        double best = 0;  // starting a new chain here costs nothing: beats may begin anywhere
        long arg = -1;
        for (long q = std::max(0L, a); q <= b; ++q) {
            const double s = score[static_cast<std::size_t>(q)] -
                             penalty[static_cast<std::size_t>(static_cast<long>(t) - q - first_d)];
            if (s > best) best = s, arg = q;
        }
        score[t] = novelty[t] + best;
        back[t] = arg;
    }
    // The chain ends at the best-scoring frame within the last period.
    const auto tail = static_cast<std::size_t>(std::lround(period.back()));
    std::size_t end = n - 1;
    double bs = -1;
    for (std::size_t t = n > tail ? n - tail : 0; t < n; ++t)
        if (score[t] > bs) bs = score[t], end = t;
    std::vector<double> beats;
    for (long t = static_cast<long>(end); t >= 0; t = back[static_cast<std::size_t>(t)])
        beats.push_back(static_cast<double>(t));
    std::reverse(beats.begin(), beats.end());

    // Sub-frame timing: a parabola through the novelty peak at each beat, so beat times do
    // not flip by a whole 10 ms frame between two encodings of the same song.
    for (auto& b : beats) {
        const auto c = static_cast<std::size_t>(b);
        if (c == 0 || c + 1 >= n) continue;
        const double y0 = novelty[c - 1], y1 = novelty[c], y2 = novelty[c + 1];
        const double curv = y0 - 2 * y1 + y2;
        if (y1 >= y0 && y1 >= y2 && curv < 0) b += std::clamp(0.5 * (y0 - y2) / curv, -0.5, 0.5);
    }

    // Anti-phase check: the kick sits on the beat; hats and snares on the off-beat pull the
    // tracker half a beat late.
    const auto kick = low_band_onset(features, 3);
    if (beats.size() >= 4) {
        double on = 0, off = 0;
        const auto mid = shift_to_offbeats(beats);
        for (std::size_t i = 0; i < mid.size(); ++i) {
            on += kick_evidence(kick, beats[i + 1], p.kick_search_frames);
            off += kick_evidence(kick, mid[i], p.kick_search_frames);
        }
        if (off > p.antiphase_margin * on) {
            auto shifted = mid;
            const double T0 = beats[1] - beats[0];
            if (beats[0] - T0 / 2 >= 0) shifted.insert(shifted.begin(), beats[0] - T0 / 2);
            const double T1 = beats.back() - beats[beats.size() - 2];
            if (beats.back() + T1 / 2 < static_cast<double>(n))
                shifted.push_back(beats.back() + T1 / 2);
            beats = shifted;
        }
    }

    // No beats in silence: drop leading / trailing beats where the frame energy is far
    // below the loud parts (leading silence, fade-out tails).
    double loud = 0;
    for (float e : features.frame_energy) loud = std::max(loud, static_cast<double>(e));
    const double floor_e = loud * std::pow(10.0, p.silence_db / 10.0);
    auto audible = [&](double frame) {
        const long c = std::lround(frame);
        const long r = std::lround(
            period[std::min<std::size_t>(static_cast<std::size_t>(std::max(0L, c)), n - 1)] / 2);
        for (long i = c - r; i <= c + r; ++i)
            if (i >= 0 && i < static_cast<long>(features.frame_energy.size()) &&
                features.frame_energy[static_cast<std::size_t>(i)] > floor_e)
                return true;
        return false;
    };
    while (!beats.empty() && !audible(beats.front())) beats.erase(beats.begin());
    while (!beats.empty() && !audible(beats.back())) beats.pop_back();

    // Nor in a decaying tail or a quiet intro: the DP runs on at the tempo for free, so
    // beats at either end must show an onset of their own.
    if (beats.size() >= 4) {
        std::vector<double> strength(beats.size());
        for (std::size_t i = 0; i < beats.size(); ++i)
            strength[i] = kick_evidence(novelty, beats[i], p.kick_search_frames);
        auto sorted = strength;
        std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2),
                         sorted.end());
        const double floor_s = p.end_onset_ratio * sorted[sorted.size() / 2];
        std::size_t a = 0, b = beats.size();
        while (a < b && strength[a] < floor_s) ++a;
        while (b > a && strength[b - 1] < floor_s) --b;
        beats = std::vector<double>(beats.begin() + static_cast<long>(a),
                                    beats.begin() + static_cast<long>(b));
    }
    return beats;
}

}  // namespace choreoseg::audio
