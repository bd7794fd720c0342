// SPDX-License-Identifier: GPL-3.0-or-later
#include "synth_plan_json.h"

#include <algorithm>
#include <cstdio>

namespace choreoseg::cli {

using nlohmann::json;

json quality_to_json(const fusion::SynthQuality& q) {
    return {{"beat_alignment", q.beat_alignment},
            {"motion_beats", q.motion_beats},
            {"music_beats", q.music_beats},
            {"median_frame_motion", q.median_frame_motion},
            {"max_join_step", q.max_join_step},
            {"max_join_step_ratio", q.max_join_step_ratio},
            {"max_join_jump", q.max_join_jump},
            {"max_join_jump_ratio", q.max_join_jump_ratio},
            {"foot_sliding_per_s", q.foot_sliding_per_s},
            {"foot_sliding_h_per_s", q.foot_sliding_h_per_s},
            {"library_foot_sliding_h_per_s", q.library_foot_sliding_h_per_s},
            {"mean_join_cost_h", q.mean_join_cost},
            {"mean_join_pose_h", q.mean_join_pose_h},
            {"repeats", q.repeats},
            {"continuations", q.continuations}};
}

json synth_report_to_json(const SynthReport& r) {
    const auto& lib = *r.lib;
    const auto& plan = *r.plan;
    const auto& grid = *r.grid;
    json j;
    j["library"] = {{"path", r.library}, {"primitives", lib.primitives.size()}};
    json dances = json::array();
    for (const auto& d : lib.dances)
        dances.push_back({{"bvh", d.source.bvh_path},
                          {"segments", d.source.segments_path},
                          {"frames", d.motion.frame_count()},
                          {"fps", d.motion.fps}});
    j["library"]["dances"] = dances;
    // How much of the new dance each take supplies, by placed beats.
    const auto shares = fusion::take_shares(plan, lib.primitives, lib.dances.size());
    json share_list = json::array();
    for (std::size_t d = 0; d < lib.dances.size(); ++d)
        share_list.push_back({{"dance", d}, {"bvh", lib.dances[d].source.bvh_path}, {"share", shares[d]}});
    j["take_shares"] = share_list;
    json prims = json::array();
    for (const auto& p : lib.primitives) {
        const auto& d = lib.dances[p.dance].source;
        prims.push_back({{"id", p.id},
                         {"dance", p.dance},
                         {"segment", p.segment},
                         {"label", d.segments[p.segment].label},
                         {"start_beat", p.start_beat},
                         {"beats", p.beats},
                         {"start_s", p.beat_times_s.front()},
                         {"end_s", p.beat_times_s.back()},
                         {"beat_alignment", p.beat_alignment},
                         {"mean_joint_speed_h_per_s", p.mean_joint_speed_h_per_s}});
    }
    j["library"]["primitive_list"] = prims;
    j["target"] = r.target;
    j["order"] = r.order;
    j["seed"] = r.seed;
    j["parameters"] = r.parameters;
    j["output"] = {{"fps", lib.fps},
                   {"frames", r.dance->bvh.frames.rows()},
                   {"start_s", r.dance->start_s},
                   {"dance_start_s", r.dance->dance_start_s},
                   {"dance_end_s", r.dance->dance_end_s}};
    json slots = json::array();
    for (std::size_t i = 0; i < r.slots->size(); ++i) {
        const auto& s = (*r.slots)[i];
        const bool held = std::find(plan.held_slots.begin(), plan.held_slots.end(), i) != plan.held_slots.end();
        json pieces = json::array();
        for (std::size_t k = 0; k < plan.pieces.size(); ++k)
            if (plan.pieces[k].slot == i) pieces.push_back(k);
        slots.push_back({{"first_beat", s.first_beat},
                         {"beats", s.beats},
                         {"start_s", s.start_s},
                         {"end_s", s.end_s},
                         {"eight_count", s.eight_count},
                         {"held", held},
                         {"pieces", pieces}});
    }
    j["slots"] = slots;
    json pieces = json::array();
    for (const auto& pp : plan.pieces) {
        const auto& prim = lib.primitives[pp.primitive];
        const auto& d = lib.dances[prim.dance];
        pieces.push_back({{"slot", pp.slot},
                          {"first_beat", pp.first_beat},
                          {"beats", pp.beats},
                          {"start_s", grid.beats[pp.first_beat]},
                          {"end_s", grid.beats[pp.first_beat + pp.beats]},
                          {"primitive",
                           {{"id", prim.id},
                            {"bvh", d.source.bvh_path},
                            {"segments", d.source.segments_path},
                            {"segment", prim.segment},
                            {"label", d.source.segments[prim.segment].label},
                            {"start_beat", prim.start_beat},
                            {"beat_alignment", prim.beat_alignment},
                            {"mean_joint_speed_h_per_s", prim.mean_joint_speed_h_per_s},
                            {"start_s", prim.beat_times_s.front()},
                            {"end_s", prim.beat_times_s.back()}}}});
    }
    j["pieces"] = pieces;
    json joins = json::array();
    for (std::size_t i = 0; i < plan.joins.size(); ++i) {
        const auto& c = plan.joins[i];
        const double jump = i < r.quality->join_jumps.size() ? r.quality->join_jumps[i] : 0.0;
        const double step = i < r.quality->join_steps.size() ? r.quality->join_steps[i] : 0.0;
        const double med = r.quality->median_frame_motion;
        joins.push_back({{"time_s", r.dance->join_times_s[i]},
                         {"from_piece", i},
                         {"to_piece", i + 1},
                         {"pose_h", c.pose_h},
                         {"velocity_h_per_beat", c.velocity_h_per_beat},
                         {"transition_h", c.transition},
                         {"repeat_h", c.repeat_h},
                         {"continues_take", c.continues_take},
                         {"continuation_h", c.continuation_h},
                         {"cost_h", c.cost()},
                         {"blend_s", r.dance->join_blend_s[i]},
                         {"joint_step", step},
                         {"joint_step_ratio", med > 0 ? step / med : 0.0},
                         {"joint_jump", jump},
                         {"joint_jump_ratio", med > 0 ? jump / med : 0.0}});
    }
    j["joins"] = joins;
    j["quality"] = quality_to_json(*r.quality);
    j["quality"]["motion_beats_s"] = r.quality->motion_beats_s;
    return j;
}

std::string quality_summary(const fusion::SynthQuality& q, const fusion::SynthPlan& plan, std::size_t slots) {
    char buf[1024];
    std::snprintf(buf, sizeof buf,
                  "pieces: %zu in %zu slots (%zu held), %zu joins\n"
                  "beat alignment: %.3f (%zu motion beats, %zu music beats)\n"
                  "mean join cost: %.4f body heights (pose %.4f), %zu repeats, %zu replay the take\n"
                  "max joint step at a join: %.3f x median frame motion (%.4g vs %.4g); of it not motion: %.3f x\n"
                  "foot sliding: %.4f body heights/s (the takes themselves: %.4f)\n",
                  plan.pieces.size(), slots, plan.held_slots.size(), plan.joins.size(), q.beat_alignment,
                  q.motion_beats, q.music_beats, q.mean_join_cost, q.mean_join_pose_h, q.repeats, q.continuations,
                  q.max_join_step_ratio, q.max_join_step, q.median_frame_motion, q.max_join_jump_ratio,
                  q.foot_sliding_h_per_s,
                  q.library_foot_sliding_h_per_s);
    return buf;
}

}  // namespace choreoseg::cli
