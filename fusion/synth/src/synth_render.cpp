// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/synth/synth_render.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "choreoseg/motion/quaternion_blend.h"
#include "choreoseg/motion/root_alignment.h"
#include "choreoseg/motion/time_warp.h"

namespace choreoseg::fusion {

namespace {
struct Piece {
    std::size_t dance = 0;
    motion::BeatWarp warp;
    motion::RootTransform place;
    double start_s = 0.0, end_s = 0.0;  // audio time
};

std::vector<int> parents_of(const motion::BvhDocument& doc) {
    std::vector<int> p;
    for (const auto& j : doc.joints) p.push_back(j.parent);
    return p;
}
}  // namespace

RenderedDance render_plan(const PrimitiveLibrary& lib, const SynthPlan& plan, const audio::BeatGrid& target,
                          double start_s, const RenderParams& params) {
    if (plan.pieces.empty()) throw std::invalid_argument("render_plan: the plan places no primitive");
    const auto parents = parents_of(lib.dances.front().source.bvh);

    std::vector<Piece> pieces;
    for (const PlacedPrimitive& pp : plan.pieces) {
        const Primitive& prim = lib.primitives[pp.primitive];
        std::vector<double> t(target.beats.begin() + static_cast<long>(pp.first_beat),
                              target.beats.begin() + static_cast<long>(pp.first_beat + pp.beats + 1));
        Piece p{prim.dance, motion::BeatWarp(t, prim.beat_times_s), {}, t.front(), t.back()};
        pieces.push_back(std::move(p));
    }
    auto placed_pose = [&](const Piece& p, double audio_t) {
        motion::BvhPose pose = lib.pose(p.dance, p.warp.source_time(audio_t));
        motion::apply_root_transform(p.place, parents, pose);
        return pose;
    };
    // Each piece starts where the previous one ended, facing the same way.
    for (std::size_t i = 1; i < pieces.size(); ++i) {
        const motion::BvhPose prev_end = placed_pose(pieces[i - 1], pieces[i - 1].end_s);
        const motion::BvhPose next_start = lib.pose(pieces[i].dance, pieces[i].warp.source_time(pieces[i].start_s));
        pieces[i].place = motion::align_root(prev_end, next_start, lib.root, lib.up);
    }

    RenderedDance out;
    out.start_s = start_s;
    out.dance_start_s = pieces.front().start_s;
    out.dance_end_s = pieces.back().end_s;
    std::vector<double> blend_s(pieces.size(), 0.0);
    for (std::size_t i = 1; i < pieces.size(); ++i) {
        const double period = target.beat_period_at(pieces[i].start_s).value_or(0.5);
        blend_s[i] = params.join_blend_beats * period;
        out.join_times_s.push_back(pieces[i].start_s);
        out.join_blend_s.push_back(blend_s[i]);
    }
    const double end_s = std::max(pieces.back().end_s, params.hold_until_s.value_or(pieces.back().end_s));
    const double fps = lib.fps;
    const auto frames = static_cast<std::size_t>(std::max(0.0, std::floor((end_s - start_s) * fps + 1e-3))) + 1;

    out.bvh.joints = lib.dances.front().source.bvh.joints;
    out.bvh.frame_time_s = 1.0 / fps;
    out.bvh.frames.resize(static_cast<Eigen::Index>(frames), static_cast<Eigen::Index>(out.bvh.channel_count()));
    Eigen::RowVectorXd previous;
    for (std::size_t f = 0; f < frames; ++f) {
        const double t = start_s + static_cast<double>(f) / fps;
        // The piece under t: the last one started by then (held poses before and between).
        std::size_t i = 0;
        while (i + 1 < pieces.size() && pieces[i + 1].start_s <= t) ++i;
        const Piece& p = pieces[i];
        motion::BvhPose pose = placed_pose(p, std::clamp(t, p.start_s, p.end_s));
        // Blend across the nearest join: the previous piece continues past its end (the take
        // goes on) and the next one starts before its start, and the weight moves between them.
        for (std::size_t k : {i, i + 1}) {
            if (k == 0 || k >= pieces.size() || blend_s[k] <= 0.0) continue;
            const double j = pieces[k].start_s, half = blend_s[k] / 2.0;
            if (t <= j - half || t >= j + half) continue;
            const Piece& a = pieces[k - 1];
            const bool contiguous = std::fabs(a.end_s - j) < 1e-6;
            const motion::BvhPose from = placed_pose(a, contiguous ? t : a.end_s);
            const motion::BvhPose to = placed_pose(pieces[k], t);
            pose = motion::blend_poses(from, to, motion::smoothstep((t - (j - half)) / blend_s[k]));
        }
        Eigen::RowVectorXd row = lib.codec->encode(pose, f > 0 ? &previous : nullptr);
        out.bvh.frames.row(static_cast<Eigen::Index>(f)) = row;
        previous = std::move(row);
    }

    // The takes' own foot contacts, carried through each piece's warp onto output frames.
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const Piece& p = pieces[i];
        const DanceMaterial& d = lib.dances[p.dance];
        const auto& src = p.warp.source_anchors();
        for (const auto& c : d.contacts) {
            const double cs = std::max(static_cast<double>(c.start_frame) / d.motion.fps, src.front());
            const double ce = std::min(static_cast<double>(c.end_frame) / d.motion.fps, src.back());
            if (!(ce > cs)) continue;
            const double fs = std::ceil((p.warp.target_time(cs) - start_s) * fps - 1e-9);
            const double fe = std::floor((p.warp.target_time(ce) - start_s) * fps + 1e-9);
            if (fs < 0 || fe <= fs || fe >= static_cast<double>(frames)) continue;
            out.contacts.push_back({static_cast<std::size_t>(fs), static_cast<std::size_t>(fe), c.foot});
        }
    }
    return out;
}

}  // namespace choreoseg::fusion
