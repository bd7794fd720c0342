// SPDX-License-Identifier: GPL-3.0-or-later
#include "peak_envelope.h"

#include <algorithm>
#include <cmath>

namespace choreoseg::audio {

PeakEnvelopeMeter::PeakEnvelopeMeter(double step_s, int rate_hz) {
    frames_per_step_ = static_cast<std::size_t>(std::max(1L, std::lround(rate_hz * step_s)));
    // The true step: a whole number of frames (221 at 22.05 kHz is 10.02 ms, not 10).
    out_.step_s = static_cast<double>(frames_per_step_) / rate_hz;
}

void PeakEnvelopeMeter::push(const float* interleaved, std::size_t frames, std::size_t channels) {
    for (std::size_t i = 0; i < frames; ++i) {
        for (std::size_t c = 0; c < channels; ++c) peak_ = std::max(peak_, std::abs(interleaved[i * channels + c]));
        if (++filled_ == frames_per_step_) {
            out_.peaks.push_back(peak_);
            filled_ = 0;
            peak_ = 0.0f;
        }
    }
}

PeakEnvelope PeakEnvelopeMeter::finish() {
    if (filled_ > 0) out_.peaks.push_back(peak_);
    filled_ = 0;
    peak_ = 0.0f;
    return std::move(out_);
}

}  // namespace choreoseg::audio
