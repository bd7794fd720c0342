// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/motion_beat_grid.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "motion_beat_grid_bar_phase.h"
#include "motion_beat_grid_follow.h"
#include "pulse_spectrum.h"
#include "choreoseg/core/median.h"
#include "choreoseg/motion/repetition.h"
#include "choreoseg/motion/shape_track.h"

namespace choreoseg::motion {

namespace {

// Which of the spectrum's signals carries the beat phase: weight effort (Shiratori et al.).
constexpr std::size_t kEffortSignal = 0;

// The levels a beat can have relative to the body's strongest periodicity: that periodicity
// may be the bar (of 3 or 4), the half bar, the beat or one of its subdivisions. Tempi in
// other ratios (5/4 of the beat, say) are never a beat, only a neighbour of the prior's peak.
constexpr double kMetricalRatios[] = {1.0 / 4, 1.0 / 3, 1.0 / 2, 2.0 / 3, 1.0, 3.0 / 2, 2.0, 3.0, 4.0};
// A metrical relative is looked for within this fraction of its nominal tempo: the strongest
// periodicity's own bin is 1/duration wide, a few percent at the slow end.
constexpr double kCandidateSearch = 0.02;

Eigen::VectorXd moving_average(const Eigen::VectorXd& x, Eigen::Index half) {
    const Eigen::Index n = x.size();
    Eigen::VectorXd prefix(n + 1);
    prefix[0] = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + x[i];
    Eigen::VectorXd out(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::Index lo = std::max<Eigen::Index>(0, i - half), hi = std::min<Eigen::Index>(n, i + half + 1);
        out[i] = (prefix[hi] - prefix[lo]) / static_cast<double>(hi - lo);
    }
    return out;
}

// Vertical speed of the root (source units / s, up positive): the pelvis bounce.
Eigen::VectorXd root_vertical_velocity(const Motion& m, const BodyMap& map) {
    const Eigen::Index n = m.positions.rows();
    Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
    if (n < 3) return v;
    const auto col = static_cast<Eigen::Index>(3 * map.at(Role::Root) + static_cast<std::size_t>(map.up_axis));
    const Eigen::VectorXd y = m.positions.col(col) * map.up_sign;
    for (Eigen::Index i = 1; i + 1 < n; ++i) v[i] = (y[i + 1] - y[i - 1]) * m.fps / 2.0;
    v[0] = v[1];
    v[n - 1] = v[n - 2];
    return v;
}

double log_prior(double bpm, const MotionGridParams& p) {
    const double z = std::log2(bpm / p.prior_center_bpm) / p.prior_width_octaves;
    return -0.5 * z * z;
}

// The refinement sums the strengths at every harmonic of the bar up to twice the beat rate:
// the beat, its subdivisions and the bar together fix the period far better than any one peak.

// Position of the maximum of a parabola through (-1, a), (0, b), (1, c), in [-1, 1].
double parabola_peak(double a, double b, double c) {
    const double d = a - 2.0 * b + c;
    if (!(d < 0.0)) return 0.0;
    return std::clamp(0.5 * (a - c) / d, -1.0, 1.0);
}

// Peak phase (in cycles, relative to the spectrum's centre) of the component at f:
// x ~ cos(2 pi f (t - centre) - phi) has coefficient (1/2) e^{-i phi}.
double peak_cycles(std::complex<double> c) { return -std::arg(c) / (2.0 * std::numbers::pi); }

}  // namespace

MotionGrid motion_beat_grid(const Motion& motion, const BodyMap& map, const MotionFeatures& f,
                            const MotionGridParams& p) {
    if (!(p.min_bpm > 0.0) || !(p.min_bpm < p.max_bpm))
        throw std::invalid_argument("motion grid: min_bpm must be positive and below max_bpm");
    if (!(motion.fps > 0.0)) throw std::invalid_argument("motion grid: fps must be positive");
    MotionGrid out;
    out.grid.meter = p.meter.value_or(4);
    const double fps = motion.fps;
    const auto n = static_cast<Eigen::Index>(f.frame_count());
    if (n < 3 || motion.positions.rows() != n) {
        out.no_beat_reason = "the take is too short";
        return out;
    }
    const Eigen::VectorXd& effort = f.weight_effort;
    const double median_effort = median({effort.data(), effort.data() + n});
    if (median_effort < p.min_active_effort_rad_s) {
        out.no_beat_reason = "the body is still";
        return out;
    }

    // The danced part.
    const auto half = static_cast<Eigen::Index>(std::lround(p.activity_window_s * fps / 2.0));
    const Eigen::VectorXd activity = moving_average(effort, half);
    const double active_level = p.activity_fraction * median_effort;
    Eigen::Index first = 0, last = n - 1;
    while (first < n - 1 && activity[first] < active_level) ++first;
    while (last > first && activity[last] < active_level) --last;
    out.active_start_s = static_cast<double>(first) / fps;
    out.active_end_s = static_cast<double>(last) / fps;
    const double danced_s = static_cast<double>(last - first) / fps;
    if (danced_s < p.min_danced_beats * 60.0 / p.min_bpm) {
        out.no_beat_reason = "the danced part is too short for a tempo";
        return out;
    }

    const Eigen::VectorXd speed = f.left_foot.speed + f.right_foot.speed;
    const PulseSpectrum spectrum({effort, speed, root_vertical_velocity(motion, map)}, first, last, fps);

    // The strongest periodicity of the body, from a quarter of the slowest tempo up (a bar of
    // four at the slowest tempo) ...
    std::vector<double> bpms, strengths;
    std::vector<double> hz;
    for (double bpm = p.min_bpm / 4.0; bpm <= p.max_bpm + 1e-9; bpm += p.coarse_step_bpm) {
        bpms.push_back(bpm);
        hz.push_back(bpm / 60.0);
    }
    strengths = spectrum.strengths(hz);
    const auto strongest = static_cast<std::size_t>(std::max_element(strengths.begin(), strengths.end()) - strengths.begin());
    // ... then the beat is one of its metrical relatives in range (the bar, the half bar, the
    // beat, its subdivisions), each moved to the strongest periodicity within
    // kCandidateSearch of it, and chosen under the tempo prior.
    double best_bpm = 0.0, best_score = -1e300, best_strength = 0.0;
    for (double r : kMetricalRatios) {
        const double c = bpms[strongest] * r;
        if (c < p.min_bpm || c > p.max_bpm) continue;
        std::size_t top = 0;
        bool any = false;
        for (std::size_t i = 0; i < bpms.size(); ++i) {
            if (bpms[i] < p.min_bpm || std::fabs(bpms[i] / c - 1.0) > kCandidateSearch) continue;
            if (!any || strengths[i] > strengths[top]) top = i;
            any = true;
        }
        if (!any) continue;
        const double score = std::log(std::max(strengths[top], 1e-300)) + log_prior(bpms[top], p);
        if (score > best_score) {
            best_score = score;
            best_bpm = bpms[top];
            best_strength = strengths[top];
        }
    }
    // Rayleigh noise: the median of |coefficient| is sigma sqrt(2 ln 2), the largest of n
    // independent bins about sigma sqrt(2 ln n); bins are 1/duration apart. Over the tempo
    // range only: below it the body's slow drift lifts every bin.
    std::vector<double> in_range;
    for (std::size_t i = 0; i < bpms.size(); ++i)
        if (bpms[i] >= p.min_bpm) in_range.push_back(strengths[i]);
    const double bins = std::max(2.0, (p.max_bpm - p.min_bpm) / 60.0 * spectrum.duration_s());
    const double noise_peak = median(in_range) * std::sqrt(std::log(bins) / std::log(2.0));
    out.confidence = best_strength > 0.0 ? std::clamp(1.0 - noise_peak / best_strength, 0.0, 1.0) : 0.0;
    if (best_bpm <= 0.0 || out.confidence < p.min_confidence) {
        out.no_beat_reason = "no periodic motion stands out of the noise";
        return out;
    }

    // Meter from the bar-level periodicities at this beat.
    const double fb = best_bpm / 60.0;
    const double triple = spectrum.strength(fb / 3.0) + spectrum.strength(2.0 * fb / 3.0);
    const double duple = spectrum.strength(fb / 4.0) + spectrum.strength(fb / 2.0);
    out.meter_confidence = triple + duple > 0.0 ? std::fabs(triple - duple) / (triple + duple) : 0.0;
    const int meter = p.meter.value_or(triple > duple ? 3 : 4);
    out.grid.meter = meter;

    // Refine the period on every harmonic of the bar.
    std::vector<double> grid_bpm, harmonics_hz;
    for (double d = -p.refine_half_width_bpm; d <= p.refine_half_width_bpm + 1e-9; d += p.refine_step_bpm) {
        grid_bpm.push_back(best_bpm + d);
        for (int k = 1; k <= 2 * meter; ++k) harmonics_hz.push_back((best_bpm + d) / 60.0 * k / meter);
    }
    const std::vector<double> at = spectrum.strengths(harmonics_hz);
    std::vector<double> h(grid_bpm.size(), 0.0);
    for (std::size_t i = 0; i < grid_bpm.size(); ++i)
        for (int k = 0; k < 2 * meter; ++k) h[i] += at[i * static_cast<std::size_t>(2 * meter) + static_cast<std::size_t>(k)];
    const auto top = static_cast<std::size_t>(std::max_element(h.begin(), h.end()) - h.begin());
    double bpm = grid_bpm[top];
    if (top > 0 && top + 1 < h.size()) bpm += p.refine_step_bpm * parabola_peak(h[top - 1], h[top], h[top + 1]);
    const double period = 60.0 / bpm;

    // Beat phase: the rule that puts beats relative to a component of weight effort.
    const BeatPhaseRule rule = meter == 3 ? BeatPhaseRule{1.0 / 3.0, p.triple_phase_after_bar_peak_beats}
                                          : BeatPhaseRule{1.0, p.duple_phase_after_peak_beats};
    const double peak_beats =
        peak_cycles(spectrum.coefficient(kEffortSignal, bpm / 60.0 * rule.cycles_per_beat)) / rule.cycles_per_beat;
    const double anchor_s = spectrum.centre_s() + (peak_beats + rule.after_peak_beats) * period;  // some beat

    // The constant grid over the danced part and a beat beyond (the follower may move a beat in
    // across the edge), then each beat moved to the local phase, then none before frame 0 or
    // after the last frame.
    const double duration = motion.duration_s();
    const double lo = std::max(0.0, out.active_start_s - 0.5 * period);
    const double hi = std::min(duration, out.active_end_s + 0.5 * period);
    std::vector<double> constant;
    for (long k = static_cast<long>(std::ceil((lo - period - anchor_s) / period - 1e-9));; ++k) {
        const double t = anchor_s + static_cast<double>(k) * period;
        if (t > hi + period + 1e-9) break;
        constant.push_back(t);
    }
    for (double t : follow_beats(effort, fps, first, last, constant, period, rule, p.follow_half_window_beats))
        if (t >= lo - 1e-9 && t <= hi + 1e-9) out.grid.beats.push_back(t);
    if (out.grid.beats.size() < 2) {
        out.grid.beats.clear();
        out.no_beat_reason = "the danced part is too short for a tempo";
        return out;
    }
    out.grid.tempo = audio::Tempo{bpm, out.confidence};
    // Count one is the beat nearest where the dancing starts (a dance starts on "one"); it may
    // lie just before frame 0 (then it is counted, not listed), so counting is on beat numbers.
    const auto& beats = out.grid.beats;
    long one = 0;
    if (beats.front() - out.active_start_s > 0.5 * (beats[1] - beats[0])) {
        one = -std::lround((beats.front() - out.active_start_s) / (beats[1] - beats[0]));
    } else {
        for (std::size_t i = 1; i < beats.size(); ++i)
            if (std::fabs(beats[i] - out.active_start_s) < std::fabs(beats[static_cast<std::size_t>(one)] - out.active_start_s))
                one = static_cast<long>(i);
    }
    if (meter != 3 && p.duple_one_min_repetition_z > 0.0) {
        // Figures span whole bars: the beat of the bar where repeats begin and end is "one".
        // Only the place in the bar moves; the 8-count stays the one nearest the start.
        std::vector<double> frames;
        for (double t : beats) frames.push_back(std::clamp(t * fps, 0.0, static_cast<double>(n - 1)));
        const BarPhaseEvidence bar = repetition_bar_phase(repetition_change(body_shape_track(motion, map), frames), one, meter);
        out.count_one_repetition_z = bar.z;
        if (bar.beats_after_one != 0 && bar.z >= p.duple_one_min_repetition_z) {
            const long later = bar.beats_after_one, earlier = later - meter;
            const double t_one = beats.front() + static_cast<double>(one) * period;
            const double d_later = std::fabs(t_one + static_cast<double>(later) * period - out.active_start_s);
            const double d_earlier = std::fabs(t_one + static_cast<double>(earlier) * period - out.active_start_s);
            one += d_later < d_earlier ? later : earlier;
            out.count_one_from_repetition = true;
        }
    }
    if (meter == 3 && p.triple_one_after_bar_peak_beats >= 0.0) {
        // A waltz's bar is one lowering and rising: which beat is "one" follows from where in the
        // bar the body peaks, not from where the dancer starts moving (often a preparation before
        // the first count). The 8-count is still the bar nearest the start.
        const double target = spectrum.centre_s() + (peak_beats + p.triple_one_after_bar_peak_beats) * period;
        long nearest = 0;
        for (std::size_t i = 1; i < beats.size(); ++i)
            if (std::fabs(beats[i] - target) < std::fabs(beats[static_cast<std::size_t>(nearest)] - target))
                nearest = static_cast<long>(i);
        const long move = (((nearest - one) % 3) + 3) % 3;  // 0, 1 or 2 beats later
        one += move == 2 ? -1 : move;
    }
    const long cycle = 2L * meter;
    for (std::size_t i = 0; i < beats.size(); ++i) {
        const long from_one = static_cast<long>(i) - one;
        if (((from_one % meter) + meter) % meter == 0) out.grid.downbeat_indices.push_back(i);
        if (((from_one % cycle) + cycle) % cycle == 0) out.grid.eight_count_indices.push_back(i);
    }
    return out;
}

}  // namespace choreoseg::motion
