// SPDX-License-Identifier: GPL-3.0-or-later
#include "aubio_tracker.h"

#include <aubio/aubio.h>
#include <dlfcn.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace choreoseg::audio {

namespace {
// libaubio links FFmpeg and ~130 further libraries; loading them costs ~0.1 s per process,
// two thirds of the speed budget of `choreoseg beats`. So aubio is opened only when the
// reference tracker is asked for.
struct AubioApi {
    decltype(&new_aubio_tempo) new_tempo = nullptr;
    decltype(&del_aubio_tempo) del_tempo = nullptr;
    decltype(&aubio_tempo_do) tempo_do = nullptr;
    decltype(&aubio_tempo_get_last_s) get_last_s = nullptr;
    decltype(&aubio_tempo_get_bpm) get_bpm = nullptr;
    decltype(&aubio_tempo_get_confidence) get_confidence = nullptr;
    decltype(&new_fvec) new_vec = nullptr;
    decltype(&del_fvec) del_vec = nullptr;
};

template <class F>
void bind(void* lib, F& f, const char* name) {
    f = reinterpret_cast<F>(dlsym(lib, name));
    if (!f) throw std::runtime_error(std::string("aubio tracker: libaubio lacks ") + name);
}

const AubioApi& aubio_api() {
    static const AubioApi api = [] {
        void* lib = dlopen("libaubio.so.5", RTLD_NOW | RTLD_LOCAL);
        if (!lib)
            throw std::runtime_error(std::string("aubio tracker: cannot load libaubio.so.5: ") +
                                     dlerror());
        AubioApi a;
        bind(lib, a.new_tempo, "new_aubio_tempo");
        bind(lib, a.del_tempo, "del_aubio_tempo");
        bind(lib, a.tempo_do, "aubio_tempo_do");
        bind(lib, a.get_last_s, "aubio_tempo_get_last_s");
        bind(lib, a.get_bpm, "aubio_tempo_get_bpm");
        bind(lib, a.get_confidence, "aubio_tempo_get_confidence");
        bind(lib, a.new_vec, "new_fvec");
        bind(lib, a.del_vec, "del_fvec");
        return a;  // the library stays loaded for the life of the process
    }();
    return api;
}
}  // namespace

AubioTracker::AubioTracker(const AubioTrackerParams& p) : p_(p) {
    const auto& api = aubio_api();
    tempo_ = api.new_tempo("default", static_cast<uint_t>(p_.window), static_cast<uint_t>(p_.hop),
                           static_cast<uint_t>(p_.sample_rate_hz));
    if (!tempo_) throw std::runtime_error("aubio: cannot create tempo tracker");
    in_ = api.new_vec(static_cast<uint_t>(p_.hop));
    out_ = api.new_vec(1);
}

AubioTracker::~AubioTracker() {
    const auto& api = aubio_api();
    api.del_tempo(static_cast<aubio_tempo_t*>(tempo_));
    api.del_vec(static_cast<fvec_t*>(in_));
    api.del_vec(static_cast<fvec_t*>(out_));
}

void AubioTracker::push(const float* samples, std::size_t n) {
    auto* in = static_cast<fvec_t*>(in_);
    auto* out = static_cast<fvec_t*>(out_);
    auto* tempo = static_cast<aubio_tempo_t*>(tempo_);
    const auto& api = aubio_api();
    for (std::size_t i = 0; i < n; ++i) {
        in->data[fill_++] = samples[i];
        if (fill_ < static_cast<std::size_t>(p_.hop)) continue;
        fill_ = 0;
        api.tempo_do(tempo, in, out);
        if (out->data[0] != 0) {
            const double t = api.get_last_s(tempo);
            if (t >= 0 && (beats_.empty() || t > beats_.back())) beats_.push_back(t);
            last_bpm_ = api.get_bpm(tempo);
            last_conf_ = api.get_confidence(tempo);
        }
    }
}

BeatGrid AubioTracker::finish() {
    BeatGrid g;
    g.meter = 4;
    g.beats = beats_;
    if (!beats_.empty() && last_bpm_ > 0)
        g.tempo = Tempo{last_bpm_, std::clamp(last_conf_, 0.0, 1.0)};
    assign_downbeats(g, 0);
    assign_eight_counts(g, 0);
    return g;
}

}  // namespace choreoseg::audio
