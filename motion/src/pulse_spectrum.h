// SPDX-License-Identifier: GPL-3.0-or-later
// Fourier coefficients of a few body signals at any frequency: the motion grid's tempogram.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <vector>

namespace choreoseg::motion {

// Signals over the same frames, each standardised (zero mean, unit variance) so none
// dominates by its unit. Times are relative to the centre of the frames, so the phase of a
// coefficient refers to the middle of the take, where an error in the tempo moves it least.
class PulseSpectrum {
public:
    // frames [first, last] of every signal; fps > 0.
    PulseSpectrum(const std::vector<Eigen::VectorXd>& signals, Eigen::Index first, Eigen::Index last, double fps);

    std::size_t signal_count() const { return signals_.size(); }
    double centre_s() const { return centre_s_; }  // mocap time the phases refer to
    double duration_s() const { return static_cast<double>(length_) / fps_; }

    // (1/n) sum_t x(t) exp(-2 pi i f (t - centre)) of signal j, f in Hz.
    std::complex<double> coefficient(std::size_t j, double f_hz) const;
    // Mean over the signals of |coefficient|: how periodic the body is at f.
    double strength(double f_hz) const;
    // strength() at many frequencies in one pass over the frames (the frequencies in the inner
    // loop, every signal sharing one phasor per frequency): the coarse tempogram's cost.
    std::vector<double> strengths(const std::vector<double>& f_hz) const;

private:
    std::vector<Eigen::VectorXd> signals_;  // standardised, frames [first, last] only
    Eigen::Index length_ = 0;
    double fps_ = 1.0;
    double start_s_ = 0.0;  // mocap time of the first frame kept
    double centre_s_ = 0.0;
};

}  // namespace choreoseg::motion
