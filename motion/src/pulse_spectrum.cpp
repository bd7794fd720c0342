// SPDX-License-Identifier: GPL-3.0-or-later
#include "pulse_spectrum.h"

#include <cmath>
#include <numbers>

namespace choreoseg::motion {

PulseSpectrum::PulseSpectrum(const std::vector<Eigen::VectorXd>& signals, Eigen::Index first, Eigen::Index last,
                             double fps)
    : length_(last - first + 1), fps_(fps) {
    start_s_ = static_cast<double>(first) / fps;
    centre_s_ = 0.5 * static_cast<double>(first + last) / fps;
    for (const auto& s : signals) {
        Eigen::VectorXd x = s.segment(first, length_);
        x.array() -= x.mean();
        const double sd = std::sqrt(x.squaredNorm() / static_cast<double>(length_));
        // A constant signal carries no rhythm: it stays zero and adds nothing.
        if (sd > 0.0) x /= sd;
        signals_.push_back(std::move(x));
    }
}

std::complex<double> PulseSpectrum::coefficient(std::size_t j, double f_hz) const {
    const double w = -2.0 * std::numbers::pi * f_hz;
    // A rotating phasor: one complex multiply per frame instead of a sine and a cosine.
    const std::complex<double> step = std::polar(1.0, w / fps_);
    std::complex<double> z = std::polar(1.0, w * (start_s_ - centre_s_));
    std::complex<double> sum = 0.0;
    const Eigen::VectorXd& x = signals_[j];
    for (Eigen::Index i = 0; i < length_; ++i) {
        sum += x[i] * z;
        z *= step;
    }
    return sum / static_cast<double>(length_);
}

double PulseSpectrum::strength(double f_hz) const {
    if (signals_.empty()) return 0.0;
    double s = 0.0;
    for (std::size_t j = 0; j < signals_.size(); ++j) s += std::abs(coefficient(j, f_hz));
    return s / static_cast<double>(signals_.size());
}

}  // namespace choreoseg::motion
