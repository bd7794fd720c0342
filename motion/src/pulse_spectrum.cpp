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

std::vector<double> PulseSpectrum::strengths(const std::vector<double>& f_hz) const {
    const std::size_t nf = f_hz.size(), ns = signals_.size();
    std::vector<double> zr(nf), zi(nf), cr(nf), ci(nf), sr(nf * ns, 0.0), si(nf * ns, 0.0);
    for (std::size_t k = 0; k < nf; ++k) {
        const double w = -2.0 * std::numbers::pi * f_hz[k];
        const std::complex<double> z0 = std::polar(1.0, w * (start_s_ - centre_s_)), c = std::polar(1.0, w / fps_);
        zr[k] = z0.real();
        zi[k] = z0.imag();
        cr[k] = c.real();
        ci[k] = c.imag();
    }
    for (Eigen::Index i = 0; i < length_; ++i) {
        for (std::size_t j = 0; j < ns; ++j) {
            const double x = signals_[j][i];
            double* r = sr.data() + j * nf;
            double* m = si.data() + j * nf;
            for (std::size_t k = 0; k < nf; ++k) {
                r[k] += x * zr[k];
                m[k] += x * zi[k];
            }
        }
        for (std::size_t k = 0; k < nf; ++k) {
            const double a = zr[k] * cr[k] - zi[k] * ci[k];
            zi[k] = zr[k] * ci[k] + zi[k] * cr[k];
            zr[k] = a;
        }
    }
    std::vector<double> out(nf, 0.0);
    if (ns == 0) return out;
    const double norm = 1.0 / (static_cast<double>(length_) * static_cast<double>(ns));
    for (std::size_t j = 0; j < ns; ++j)
        for (std::size_t k = 0; k < nf; ++k) out[k] += std::hypot(sr[j * nf + k], si[j * nf + k]) * norm;
    return out;
}

}  // namespace choreoseg::motion
