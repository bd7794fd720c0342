// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <cmath>

#include "choreoseg/motion/detectors.h"

namespace choreoseg::motion {

namespace {

std::size_t min_run_frames(const DetectorParams& p, double fps, const audio::BeatGrid* grid) {
    double min_run_s = p.symmetry.min_run_s;
    if (grid && p.symmetry.min_run_beats > 0.0 && grid->beats.size() >= 2) {
        // The grid's own time base (audio time) does not matter for a duration.
        const double period = (grid->beats.back() - grid->beats.front()) / static_cast<double>(grid->beats.size() - 1);
        min_run_s = std::max(min_run_s, p.symmetry.min_run_beats * period);
    }
    return std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(min_run_s * fps)));
}

}  // namespace

SymmetryAnalysis analyse_symmetry(const MotionFeatures& f, const DetectorParams& p, const audio::BeatGrid* grid) {
    const auto half_window = static_cast<std::size_t>(std::lround(std::max(0.0, p.symmetry.agreement_half_window_s) * f.fps));
    return detect_symmetry(f.theta_dif_deg, p.symmetry.theta_dif_threshold_deg, min_run_frames(p, f.fps, grid), half_window,
                           static_cast<std::size_t>(std::lround(std::max(0.0, p.symmetry.backtrack_max_s) * f.fps)));
}

MotionCandidates detect_candidates(const MotionFeatures& f, const BodyMap& map, const DetectorParams& p,
                                   const audio::BeatGrid* grid) {
    MotionCandidates out;
    out.fps = f.fps;
    out.frame_count = f.frame_count();
    out.shape = f.shape;
    out.symmetry = analyse_symmetry(f, p, grid).candidates;
    for (Side side : {Side::Left, Side::Right}) {
        const FootTrack& foot = side == Side::Left ? f.left_foot : f.right_foot;
        for (const ContactInterval& c : detect_contacts(foot, side, f.fps, map.height, p.footsteps)) {
            out.contacts.push_back(c);
            // A contact already under way at frame 0 has no touch-down in the take.
            if (c.start_frame > 0) out.footsteps.push_back({c.start_frame, side});
        }
    }
    auto by_frame = [](const auto& a, const auto& b) { return a.start_frame < b.start_frame; };
    std::sort(out.contacts.begin(), out.contacts.end(), by_frame);
    std::sort(out.footsteps.begin(), out.footsteps.end(), [](const auto& a, const auto& b) { return a.frame < b.frame; });
    out.motion_beats = detect_motion_beats(f.weight_effort, f.fps, p.motion_beats);
    return out;
}

MotionCandidates detect_candidates(const Motion& motion, const BodyMap& map, const DetectorParams& p,
                                   const audio::BeatGrid* grid) {
    return detect_candidates(compute_features(motion, map, p.features), map, p, grid);
}

}  // namespace choreoseg::motion
