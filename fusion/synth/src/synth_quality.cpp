// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/synth/synth_quality.h"

#include <algorithm>

#include "choreoseg/core/median.h"
#include "choreoseg/motion/forward_kinematics.h"

namespace choreoseg::fusion {

SynthQuality measure_synth(const PrimitiveLibrary& lib, const SynthPlan& plan, const RenderedDance& dance,
                           const audio::BeatGrid& target, const QualityParams& params) {
    SynthQuality q;
    const motion::Motion m = motion::forward_kinematics(dance.bvh);
    const double slack = 0.5 / m.fps;
    const double lo = dance.dance_start_s - slack, hi = dance.dance_end_s + slack;

    std::vector<double> motion_beats, music_beats;
    for (double t : motion::kinematic_beats_s(m, params.beat_alignment))
        if (t + dance.start_s >= lo && t + dance.start_s <= hi) motion_beats.push_back(t + dance.start_s);
    for (double b : target.beats)
        if (b >= lo && b <= hi) music_beats.push_back(b);
    q.motion_beats = motion_beats.size();
    q.motion_beats_s = motion_beats;
    q.music_beats = music_beats.size();
    q.beat_alignment = motion::beat_alignment_score(motion_beats, music_beats, params.beat_alignment.sigma_s);

    const Eigen::VectorXd steps = motion::frame_motion(m);
    std::vector<double> danced;
    for (Eigen::Index s = 0; s < steps.size(); ++s) {
        const double t = dance.start_s + static_cast<double>(s) / m.fps;
        if (t >= lo && t + 1.0 / m.fps <= hi) danced.push_back(steps[s]);
    }
    q.median_frame_motion = median(danced);
    for (double j : dance.join_times_s) {
        const double step = motion::joint_jump_at(steps, m.fps, j - dance.start_s, params.join_half_window_frames);
        const double jump = motion::joint_discontinuity_at(m, j - dance.start_s, params.join_half_window_frames);
        q.join_steps.push_back(step);
        q.join_jumps.push_back(jump);
        q.max_join_step = std::max(q.max_join_step, step);
        q.max_join_jump = std::max(q.max_join_jump, jump);
    }
    if (q.median_frame_motion > 0.0) {
        q.max_join_step_ratio = q.max_join_step / q.median_frame_motion;
        q.max_join_jump_ratio = q.max_join_jump / q.median_frame_motion;
    }

    const motion::BodyMap& map = lib.dances.front().map;
    q.foot_sliding_per_s = motion::foot_sliding_per_s(m, map, dance.contacts);
    q.foot_sliding_h_per_s = q.foot_sliding_per_s / lib.height;

    // The same measure on the takes themselves, over the contacts inside the pieces used.
    double path = 0.0, time = 0.0;
    for (const auto& pp : plan.pieces) {
        const Primitive& prim = lib.primitives[pp.primitive];
        const DanceMaterial& d = lib.dances[prim.dance];
        std::vector<motion::ContactInterval> inside;
        const double a = prim.beat_times_s.front() * d.motion.fps, b = prim.beat_times_s.back() * d.motion.fps;
        for (const auto& c : d.contacts) {
            const double s = std::max(static_cast<double>(c.start_frame), std::ceil(a));
            const double e = std::min(static_cast<double>(c.end_frame), std::floor(b));
            if (e > s) inside.push_back({static_cast<std::size_t>(s), static_cast<std::size_t>(e), c.foot});
        }
        double frames = 0.0;
        for (const auto& c : inside) frames += static_cast<double>(c.end_frame - c.start_frame);
        const double dur = frames / d.motion.fps;
        path += motion::foot_sliding_per_s(d.motion, d.map, inside) * dur / (d.map.height > 0 ? d.map.height : 1.0);
        time += dur;
    }
    q.library_foot_sliding_h_per_s = time > 0.0 ? path / time : 0.0;

    for (const auto& j : plan.joins) {
        q.mean_join_cost += j.transition;
        q.mean_join_pose_h += j.pose_h;
        if (j.repeat_h > 0.0) ++q.repeats;
        if (j.continues_take) ++q.continuations;
    }
    if (!plan.joins.empty()) {
        q.mean_join_cost /= static_cast<double>(plan.joins.size());
        q.mean_join_pose_h /= static_cast<double>(plan.joins.size());
    }
    return q;
}

}  // namespace choreoseg::fusion
