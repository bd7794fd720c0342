// SPDX-License-Identifier: GPL-3.0-or-later
// Slots from a grid, the dynamic programme against brute force, the random order.
#include <gtest/gtest.h>

#include <functional>
#include <set>

#include "choreoseg/synth/synth_planner.h"
#include "choreoseg/synth/synth_slots.h"

namespace choreoseg::fusion {
namespace {

audio::BeatGrid grid_of(std::size_t beats, double period = 0.5) {
    audio::ManualGridSpec spec;
    spec.bpm = 60.0 / period;
    spec.first_beat_s = 1.0;
    spec.end_s = 1.0 + (static_cast<double>(beats) + 0.5) * period;
    return audio::make_manual_grid(spec);
}

TEST(SynthSlots, EightCountsOfTheGridFromTheOffset) {
    const auto g = grid_of(32);
    auto slots = slots_from_grid(g, 0.0);
    ASSERT_EQ(slots.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(slots[i].first_beat, 8 * i);
        EXPECT_EQ(slots[i].beats, 8u);
        EXPECT_TRUE(slots[i].eight_count);
    }
    EXPECT_DOUBLE_EQ(slots[1].start_s, 5.0);
    // Starting mid-8-count: a 6-beat pickup, then whole 8-counts.
    slots = slots_from_grid(g, 2.0);
    ASSERT_EQ(slots.size(), 4u);
    EXPECT_EQ(slots[0].first_beat, 2u);
    EXPECT_EQ(slots[0].beats, 6u);
    EXPECT_FALSE(slots[0].eight_count);
    EXPECT_TRUE(slots_from_grid(audio::BeatGrid{}, 0.0).empty());
}

// Primitives with one-joint postures: start and end positions along x (body heights).
std::vector<Primitive> toy_library(const std::vector<std::tuple<std::size_t, double, double>>& spec) {
    std::vector<Primitive> out;
    for (const auto& [beats, start_x, end_x] : spec) {
        Primitive p;
        p.id = out.size();
        p.beats = beats;
        p.start.positions = Eigen::MatrixX3d::Zero(1, 3);
        p.end.positions = Eigen::MatrixX3d::Zero(1, 3);
        p.start.velocities = Eigen::MatrixX3d::Zero(1, 3);
        p.end.velocities = Eigen::MatrixX3d::Zero(1, 3);
        p.start.positions(0, 0) = start_x;
        p.end.positions(0, 0) = end_x;
        out.push_back(std::move(p));
    }
    return out;
}

double total(const SynthPlan& plan) {
    double c = 0.0;
    for (const auto& j : plan.joins) c += j.cost();
    return c;
}

void expect_fills_every_slot(const SynthPlan& plan, const std::vector<Slot>& slots) {
    std::vector<std::size_t> filled(slots.size(), 0);
    std::size_t beat = 0;
    for (const auto& p : plan.pieces) {
        EXPECT_GE(p.first_beat, beat) << "pieces overlap";
        EXPECT_GE(p.first_beat, slots[p.slot].first_beat);
        EXPECT_LE(p.first_beat + p.beats, slots[p.slot].first_beat + slots[p.slot].beats);
        filled[p.slot] += p.beats;
        beat = p.first_beat + p.beats;
    }
    for (std::size_t s = 0; s < slots.size(); ++s) EXPECT_EQ(filled[s], slots[s].beats) << "slot " << s;
}

TEST(PlanMatch, FindsTheCheapestFillingThatBruteForceFinds) {
    const auto prims = toy_library({{2, 0.0, 0.3}, {2, 0.3, 0.9}, {4, 0.9, 0.1}, {4, 0.1, 0.0}, {6, 0.5, 0.5}, {2, 0.6, 0.2}});
    const auto slots = slots_from_grid(grid_of(16), 0.0);
    PlannerParams params;
    params.repeat_penalty_h = 0.0;  // brute force below knows only transition costs
    const SynthPlan plan = plan_match(prims, slots, params);
    expect_fills_every_slot(plan, slots);

    // Every sequence of primitives whose lengths tile each 8-count.
    double best = INFINITY;
    std::vector<std::size_t> seq;
    std::function<void(std::size_t, std::size_t)> search = [&](std::size_t slot, std::size_t used) {
        if (slot == slots.size()) {
            double c = 0.0;
            for (std::size_t i = 0; i + 1 < seq.size(); ++i) {
                const double d = prims[seq[i]].end.positions(0, 0) - prims[seq[i + 1]].start.positions(0, 0);
                c += std::fabs(d);
            }
            best = std::min(best, c);
            return;
        }
        if (used == slots[slot].beats) return search(slot + 1, 0);
        for (std::size_t q = 0; q < prims.size(); ++q) {
            if (used + prims[q].beats > slots[slot].beats) continue;
            seq.push_back(q);
            search(slot, used + prims[q].beats);
            seq.pop_back();
        }
    };
    search(0, 0);
    EXPECT_NEAR(total(plan), best, 1e-12);
    EXPECT_NEAR(best, 0.0, 1e-12);  // 0 -> 1 -> 2 -> 3 and 3 -> 0 chain perfectly
}

TEST(PlanMatch, TheRepeatPenaltyBuysVariety) {
    // Primitive 0 joins itself perfectly; 1 and 2 join each other at a small cost.
    const auto prims = toy_library({{8, 0.0, 0.0}, {8, 0.5, 0.55}, {8, 0.55, 0.5}});
    const auto slots = slots_from_grid(grid_of(32), 0.0);
    PlannerParams none;
    none.repeat_penalty_h = 0.0;
    std::set<std::size_t> used;
    for (const auto& p : plan_match(prims, slots, none).pieces) used.insert(p.primitive);
    EXPECT_EQ(used, std::set<std::size_t>{0});
    PlannerParams some;
    some.repeat_penalty_h = 0.2;
    some.repeat_window_beats = 8.0;  // only the immediately previous piece is too soon
    const SynthPlan varied = plan_match(prims, slots, some);
    for (std::size_t i = 0; i + 1 < varied.pieces.size(); ++i)
        EXPECT_NE(varied.pieces[i].primitive, varied.pieces[i + 1].primitive);
    EXPECT_EQ(varied.joins.size(), 3u);
}

TEST(PlanRandom, IsReproducibleFromItsSeedAndFillsEverySlot) {
    const auto prims = toy_library({{2, 0, 0}, {4, 0, 0}, {6, 0, 0}, {2, 1, 1}, {4, 1, 1}});
    const auto slots = slots_from_grid(grid_of(64), 0.0);
    const SynthPlan a = plan_random(prims, slots, 7), b = plan_random(prims, slots, 7), c = plan_random(prims, slots, 8);
    expect_fills_every_slot(a, slots);
    ASSERT_EQ(a.pieces.size(), b.pieces.size());
    bool differs = a.pieces.size() != c.pieces.size();
    for (std::size_t i = 0; i < a.pieces.size(); ++i) {
        EXPECT_EQ(a.pieces[i].primitive, b.pieces[i].primitive);
        if (!differs && a.pieces[i].primitive != c.pieces[i].primitive) differs = true;
    }
    EXPECT_TRUE(differs) << "seeds 7 and 8 gave the same plan";
}

TEST(Planner, UnfillableSlotsAreHeldAndNoFillableSlotIsAnError) {
    const auto prims = toy_library({{3, 0, 0}});
    // 3 beats cannot tile 8: every slot of a 16-beat grid is unfillable.
    const auto slots = slots_from_grid(grid_of(16), 0.0);
    EXPECT_THROW(plan_match(prims, slots, {}), PlanError);
    EXPECT_THROW(plan_random(prims, slots, 1, {}), PlanError);
    // A 6-beat pickup (from beat 2) is fillable by 3 + 3; the 8-count after it is held.
    const auto some = slots_from_grid(grid_of(16), 2.0);
    const SynthPlan plan = plan_match(prims, some, {});
    EXPECT_EQ(plan.pieces.size(), 2u);
    EXPECT_EQ(plan.held_slots, (std::vector<std::size_t>{1}));
}

// Two takes: take 0's primitives join each other perfectly, take 1's sit 0.3 body heights away.
std::vector<Primitive> two_takes() {
    auto prims = toy_library({{8, 0, 0}, {8, 0, 0}, {8, 0, 0}, {8, 0, 0},
                              {8, 0.3, 0.3}, {8, 0.3, 0.3}, {8, 0.3, 0.3}, {8, 0.3, 0.3}});
    for (std::size_t i = 0; i < prims.size(); ++i) {
        prims[i].dance = i < 4 ? 0 : 1;
        prims[i].start_beat = 100 * i;  // no two follow each other in their take
    }
    return prims;
}

TEST(Planner, NoTakeSuppliesMoreThanItsShareOfTheDance) {
    const auto prims = two_takes();
    const auto slots = slots_from_grid(grid_of(64), 0.0);
    PlannerParams uncapped;
    uncapped.max_take_share = 1.0;
    const auto free = take_shares(plan_match(prims, slots, uncapped), prims, 2);
    EXPECT_DOUBLE_EQ(free[0], 1.0) << "without the cap the smoother take fills the dance";
    const SynthPlan capped = plan_match(prims, slots, {});
    const auto shares = take_shares(capped, prims, 2);
    EXPECT_LE(shares[0], PlannerParams{}.max_take_share + 1e-9);
    EXPECT_LE(shares[1], PlannerParams{}.max_take_share + 1e-9);
    EXPECT_NEAR(shares[0] + shares[1], 1.0, 1e-12);
    std::size_t beats = 0;
    for (const auto& p : capped.pieces) beats += p.beats;
    EXPECT_EQ(beats, 64u) << "the cap changes which primitives, never how much is danced";
}

TEST(Planner, OneTakeIsNotCapped) {
    auto prims = two_takes();
    prims.resize(4);
    const auto shares = take_shares(plan_match(prims, slots_from_grid(grid_of(32), 0.0), {}), prims, 1);
    EXPECT_DOUBLE_EQ(shares[0], 1.0);
}

}  // namespace
}  // namespace choreoseg::fusion
