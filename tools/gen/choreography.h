// SPDX-License-Identifier: GPL-3.0-or-later
// A choreography on the 8-count grid: a sequence of primitives (arm phrase + footwork),
// each a whole number of beats, tiling the 8-counts so every 8-count start is a boundary.
// Every boundary records why a segmenter should find it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace choreoseg::gen {

enum class ArmPhrase {
    rest,            // arms hang, still
    sym_raise,       // both arms rise sideways and fall (4-beat cycle)
    sym_pump,        // both elbows pump forward-up (2-beat cycle)
    sym_reach,       // both arms reach forward (4-beat cycle)
    left_raise,      // left arm only; right rests
    right_pump,      // right arm only; left rests
    contrast,        // left raises while right pumps: opposing actions
    alternate_pump,  // one arm at a time: left in the first half of each 4-beat cycle, right in the
                     // second
};
const char* arm_phrase_name(ArmPhrase a);
bool is_symmetric(ArmPhrase a);

// Beats between consecutive footfalls (feet alternate); 0 = both feet stay planted.
using StepIntervalBeats = int;

struct Primitive {
    int start_beat = 0;  // index of the dance beat it starts on (0 = the first beat)
    int beats = 8;
    ArmPhrase arms = ArmPhrase::rest;
    StepIntervalBeats step_interval = 0;
};

struct Boundary {
    int beat = 0;
    bool eight_count = false;
    bool symmetry = false;  // arm symmetry state switches here
    bool footstep = false;  // the footstep interval changes here
    std::vector<std::string> sources() const;
};

struct Choreography {
    std::vector<Primitive> primitives;  // contiguous, from beat 0 to total_beats
    int total_beats = 0;
    // Primitive starts with their reasons; the first primitive's start (beat 0) is an
    // 8-count start, and the end of the dance (total_beats, where the dancer stops) is one too.
    std::vector<Boundary> boundaries() const;
};

struct ChoreographyOptions {
    int eight_counts = 8;
    std::uint64_t seed = 1;
};

// A varied choreography: each 8-count split into primitives of 2, 4, 6 or 8 beats, with
// every inner boundary changing the arm symmetry and/or the step interval, and (whatever
// the seed) at least one symmetric and one asymmetric phrase, steps every beat and every
// two beats, a change of step interval inside an 8-count, and a phrase of 2 or 6 beats.
Choreography make_choreography(const ChoreographyOptions& opt);

// Throws std::logic_error if primitives do not tile [0, total_beats), an 8-count start
// falls inside a primitive, or a boundary has no reason.
void validate(const Choreography& c);

}  // namespace choreoseg::gen
