// SPDX-License-Identifier: GPL-3.0-or-later
// Retiming motion beat by beat: a piecewise-linear map between a target clock and a source
// clock through matching anchors (the beats of both), and a BVH sampled at any source time.
#pragma once

#include <cstddef>
#include <vector>

#include "choreoseg/motion/bvh_document.h"
#include "choreoseg/motion/bvh_pose.h"

namespace choreoseg::motion {

// Target anchor i maps to source anchor i; linear between anchors; outside them the first
// (last) interval's rate continues, so a blend may look a little past either end.
class BeatWarp {
public:
    // Throws std::invalid_argument unless both lists have the same size >= 2 and increase strictly.
    BeatWarp(std::vector<double> target_s, std::vector<double> source_s);

    double source_time(double target_s) const;
    double target_time(double source_s) const;  // the inverse map
    const std::vector<double>& target_anchors() const { return target_; }
    const std::vector<double>& source_anchors() const { return source_; }

private:
    std::vector<double> target_, source_;
};

// Every frame of a document decoded once, sampled at fractional times: rotations slerp and
// translations interpolate linearly between the two neighbouring frames; times outside the
// take hold its first or last frame.
class PoseTrack {
public:
    PoseTrack(const BvhDocument& doc, const BvhPoseCodec& codec);

    BvhPose sample(double time_s) const;
    std::size_t frame_count() const { return frames_.size(); }
    double fps() const { return fps_; }
    const BvhPose& frame(std::size_t i) const { return frames_[i]; }

private:
    std::vector<BvhPose> frames_;
    double fps_ = 30.0;
};

// `frames` poses at `fps` starting at target time `target_start_s`, each the track sampled at
// warp.source_time(t): the resampling a retimed clip needs.
std::vector<BvhPose> retime(const PoseTrack& track, const BeatWarp& warp, double target_start_s,
                            std::size_t frames, double fps);

}  // namespace choreoseg::motion
