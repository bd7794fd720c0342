// SPDX-License-Identifier: GPL-3.0-or-later
// Choosing which primitive fills which beats of a new song: the paper's random order
// (section 5.2, reproducible from a seed), or a dynamic programme that fills every slot
// exactly with primitives by beat length and minimises what the joins cost.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "choreoseg/synth/primitive_library.h"
#include "choreoseg/synth/synth_slots.h"

namespace choreoseg::fusion {

struct PlannerParams {
    // A velocity mismatch (body heights per beat) costs as much as a pose distance (body
    // heights) this many beats times it: how far the bodies drift apart in the quarter beat a
    // join takes to blend (the default blend is half a beat, centred on the join).
    double velocity_weight_beats = 0.25;
    // Cost (body heights) of using a primitive again within repeat_window_beats: about the
    // pose distance of an unrelated pair of primitives, so a repeat wins only over a clearly
    // worse join (0.15 h = 25 cm at the sample's 166 cm dancer).
    double repeat_penalty_h = 0.15;
    // "Too soon" for a repeat: four 8-counts, a verse's worth of beats.
    double repeat_window_beats = 32.0;
    // Cost per beat of a primitive's motion stopping off its beats: weight x beats x
    // (1 - its own beat alignment). Retiming keeps a primitive's accents where they were
    // relative to its beats, so choosing on-beat primitives is how a plan moves on the beat.
    // 0.02 h per beat: a wholly off-beat 8-count costs 0.16 h, the pose distance of a random
    // join on Perfume. Chosen on the sample and Perfume: at 0.01 a six-take Perfume library
    // drifted to slow, off-beat primitives (beat alignment 0.18); 0.03 nearly doubled the
    // largest joint step at a join for +0.05 alignment.
    double off_beat_cost_h_per_beat = 0.02;
    // Cost of a join that replays the take: the next primitive is the one that followed the
    // previous in its own take. Free, the cheapest plan on a library of one choreography is
    // that choreography replayed (Perfume: 38 of 38 joins); at 0.05 h (8 cm of pose
    // difference) the planner takes a new transition whenever one is nearly as smooth.
    // 1 h forbids replays in practice.
    double continuation_penalty_h = 0.05;
    // Largest share (0-1) of the placed beats one take may supply, when the library holds
    // several: the cheapest plan otherwise replays one dancer (Perfume: 10 of 12 joins
    // replayed a take), which is no new dance. Half keeps every plan from at least two takes
    // while leaving the joins free to choose. 1 = no cap. With one take there is nothing to mix.
    double max_take_share = 0.5;
};


// True when `to` followed `from` in the same take.
bool continues_take(const Primitive& from, const Primitive& to);

// What one join costs: cost = pose_h + velocity_weight_beats * velocity_h_per_beat, plus
// repeat_h when the next primitive was used within the repeat window.
struct JoinCost {
    double pose_h = 0.0;
    double velocity_h_per_beat = 0.0;
    double transition = 0.0;  // pose_h + velocity_weight_beats * velocity_h_per_beat
    double repeat_h = 0.0;
    double continuation_h = 0.0;  // the continuation penalty, when the join replays the take
    bool continues_take = false;
    double cost() const { return transition + repeat_h + continuation_h; }
};

JoinCost transition_cost(const Primitive& from, const Primitive& to, const PlannerParams& params);

struct PlacedPrimitive {
    std::size_t slot = 0;
    std::size_t primitive = 0;
    std::size_t first_beat = 0;  // target grid beat index it starts on
    std::size_t beats = 0;
};

struct SynthPlan {
    std::vector<PlacedPrimitive> pieces;  // in time order
    std::vector<JoinCost> joins;          // joins[i] is between pieces[i] and pieces[i + 1]
    std::vector<std::size_t> held_slots;  // slots no combination of lengths fills: the dancer holds
};

// Beats of the plan each take (by dance index) supplies, over all placed beats.
std::vector<double> take_shares(const SynthPlan& plan, const std::vector<Primitive>& primitives,
                                std::size_t dances);

// No slot can be filled by any combination of the library's primitive lengths.
class PlanError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The unary part of the plan's cost: what placing `p` costs whatever it joins.
double off_beat_cost(const Primitive& p, const PlannerParams& params);

// Minimum total join cost (plus off-beat cost) over every way of filling each fillable slot exactly. The repeat
// penalty is judged on each state's best path, so the programme is exact for the transition
// costs and greedy for the repeat rule. With several takes and a take over max_take_share,
// that take is barred from one more slot at a time (the slot whose loss costs least) and the
// programme runs again, until every take is within its share or no slot can be given up.
// Throws PlanError when no slot is fillable.
SynthPlan plan_match(const std::vector<Primitive>& primitives, const std::vector<Slot>& slots,
                     const PlannerParams& params = {});

// Each slot filled left to right by primitives drawn uniformly among those that still let
// the slot be filled exactly; the same seed gives the same plan on every platform.
SynthPlan plan_random(const std::vector<Primitive>& primitives, const std::vector<Slot>& slots, std::uint64_t seed,
                      const PlannerParams& params = {});

}  // namespace choreoseg::fusion
