// SPDX-License-Identifier: GPL-3.0-or-later
// The waveform's peak envelope, measured on the decoded samples as they stream past, so a
// drawing of the song needs no decode of its own.
#pragma once

#include <cstddef>

#include "choreoseg/audio/analyze.h"

namespace choreoseg::audio {

// Takes interleaved frames at the file's own rate (before the mix to mono, so a channel
// that peaks alone still shows) and keeps the largest |sample| per step of whole frames.
class PeakEnvelopeMeter {
  public:
    // step_s > 0 and rate_hz >= 1; the step is rounded to whole frames (at least one).
    PeakEnvelopeMeter(double step_s, int rate_hz);
    void push(const float* interleaved, std::size_t frames, std::size_t channels);
    // The envelope so far, the last step partial when the frames ran out inside it.
    PeakEnvelope finish();

  private:
    std::size_t frames_per_step_ = 1;
    std::size_t filled_ = 0;  // frames in the current step
    float peak_ = 0.0f;
    PeakEnvelope out_;
};

}  // namespace choreoseg::audio
