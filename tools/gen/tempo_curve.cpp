// SPDX-License-Identifier: GPL-3.0-or-later
#include "gen/tempo_curve.h"

#include <stdexcept>

namespace choreoseg::gen {

namespace {
// Fine enough that the midpoint rule's error on a linear ramp is negligible (< 1e-9 s).
constexpr double kIntegrationStepS = 1e-4;
}  // namespace

const char* tempo_kind_name(TempoKind k) {
    switch (k) {
        case TempoKind::constant:
            return "constant";
        case TempoKind::ramp:
            return "ramp";
        case TempoKind::step:
            return "step";
    }
    return "?";
}

TempoCurve TempoCurve::constant(double bpm) {
    TempoCurve c;
    c.bpm = c.bpm_end = bpm;
    return c;
}

TempoCurve TempoCurve::ramp(double bpm_from, double bpm_to, double start_s, double end_s) {
    if (end_s <= start_s) throw std::invalid_argument("tempo ramp must end after it starts");
    TempoCurve c;
    c.kind = TempoKind::ramp;
    c.bpm = bpm_from;
    c.bpm_end = bpm_to;
    c.change_start_s = start_s;
    c.change_end_s = end_s;
    return c;
}

TempoCurve TempoCurve::step(double bpm_before, double bpm_after, double at_s) {
    TempoCurve c;
    c.kind = TempoKind::step;
    c.bpm = bpm_before;
    c.bpm_end = bpm_after;
    c.change_start_s = c.change_end_s = at_s;
    return c;
}

double TempoCurve::bpm_at(double t_s) const {
    switch (kind) {
        case TempoKind::constant:
            return bpm;
        case TempoKind::step:
            return t_s < change_start_s ? bpm : bpm_end;
        case TempoKind::ramp:
            if (t_s <= change_start_s) return bpm;
            if (t_s >= change_end_s) return bpm_end;
            return bpm + (bpm_end - bpm) * (t_s - change_start_s) / (change_end_s - change_start_s);
    }
    return bpm;
}

std::vector<double> beat_times(const TempoCurve& tempo, double first_beat_s,
                               double last_beat_max_s) {
    if (tempo.bpm <= 0.0 || tempo.bpm_end <= 0.0)
        throw std::invalid_argument("tempo must be positive");
    std::vector<double> beats;
    if (first_beat_s > last_beat_max_s) return beats;
    beats.push_back(first_beat_s);
    if (tempo.kind == TempoKind::constant) {
        // Closed form: no accumulated rounding for the common case.
        const double period = 60.0 / tempo.bpm;
        for (int k = 1;; ++k) {
            const double t = first_beat_s + k * period;
            if (t > last_beat_max_s) break;
            beats.push_back(t);
        }
        return beats;
    }
    double t = first_beat_s;
    double phase = 0.0;  // beats elapsed since the last beat
    while (true) {
        const double h = kIntegrationStepS;
        const double rate = tempo.bpm_at(t + 0.5 * h) / 60.0;  // beats per second (midpoint)
        const double next_phase = phase + rate * h;
        if (next_phase >= 1.0) {
            const double t_beat = t + h * (1.0 - phase) / (next_phase - phase);
            if (t_beat > last_beat_max_s) break;
            beats.push_back(t_beat);
            // Restart exactly at the beat so the next interval is integrated from it.
            t = t_beat;
            phase = 0.0;
            continue;
        }
        t += h;
        phase = next_phase;
        if (t > last_beat_max_s) break;
    }
    return beats;
}

}  // namespace choreoseg::gen
