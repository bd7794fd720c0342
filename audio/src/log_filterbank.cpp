// SPDX-License-Identifier: GPL-3.0-or-later
#include "log_filterbank.h"

#include <algorithm>
#include <cmath>

namespace choreoseg::audio {

namespace {
double hz_to_mel(double hz) { return 2595.0 * std::log10(1.0 + hz / 700.0); }
double mel_to_hz(double mel) { return 700.0 * (std::pow(10.0, mel / 2595.0) - 1.0); }
}  // namespace

LogFilterbank::LogFilterbank(const LogFilterbankParams& params)
    : params_(params),
      spectrum_(params.frame_samples, params.hop_samples, FrameSpectrum::Gain::UnitSine) {
    const int bins = params_.frame_samples / 2 + 1;
    const double bin_hz = static_cast<double>(params_.sample_rate_hz) / params_.frame_samples;
    const double m_lo = hz_to_mel(params_.lo_hz), m_hi = hz_to_mel(params_.hi_hz);
    const int nb = params_.bands;
    for (int b = 0; b < nb; ++b) {
        // Band b spans mel points b .. b+2 with its peak at b+1.
        const double f0 = mel_to_hz(m_lo + (m_hi - m_lo) * b / (nb + 1));
        const double f1 = mel_to_hz(m_lo + (m_hi - m_lo) * (b + 1) / (nb + 1));
        const double f2 = mel_to_hz(m_lo + (m_hi - m_lo) * (b + 2) / (nb + 1));
        bool any = false;
        for (int k = 1; k < bins; ++k) {
            const double f = k * bin_hz;
            double w = 0;
            if (f > f0 && f <= f1) w = (f - f0) / (f1 - f0);
            else if (f > f1 && f < f2) w = (f2 - f) / (f2 - f1);
            if (w > 0) {
                taps_.push_back({k, b, static_cast<float>(w)});
                any = true;
            }
        }
        // A band narrower than a bin still reads the bin nearest its peak.
        if (!any) taps_.push_back({std::clamp(static_cast<int>(std::lround(f1 / bin_hz)), 1, bins - 1), b, 1.0f});
    }
    acc_.assign(static_cast<std::size_t>(nb), 0.0f);
    out_.bands = nb;
    out_.frame_rate_hz = static_cast<double>(params_.sample_rate_hz) / params_.hop_samples;
}

void LogFilterbank::push(const float* samples, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
        if (spectrum_.push(samples[i])) add_frame(spectrum_);
}

Spectrogram LogFilterbank::finish() {
    const std::vector<float> pad(static_cast<std::size_t>(params_.frame_samples / 2), 0.0f);
    push(pad.data(), pad.size());
    return std::move(out_);
}

Spectrogram LogFilterbank::take() { return std::move(out_); }

void LogFilterbank::add_frame(const FrameSpectrum& s) {
    std::fill(acc_.begin(), acc_.end(), 0.0f);
    for (const Tap& t : taps_)
        acc_[static_cast<std::size_t>(t.band)] +=
            t.weight * std::sqrt(s.power(static_cast<std::size_t>(t.bin)));
    const auto g = static_cast<float>(params_.log_gain);
    for (float a : acc_) out_.values.push_back(std::log1p(g * a));
}

}  // namespace choreoseg::audio
