// SPDX-License-Identifier: GPL-3.0-or-later
#include "aubio_tracker.h"

#include <aubio/aubio.h>

#include <algorithm>
#include <stdexcept>

namespace choreoseg::audio {

AubioTracker::AubioTracker(const AubioTrackerParams& p) : p_(p) {
    tempo_ = new_aubio_tempo("default", static_cast<uint_t>(p_.window), static_cast<uint_t>(p_.hop),
                             static_cast<uint_t>(p_.sample_rate_hz));
    if (!tempo_) throw std::runtime_error("aubio: cannot create tempo tracker");
    in_ = new_fvec(static_cast<uint_t>(p_.hop));
    out_ = new_fvec(1);
}

AubioTracker::~AubioTracker() {
    del_aubio_tempo(static_cast<aubio_tempo_t*>(tempo_));
    del_fvec(static_cast<fvec_t*>(in_));
    del_fvec(static_cast<fvec_t*>(out_));
}

void AubioTracker::push(const float* samples, std::size_t n) {
    auto* in = static_cast<fvec_t*>(in_);
    auto* out = static_cast<fvec_t*>(out_);
    auto* tempo = static_cast<aubio_tempo_t*>(tempo_);
    for (std::size_t i = 0; i < n; ++i) {
        in->data[fill_++] = samples[i];
        if (fill_ < static_cast<std::size_t>(p_.hop)) continue;
        fill_ = 0;
        aubio_tempo_do(tempo, in, out);
        if (out->data[0] != 0) {
            const double t = aubio_tempo_get_last_s(tempo);
            if (t >= 0 && (beats_.empty() || t > beats_.back())) beats_.push_back(t);
            last_bpm_ = aubio_tempo_get_bpm(tempo);
            last_conf_ = aubio_tempo_get_confidence(tempo);
        }
    }
}

BeatGrid AubioTracker::finish() {
    BeatGrid g;
    g.meter = 4;
    g.beats = beats_;
    if (!beats_.empty() && last_bpm_ > 0) g.tempo = Tempo{last_bpm_, std::clamp(last_conf_, 0.0, 1.0)};
    assign_downbeats(g, 0);
    assign_eight_counts(g, 0);
    return g;
}

}  // namespace choreoseg::audio
