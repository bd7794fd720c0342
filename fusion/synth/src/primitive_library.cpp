// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/synth/primitive_library.h"

#include <algorithm>
#include <cmath>

#include "choreoseg/motion/detectors.h"
#include "choreoseg/motion/features.h"
#include "choreoseg/motion/forward_kinematics.h"
#include "choreoseg/core/median.h"
#include "choreoseg/motion/motion_quality.h"
#include "choreoseg/motion/root_alignment.h"

namespace choreoseg::fusion {

namespace {
std::string channel_list(const motion::BvhJoint& j) {
    std::string s;
    for (auto c : j.channels) s += std::string(s.empty() ? "" : " ") + motion::channel_name(c);
    return s;
}
// Mean over frames in [t0, t1] and over joints of the joint speed, source units per second.
double mean_joint_speed(const motion::Motion& m, double t0, double t1) {
    const auto f0 = static_cast<std::size_t>(std::ceil(t0 * m.fps));
    const auto f1 = std::min(static_cast<std::size_t>(std::floor(t1 * m.fps)), m.frame_count() - 1);
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t f = f0; f < f1; ++f, ++n)
        for (std::size_t j = 0; j < m.joint_count(); ++j) sum += (m.position(f + 1, j) - m.position(f, j)).norm();
    return n > 0 && m.joint_count() > 0 ? sum * m.fps / static_cast<double>(n * m.joint_count()) : 0.0;
}
}  // namespace

std::string skeleton_difference(const motion::BvhDocument& a, const motion::BvhDocument& b) {
    if (a.joints.size() != b.joints.size())
        return std::to_string(a.joints.size()) + " joints here, " + std::to_string(b.joints.size()) + " there";
    for (std::size_t j = 0; j < a.joints.size(); ++j) {
        const auto &x = a.joints[j], &y = b.joints[j];
        const std::string at = "joint " + std::to_string(j) + " ";
        if (x.name != y.name) return at + "is " + x.name + " here, " + y.name + " there";
        if (x.parent != y.parent) return at + x.name + " has another parent";
        if (x.channels != y.channels)
            return at + x.name + " has channels " + channel_list(x) + " here, " + channel_list(y) + " there";
    }
    return {};
}

double PrimitiveLibrary::beat_period_s(std::size_t dance, double mocap_time_s) const {
    const auto& d = dances[dance].source;
    return d.grid.beat_period_at(mocap_time_s + d.offset_s).value_or(0.5);
}

motion::BvhPose PrimitiveLibrary::pose(std::size_t dance, double mocap_time_s) const {
    return dances[dance].track->sample(mocap_time_s);
}

void rate_beat_alignment(PrimitiveLibrary& lib, double target_period_s) {
    for (std::size_t di = 0; di < lib.dances.size(); ++di) {
        const DanceMaterial& d = lib.dances[di];
        const double scale = d.beat_period_s / target_period_s;
        motion::BeatAlignmentParams p;
        p.beat_half_window_s *= scale;
        p.sigma_s *= scale;
        const auto beats = motion::kinematic_beats_s(d.motion, p);
        std::vector<double> music;
        for (double b : d.source.grid.beats) music.push_back(b - d.source.offset_s);
        for (auto& prim : lib.primitives) {
            if (prim.dance != di) continue;
            std::vector<double> own;
            for (double t : beats)
                if (t >= prim.beat_times_s.front() && t < prim.beat_times_s.back()) own.push_back(t);
            prim.beat_alignment = motion::beat_alignment_score(own, music, p.sigma_s);
        }
    }
}

PrimitiveLibrary build_library(std::vector<LibraryDance> dances, const std::string& name, const LibraryParams& p) {
    if (dances.empty())
        throw LibraryError(name + ": empty library: no `choreoseg segment` JSON output found");
    PrimitiveLibrary lib;
    const motion::BvhDocument& first = dances.front().bvh;
    for (std::size_t i = 1; i < dances.size(); ++i) {
        const std::string diff = skeleton_difference(dances[i].bvh, first);
        if (!diff.empty())
            throw LibraryError(dances[i].bvh_path + ": skeleton differs from " + dances.front().bvh_path + " (" + diff +
                               "); a library needs one skeleton");
    }
    try {
        lib.codec = std::make_unique<motion::BvhPoseCodec>(first);
    } catch (const motion::UnsupportedChannelsError& e) {
        throw LibraryError(dances.front().bvh_path + ": " + e.what());
    }
    lib.fps = first.fps();
    for (auto& d : dances) {
        DanceMaterial m;
        m.motion = motion::forward_kinematics(d.bvh);
        if (m.motion.frame_count() < 2) throw LibraryError(d.bvh_path + ": the take has fewer than 2 frames");
        try {
            m.map = motion::resolve_body_map(m.motion);
        } catch (const motion::BodyMapError& e) {
            throw LibraryError(d.bvh_path + ": " + e.what());
        }
        const auto features = motion::compute_features(m.motion, m.map);
        m.contacts = motion::detect_candidates(features, m.map).contacts;
        std::vector<double> periods;
        for (std::size_t b = 1; b < d.grid.beats.size(); ++b) periods.push_back(d.grid.beats[b] - d.grid.beats[b - 1]);
        m.beat_period_s = median(periods);
        m.track = std::make_unique<motion::PoseTrack>(d.bvh, *lib.codec);
        m.source = std::move(d);
        lib.dances.push_back(std::move(m));
    }
    const auto& map0 = lib.dances.front().map;
    lib.root = map0.at(motion::Role::Root);
    lib.up = motion::up_vector(map0.up_axis, map0.up_sign);
    lib.height = map0.height > 0.0 ? map0.height : 1.0;

    for (std::size_t di = 0; di < lib.dances.size(); ++di) {
        const DanceMaterial& d = lib.dances[di];
        const double take_s = d.motion.duration_s(), slack_s = 0.5 / d.motion.fps;
        for (std::size_t si = 0; si < d.source.segments.size(); ++si) {
            const Segment& s = d.source.segments[si];
            const double whole = std::round(s.beats);
            if (!s.start_beat || whole < 1.0 || std::fabs(s.beats - whole) > p.whole_beat_tolerance_beats) continue;
            Primitive prim;
            prim.dance = di;
            prim.segment = si;
            prim.start_beat = *s.start_beat;
            prim.beats = static_cast<std::size_t>(whole);
            if (prim.start_beat + prim.beats >= d.source.grid.beats.size()) continue;
            bool inside = true;
            for (std::size_t k = 0; k <= prim.beats; ++k) {
                const double t = d.source.grid.beats[prim.start_beat + k] - d.source.offset_s;
                inside = inside && t >= -slack_s && t <= take_s + slack_s;
                prim.beat_times_s.push_back(std::clamp(t, 0.0, take_s));
            }
            if (!inside) continue;
            prim.mean_joint_speed_h_per_s = mean_joint_speed(d.motion, prim.beat_times_s.front(), prim.beat_times_s.back()) /
                                           (d.map.height > 0.0 ? d.map.height : 1.0);
            if (prim.mean_joint_speed_h_per_s < p.min_joint_speed_h_per_s) continue;
            motion::PoseFeatureSpec spec;
            spec.root = lib.root;
            spec.up = lib.up;
            spec.height = lib.height;
            spec.velocity_window_s = p.velocity_window_s;
            const double t0 = prim.beat_times_s.front(), t1 = prim.beat_times_s.back();
            spec.beat_period_s = lib.beat_period_s(di, t0);
            prim.start = motion::pose_feature(d.motion, t0, motion::heading_rad(lib.pose(di, t0).rotations[lib.root], lib.up),
                                              spec);
            spec.beat_period_s = lib.beat_period_s(di, t1);
            prim.end = motion::pose_feature(d.motion, t1, motion::heading_rad(lib.pose(di, t1).rotations[lib.root], lib.up),
                                            spec);
            prim.id = lib.primitives.size();
            lib.primitives.push_back(std::move(prim));
        }
    }
    rate_beat_alignment(lib, lib.dances.front().beat_period_s);
    if (lib.primitives.empty()) {
        std::string files;
        for (const auto& d : lib.dances) files += (files.empty() ? "" : ", ") + d.source.segments_path;
        throw LibraryError(name + ": empty library: no segment of " + files +
                           " starts on a beat, lasts whole beats and moves");
    }
    return lib;
}

}  // namespace choreoseg::fusion
