// SPDX-License-Identifier: GPL-3.0-or-later
// The reference: aubio's own tempo tracker, run the way `aubiotrack` runs it.
#pragma once

#include <cstddef>
#include <vector>

#include "choreoseg/core/beat_grid.h"

namespace choreoseg::audio {

struct AubioTrackerParams {
    int sample_rate_hz = 44100;  // aubio's defaults are tuned for 44.1 kHz (16 kHz halves its F)
    int window = 1024;           // aubiotrack's default buffer size
    int hop = 512;               // aubiotrack's default hop size
};

// Feeds mono samples at params.sample_rate_hz; collects aubio's beats and tempo.
class AubioTracker {
  public:
    explicit AubioTracker(const AubioTrackerParams& p = {});
    ~AubioTracker();
    AubioTracker(const AubioTracker&) = delete;
    AubioTracker& operator=(const AubioTracker&) = delete;
    void push(const float* samples, std::size_t n);
    // aubio has no downbeats: the grid's bars start at its first beat, every 4 beats.
    BeatGrid finish();

  private:
    AubioTrackerParams p_;
    void* tempo_ = nullptr;  // aubio_tempo_t*
    void* in_ = nullptr;     // fvec_t*
    void* out_ = nullptr;    // fvec_t*
    std::size_t fill_ = 0;
    std::vector<double> beats_;
    double last_bpm_ = 0, last_conf_ = 0;
};

}  // namespace choreoseg::audio
