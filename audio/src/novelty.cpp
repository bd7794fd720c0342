// SPDX-License-Identifier: GPL-3.0-or-later
#include "novelty.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace choreoseg::audio {

namespace {
void normalise_mean(std::vector<float>& x) {
    double s = 0;
    for (float v : x) s += v;
    const double m = x.empty() ? 0 : s / static_cast<double>(x.size());
    if (m <= 1e-12) return;
    for (auto& v : x) v = static_cast<float>(v / m);
}

// x convolved with a unit-area Gaussian of standard deviation sd frames (cut at 3 sd).
std::vector<float> gaussian_smooth(const std::vector<float>& x, double sd) {
    const auto r = static_cast<long>(std::ceil(3 * sd));
    if (r < 1) return x;
    std::vector<double> k(static_cast<std::size_t>(2 * r + 1));
    double sum = 0;
    for (long i = -r; i <= r; ++i) {
        const double z = static_cast<double>(i) / sd;
        sum += k[static_cast<std::size_t>(i + r)] = std::exp(-0.5 * z * z);
    }
    const auto n = static_cast<long>(x.size());
    std::vector<float> out(x.size());
    for (long t = 0; t < n; ++t) {
        double s = 0;
        for (long i = -r; i <= r; ++i)
            if (t + i >= 0 && t + i < n)
                s += k[static_cast<std::size_t>(i + r)] * x[static_cast<std::size_t>(t + i)];
        out[static_cast<std::size_t>(t)] = static_cast<float>(s / sum);
    }
    return out;
}
}  // namespace

std::vector<float> detrend_rectify(const std::vector<float>& x, int window) {
    const std::size_t n = x.size();
    std::vector<double> cum(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i) cum[i + 1] = cum[i] + x[i];
    const auto h = static_cast<std::size_t>(std::max(1, window / 2));
    std::vector<float> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t a = i > h ? i - h : 0, b = std::min(n, i + h + 1);
        const double mean = (cum[b] - cum[a]) / static_cast<double>(b - a);
        out[i] = static_cast<float>(std::max(0.0, x[i] - mean));
    }
    return out;
}

std::vector<float> low_band_onset(const OnsetFeatures& f, int lag_frames) {
    const std::size_t n = f.frames();
    std::vector<float> out(n, 0.0f);
    const auto lag = static_cast<std::size_t>(std::max(1, lag_frames));
    for (std::size_t i = lag; i < n; ++i)
        out[i] = std::max(0.0f, f.low_energy[i] - f.low_energy[i - lag]);
    normalise_mean(out);
    return out;
}

std::vector<float> combine_novelty(const OnsetFeatures& f, const NoveltyParams& p) {
    const std::size_t n = f.frames();
    std::vector<float> sum(n, 0.0f);
    std::vector<float> band(n);
    for (int b = 0; b < kBands; ++b) {
        for (std::size_t i = 0; i < n; ++i)
            band[i] = f.band_flux[i * kBands + static_cast<std::size_t>(b)];
        normalise_mean(band);
        for (std::size_t i = 0; i < n; ++i) sum[i] += band[i] / kBands;
    }
    const auto low = low_band_onset(f, p.low_onset_lag_frames);
    for (std::size_t i = 0; i < n; ++i) sum[i] += static_cast<float>(p.low_onset_weight) * low[i];
    // The first frames compare music with the zero padding before the file: not an onset.
    for (std::size_t i = 0; i < std::min<std::size_t>(n, static_cast<std::size_t>(p.edge_frames));
         ++i)
        sum[i] = 0;
    if (p.smooth_sd_s > 0) sum = gaussian_smooth(sum, p.smooth_sd_s * f.frame_rate_hz);
    auto out =
        detrend_rectify(sum, static_cast<int>(std::lround(p.detrend_window_s * f.frame_rate_hz)));
    normalise_mean(out);
    return out;
}

}  // namespace choreoseg::audio
