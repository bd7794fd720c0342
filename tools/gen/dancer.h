// SPDX-License-Identifier: GPL-3.0-or-later
// The procedural dancer: turns a choreography and the beat times into a BVH take.
// Before the first beat and after the last the dancer stands still.
#pragma once

#include <vector>

#include "choreoseg/motion/bvh_document.h"
#include "gen/choreography.h"
#include "gen/footwork.h"

namespace choreoseg::gen {

struct DanceOptions {
    double fps = 60.0;
    double hips_height_cm = 91.0;   // a little below straight-legged (95): soft knees
    double bounce_cm = 1.5;         // the pelvis rises between beats and sinks onto each one
    double spine_bounce_deg = 3.0;  // a small forward lean with the same groove
    // Channel values are rounded to this many units (deg or cm): keeps the BVH small while
    // a planted foot still moves far less than a millimetre per second.
    double channel_quantum = 1e-4;
    FootworkParams feet;
};

struct DanceTake {
    motion::BvhDocument bvh;
    std::vector<Step> steps;
    // Per frame: are the arms mirror-symmetric by construction (idle or a symmetric phrase)?
    std::vector<bool> symmetric;
    // Per frame: index of the primitive in progress, or -1 before the first / after the last beat.
    std::vector<int> primitive;
};

// `beat_s`: mocap times of dance beats 0..total_beats. `duration_s`: length of the take
// (frames at i / fps for i = 0 .. floor(duration * fps)).
// Throws std::invalid_argument when fps is outside 30..120 or the beats do not fit.
DanceTake render_dance(const Choreography& c, const std::vector<double>& beat_s, double duration_s,
                       const DanceOptions& opt);

}  // namespace choreoseg::gen
