// SPDX-License-Identifier: GPL-3.0-or-later
#include "motion_beat_grid_follow.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <optional>

namespace choreoseg::motion {

namespace {

// The rule's beat nearest `centre_s`, as a signed shift from it in beats in [-0.5, 0.5); none
// when the window holds less than one period of danced frames or no periodicity at all.
std::optional<double> local_shift_beats(const Eigen::VectorXd& x, double fps, Eigen::Index first, Eigen::Index last,
                                        double centre_s, double period_s, const BeatPhaseRule& rule,
                                        double half_window_beats) {
    const double half_s = half_window_beats * period_s;
    const auto lo = std::max(first, static_cast<Eigen::Index>(std::ceil((centre_s - half_s) * fps)));
    const auto hi = std::min(last, static_cast<Eigen::Index>(std::floor((centre_s + half_s) * fps)));
    if (static_cast<double>(hi - lo + 1) < period_s * fps) return std::nullopt;
    // Weighted mean first: a window on a rising effort level would otherwise leak into the
    // component.
    double wsum = 0.0, mean = 0.0;
    for (Eigen::Index i = lo; i <= hi; ++i) {
        const double w = 0.5 + 0.5 * std::cos(std::numbers::pi * (static_cast<double>(i) / fps - centre_s) / half_s);
        wsum += w;
        mean += w * x[i];
    }
    if (!(wsum > 0.0)) return std::nullopt;
    mean /= wsum;
    const double f_hz = rule.cycles_per_beat / period_s;
    std::complex<double> z = 0.0;
    for (Eigen::Index i = lo; i <= hi; ++i) {
        const double t = static_cast<double>(i) / fps - centre_s;
        const double w = 0.5 + 0.5 * std::cos(std::numbers::pi * t / half_s);
        z += w * (x[i] - mean) * std::polar(1.0, -2.0 * std::numbers::pi * f_hz * t);
    }
    if (!(std::abs(z) > 0.0)) return std::nullopt;
    // x ~ cos(2 pi f t - phi) has coefficient ~ e^{-i phi}: its peak is phi / (2 pi f) after the centre.
    const double peak_beats = -std::arg(z) / (2.0 * std::numbers::pi) / rule.cycles_per_beat;
    const double s = peak_beats + rule.after_peak_beats;
    return s - std::floor(s + 0.5);
}

}  // namespace

std::vector<double> follow_beats(const Eigen::VectorXd& signal, double fps, Eigen::Index first, Eigen::Index last,
                                 const std::vector<double>& grid, double period_s, const BeatPhaseRule& rule,
                                 double half_window_beats) {
    const std::size_t n = grid.size();
    if (n == 0 || !(half_window_beats > 0.0)) return grid;
    std::vector<std::optional<double>> raw(n);
    for (std::size_t k = 0; k < n; ++k)
        raw[k] = local_shift_beats(signal, fps, first, last, grid[k], period_s, rule, half_window_beats);
    // Unwrap from the beat nearest the middle of the danced part, where the constant grid's phase
    // was measured, outward: each shift is taken within half a beat of its neighbour's.
    const double middle_s = 0.5 * static_cast<double>(first + last) / fps;
    std::size_t mid = 0;
    for (std::size_t k = 1; k < n; ++k)
        if (std::fabs(grid[k] - middle_s) < std::fabs(grid[mid] - middle_s)) mid = k;
    std::vector<double> shift(n, 0.0);
    shift[mid] = raw[mid].value_or(0.0);
    auto step = [&](std::size_t k, std::size_t from) {
        shift[k] = raw[k] ? *raw[k] + std::round(shift[from] - *raw[k]) : shift[from];
    };
    for (std::size_t k = mid + 1; k < n; ++k) step(k, k - 1);
    for (std::size_t k = mid; k-- > 0;) step(k, k + 1);
    std::vector<double> out(n);
    for (std::size_t k = 0; k < n; ++k) out[k] = grid[k] + shift[k] * period_s;
    return out;
}

}  // namespace choreoseg::motion
