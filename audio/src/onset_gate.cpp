// SPDX-License-Identifier: GPL-3.0-or-later
#include "onset_gate.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace choreoseg::audio {

namespace {
double percentile(std::vector<double>& x, double pct) {
    const auto k = static_cast<std::size_t>(
        std::clamp(std::lround(pct / 100.0 * static_cast<double>(x.size() - 1)), 0L,
                   static_cast<long>(x.size()) - 1));
    std::nth_element(x.begin(), x.begin() + static_cast<long>(k), x.end());
    return x[k];
}
}  // namespace

OnsetGateStats onset_gate_stats(const OnsetFeatures& f, const OnsetGateParams& p) {
    OnsetGateStats s;
    const std::size_t n = f.frames();
    if (n == 0) return s;
    const float loud = *std::max_element(f.frame_energy.begin(), f.frame_energy.end());
    const double floor_e = loud * std::pow(10.0, p.silence_db / 10.0);
    std::vector<double> flux;
    for (std::size_t t = 0; t < n; ++t) {
        if (f.frame_energy[t] <= floor_e) continue;
        double sum = 0;
        for (int b = 0; b < kBands; ++b) sum += f.band_flux[t * kBands + static_cast<std::size_t>(b)];
        flux.push_back(sum);
    }
    if (flux.empty()) return s;
    const double median = percentile(flux, 50.0);
    s.onset_flux = percentile(flux, p.high_percentile);
    s.flux_peakiness = median * kMaxPeakiness > s.onset_flux ? s.onset_flux / median : kMaxPeakiness;
    return s;
}

}  // namespace choreoseg::audio
