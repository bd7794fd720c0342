// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/time_warp.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "choreoseg/motion/quaternion_blend.h"

namespace choreoseg::motion {

namespace {
bool strictly_increasing(const std::vector<double>& v) {
    for (std::size_t i = 1; i < v.size(); ++i)
        if (!(v[i] > v[i - 1])) return false;
    return true;
}

// Piecewise-linear interpolation of (xs -> ys), extrapolated with the end intervals.
double map_through(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
    const std::size_t n = xs.size();
    std::size_t i;
    if (x <= xs.front())
        i = 0;
    else if (x >= xs.back())
        i = n - 2;
    else
        i = static_cast<std::size_t>(std::upper_bound(xs.begin(), xs.end(), x) - xs.begin()) - 1;
    const double rate = (ys[i + 1] - ys[i]) / (xs[i + 1] - xs[i]);
    return ys[i] + (x - xs[i]) * rate;
}
}  // namespace

BeatWarp::BeatWarp(std::vector<double> target_s, std::vector<double> source_s)
    : target_(std::move(target_s)), source_(std::move(source_s)) {
    if (target_.size() != source_.size() || target_.size() < 2)
        throw std::invalid_argument("BeatWarp: needs the same number (>= 2) of target and source anchors");
    if (!strictly_increasing(target_) || !strictly_increasing(source_))
        throw std::invalid_argument("BeatWarp: anchors must increase strictly");
}

double BeatWarp::source_time(double t) const { return map_through(target_, source_, t); }
double BeatWarp::target_time(double s) const { return map_through(source_, target_, s); }

PoseTrack::PoseTrack(const BvhDocument& doc, const BvhPoseCodec& codec) : fps_(doc.fps()) {
    const auto n = static_cast<std::size_t>(doc.frames.rows());
    frames_.reserve(n);
    for (std::size_t f = 0; f < n; ++f) frames_.push_back(codec.decode(doc, f));
}

BvhPose PoseTrack::sample(double time_s) const {
    if (frames_.empty()) throw std::logic_error("PoseTrack::sample on an empty track");
    const double x = std::clamp(time_s * fps_, 0.0, static_cast<double>(frames_.size() - 1));
    const auto i = static_cast<std::size_t>(std::floor(x));
    const double w = x - static_cast<double>(i);
    if (i + 1 >= frames_.size() || w < 1e-9) return frames_[i];
    return blend_poses(frames_[i], frames_[i + 1], w);
}

std::vector<BvhPose> retime(const PoseTrack& track, const BeatWarp& warp, double target_start_s,
                            std::size_t frames, double fps) {
    std::vector<BvhPose> out;
    out.reserve(frames);
    for (std::size_t f = 0; f < frames; ++f)
        out.push_back(track.sample(warp.source_time(target_start_s + static_cast<double>(f) / fps)));
    return out;
}

}  // namespace choreoseg::motion
