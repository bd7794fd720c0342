// SPDX-License-Identifier: GPL-3.0-or-later
// Tempo as a function of time, and the exact beat list it implies. Music is rendered from
// the beat list, so the truth of a ramp or a step is exact by construction.
#pragma once

#include <string>
#include <vector>

namespace choreoseg::gen {

enum class TempoKind { constant, ramp, step };

const char* tempo_kind_name(TempoKind k);

struct TempoCurve {
    TempoKind kind = TempoKind::constant;
    double bpm = 120.0;  // constant tempo, or the tempo before the change
    double bpm_end =
        120.0;  // ramp: tempo reached at change_end_s; step: tempo after change_start_s
    double change_start_s = 0.0;  // ramp start / step time (audio time)
    double change_end_s = 0.0;    // ramp end (ignored for a step)

    static TempoCurve constant(double bpm);
    static TempoCurve ramp(double bpm_from, double bpm_to, double start_s, double end_s);
    static TempoCurve step(double bpm_before, double bpm_after, double at_s);

    // Instantaneous tempo (beats per minute) at audio time t.
    double bpm_at(double t_s) const;
};

// Beat times from first_beat_s while <= last_beat_max_s: beat k+1 lies where the integral of
// bpm_at/60 from beat k reaches one. Integrated numerically with a step of integration_step_s
// and linear interpolation at the crossing, so errors are far below a microsecond.
std::vector<double> beat_times(const TempoCurve& tempo, double first_beat_s,
                               double last_beat_max_s);

}  // namespace choreoseg::gen
