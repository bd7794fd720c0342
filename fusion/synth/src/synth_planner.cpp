// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/synth/synth_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

namespace choreoseg::fusion {

bool continues_take(const Primitive& from, const Primitive& to) {
    return from.dance == to.dance && to.start_beat == from.start_beat + from.beats;
}

JoinCost transition_cost(const Primitive& from, const Primitive& to, const PlannerParams& p) {
    JoinCost c;
    c.continues_take = continues_take(from, to);
    if (c.continues_take) c.continuation_h = p.continuation_penalty_h;
    c.pose_h = motion::pose_distance_h(from.end, to.start);
    c.velocity_h_per_beat = motion::velocity_mismatch_h_per_beat(from.end, to.start);
    c.transition = c.pose_h + p.velocity_weight_beats * c.velocity_h_per_beat;
    return c;
}

double off_beat_cost(const Primitive& p, const PlannerParams& params) {
    return params.off_beat_cost_h_per_beat * static_cast<double>(p.beats) * (1.0 - p.beat_alignment);
}

namespace {
constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

// fillable[n]: n beats can be tiled by the available primitive lengths.
std::vector<bool> fillable_lengths(const std::vector<Primitive>& prims, std::size_t max_beats) {
    std::vector<bool> ok(max_beats + 1, false);
    ok[0] = true;
    for (std::size_t n = 1; n <= max_beats; ++n)
        for (const auto& p : prims)
            if (p.beats <= n && ok[n - p.beats]) {
                ok[n] = true;
                break;
            }
    return ok;
}

std::size_t longest_slot(const std::vector<Slot>& slots) {
    std::size_t m = 0;
    for (const auto& s : slots) m = std::max(m, s.beats);
    return m;
}

void require_some_fillable(const std::vector<Primitive>& prims, const std::vector<Slot>& slots,
                           const std::vector<bool>& ok) {
    for (const auto& s : slots)
        if (ok[s.beats]) return;
    std::size_t shortest = kNone;
    for (const auto& p : prims) shortest = std::min(shortest, p.beats);
    throw PlanError("no slot can be filled: the shortest primitive lasts " + std::to_string(shortest) +
                    " beats and no combination of the primitives' lengths fills any slot (the longest is " +
                    std::to_string(longest_slot(slots)) + " beats)");
}

// A step of the programme: `prim` placed ending at global beat `end_beat`.
struct Node {
    double cost = 0.0;
    std::size_t prim = kNone;
    std::size_t parent = kNone;
    std::size_t first_beat = 0;
    std::size_t slot = 0;
};

bool used_recently(const std::vector<Node>& nodes, std::size_t at, std::size_t prim, std::size_t beat, double window,
                   const std::vector<Primitive>& prims) {
    for (std::size_t n = at; n != kNone; n = nodes[n].parent) {
        const Node& x = nodes[n];
        if (x.prim == kNone) break;
        if (static_cast<double>(x.first_beat + prims[x.prim].beats) + window <= static_cast<double>(beat)) break;
        if (x.prim == prim) return true;
    }
    return false;
}

SynthPlan trace(const std::vector<Node>& nodes, std::size_t last, const std::vector<Primitive>& prims,
                const std::vector<std::size_t>& held, const PlannerParams& params) {
    SynthPlan plan;
    for (std::size_t n = last; n != kNone && nodes[n].prim != kNone; n = nodes[n].parent)
        plan.pieces.push_back({nodes[n].slot, nodes[n].prim, nodes[n].first_beat, prims[nodes[n].prim].beats});
    std::reverse(plan.pieces.begin(), plan.pieces.end());
    plan.held_slots = held;
    for (std::size_t i = 0; i + 1 < plan.pieces.size(); ++i) {
        JoinCost c = transition_cost(prims[plan.pieces[i].primitive], prims[plan.pieces[i + 1].primitive], params);
        const std::size_t next = plan.pieces[i + 1].primitive, beat = plan.pieces[i + 1].first_beat;
        for (std::size_t k = 0; k <= i; ++k) {
            const auto& q = plan.pieces[i - k];
            if (static_cast<double>(q.first_beat + q.beats) + params.repeat_window_beats <= static_cast<double>(beat))
                break;
            if (q.primitive == next) {
                c.repeat_h = params.repeat_penalty_h;
                break;
            }
        }
        plan.joins.push_back(c);
    }
    return plan;
}
}  // namespace

namespace {

// barred[slot][take]: the take may place nothing in that slot (how max_take_share is held).
using Bars = std::vector<std::vector<bool>>;

bool barred_at(const Bars& barred, std::size_t slot, std::size_t take) {
    return slot < barred.size() && take < barred[slot].size() && barred[slot][take];
}

struct MatchResult {
    SynthPlan plan;
    double cost = std::numeric_limits<double>::infinity();  // infinite: the bars leave a slot unfillable
};

// The programme itself.
MatchResult plan_match_once(const std::vector<Primitive>& prims, const std::vector<Slot>& slots,
                            const PlannerParams& params, const Bars& barred) {
    const auto ok = fillable_lengths(prims, longest_slot(slots));
    require_some_fillable(prims, slots, ok);
    const std::size_t np = prims.size();
    std::vector<double> trans(np * np);
    for (std::size_t a = 0; a < np; ++a)
        for (std::size_t b = 0; b < np; ++b) {
            const JoinCost c = transition_cost(prims[a], prims[b], params);
            trans[a * np + b] = c.transition + c.continuation_h;
        }

    std::vector<double> unary(np);
    for (std::size_t q = 0; q < np; ++q) unary[q] = off_beat_cost(prims[q], params);
    std::vector<Node> nodes{Node{}};        // node 0: the start, nothing placed yet
    std::vector<std::size_t> frontier{0};   // best node per last primitive at the current slot edge
    std::vector<std::size_t> held;
    for (std::size_t si = 0; si < slots.size(); ++si) {
        const Slot& slot = slots[si];
        if (!ok[slot.beats]) {
            held.push_back(si);
            continue;
        }
        // at[k][p]: best node with primitive p ending k beats into the slot.
        std::vector<std::vector<std::size_t>> at(slot.beats + 1, std::vector<std::size_t>(np + 1, kNone));
        for (std::size_t n : frontier) at[0][nodes[n].prim == kNone ? np : nodes[n].prim] = n;
        for (std::size_t k = 0; k < slot.beats; ++k) {
            for (std::size_t last = 0; last <= np; ++last) {
                const std::size_t from = at[k][last];
                if (from == kNone) continue;
                const std::size_t beat = slot.first_beat + k;
                for (std::size_t q = 0; q < np; ++q) {
                    const std::size_t len = prims[q].beats;
                    if (len > slot.beats - k || !ok[slot.beats - k - len]) continue;
                    if (barred_at(barred, si, prims[q].dance)) continue;
                    double c = nodes[from].cost + (last == np ? 0.0 : trans[last * np + q]) + unary[q];
                    if (used_recently(nodes, from, q, beat, params.repeat_window_beats, prims))
                        c += params.repeat_penalty_h;
                    std::size_t& best = at[k + len][q];
                    if (best == kNone || c < nodes[best].cost) {
                        nodes.push_back({c, q, from, beat, si});
                        best = nodes.size() - 1;
                    }
                }
            }
        }
        frontier.clear();
        for (std::size_t q = 0; q < np; ++q)
            if (at[slot.beats][q] != kNone) frontier.push_back(at[slot.beats][q]);
        if (frontier.empty()) return {};  // the bars left this slot unfillable
    }
    std::size_t best = kNone;
    for (std::size_t n : frontier)
        if (best == kNone || nodes[n].cost < nodes[best].cost) best = n;
    return {trace(nodes, best, prims, held, params), nodes[best].cost};
}

}  // namespace

std::vector<double> take_shares(const SynthPlan& plan, const std::vector<Primitive>& prims, std::size_t dances) {
    std::vector<double> beats(dances, 0.0);
    double total = 0.0;
    for (const auto& p : plan.pieces) {
        const std::size_t d = prims[p.primitive].dance;
        if (d >= beats.size()) beats.resize(d + 1, 0.0);
        beats[d] += static_cast<double>(p.beats);
        total += static_cast<double>(p.beats);
    }
    if (total > 0.0)
        for (double& b : beats) b /= total;
    return beats;
}

SynthPlan plan_match(const std::vector<Primitive>& prims, const std::vector<Slot>& slots, const PlannerParams& params) {
    std::size_t dances = 0;
    for (const auto& p : prims) dances = std::max(dances, p.dance + 1);
    Bars barred(slots.size(), std::vector<bool>(dances, false));
    MatchResult current = plan_match_once(prims, slots, params, barred);
    if (dances < 2 || params.max_take_share >= 1.0) return current.plan;
    for (;;) {
        const auto shares = take_shares(current.plan, prims, dances);
        const auto over = static_cast<std::size_t>(std::max_element(shares.begin(), shares.end()) - shares.begin());
        if (shares[over] <= params.max_take_share + 1e-9) break;
        // Bar the over-share take from the slot whose loss raises the plan's cost least.
        std::set<std::size_t> used;
        for (const auto& piece : current.plan.pieces)
            if (prims[piece.primitive].dance == over) used.insert(piece.slot);
        MatchResult best;
        std::size_t best_slot = slots.size();
        for (std::size_t s : used) {
            barred[s][over] = true;
            MatchResult trial = plan_match_once(prims, slots, params, barred);
            barred[s][over] = false;
            if (trial.cost < best.cost) {
                best = std::move(trial);
                best_slot = s;
            }
        }
        if (best_slot == slots.size()) break;  // no slot can do without this take
        barred[best_slot][over] = true;
        current = std::move(best);
    }
    return current.plan;
}

SynthPlan plan_random(const std::vector<Primitive>& prims, const std::vector<Slot>& slots, std::uint64_t seed,
                      const PlannerParams& params) {
    const auto ok = fillable_lengths(prims, longest_slot(slots));
    require_some_fillable(prims, slots, ok);
    std::mt19937_64 rng(seed);  // the engine is specified exactly; only the draw below is ours
    std::vector<Node> nodes{Node{}};
    std::size_t last = 0;
    std::vector<std::size_t> held;
    for (std::size_t si = 0; si < slots.size(); ++si) {
        const Slot& slot = slots[si];
        if (!ok[slot.beats]) {
            held.push_back(si);
            continue;
        }
        for (std::size_t k = 0; k < slot.beats;) {
            std::vector<std::size_t> choices;
            for (std::size_t q = 0; q < prims.size(); ++q)
                if (prims[q].beats <= slot.beats - k && ok[slot.beats - k - prims[q].beats]) choices.push_back(q);
            const std::size_t q = choices[static_cast<std::size_t>(rng() % choices.size())];
            nodes.push_back({0.0, q, last, slot.first_beat + k, si});
            last = nodes.size() - 1;
            k += prims[q].beats;
        }
    }
    return trace(nodes, last, prims, held, params);
}

}  // namespace choreoseg::fusion
