// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/motion_quality.h"

#include <algorithm>
#include <cmath>

#include "choreoseg/motion/root_alignment.h"
#include "choreoseg/core/median.h"

namespace choreoseg::motion {

std::vector<double> kinematic_beats_s(const Motion& m, const BeatAlignmentParams& p) {
    std::vector<double> out;
    const auto n = static_cast<Eigen::Index>(m.frame_count());
    if (n < 3) return out;
    const auto nj = static_cast<Eigen::Index>(m.joint_count());
    Eigen::VectorXd speed = Eigen::VectorXd::Zero(n);
    for (Eigen::Index f = 1; f < n; ++f)
        for (Eigen::Index j = 0; j < nj; ++j)
            speed[f] += (m.positions.block<1, 3>(f, 3 * j) - m.positions.block<1, 3>(f - 1, 3 * j)).norm();
    speed[0] = speed[1];
    const auto w = std::max<Eigen::Index>(1, static_cast<Eigen::Index>(std::lround(p.beat_half_window_s * m.fps)));
    for (Eigen::Index i = 1; i + 1 < n; ++i) {
        bool is_min = true;
        for (Eigen::Index k = std::max<Eigen::Index>(0, i - w); k <= std::min(n - 1, i + w) && is_min; ++k)
            if (k != i && !(speed[i] < speed[k])) is_min = false;
        if (is_min) out.push_back(static_cast<double>(i) / m.fps);
    }
    return out;
}

double beat_alignment_score(const std::vector<double>& motion, const std::vector<double>& music, double sigma) {
    if (motion.empty() || music.empty()) return 0.0;
    std::vector<double> beats = music;
    std::sort(beats.begin(), beats.end());
    double sum = 0.0;
    for (double t : motion) {
        const auto it = std::lower_bound(beats.begin(), beats.end(), t);
        double d = INFINITY;
        if (it != beats.end()) d = std::min(d, *it - t);
        if (it != beats.begin()) d = std::min(d, t - *(it - 1));
        sum += std::exp(-d * d / (2.0 * sigma * sigma));
    }
    return sum / static_cast<double>(motion.size());
}

Eigen::VectorXd frame_motion(const Motion& m) {
    const auto n = static_cast<Eigen::Index>(m.frame_count());
    if (n < 2) return {};
    Eigen::VectorXd out = Eigen::VectorXd::Zero(n - 1);
    for (Eigen::Index f = 0; f + 1 < n; ++f)
        for (Eigen::Index j = 0; j < static_cast<Eigen::Index>(m.joint_count()); ++j)
            out[f] = std::max(out[f], (m.positions.block<1, 3>(f + 1, 3 * j) - m.positions.block<1, 3>(f, 3 * j)).norm());
    return out;
}

double joint_jump_at(const Eigen::VectorXd& steps, double fps, double time_s, std::size_t half_window) {
    if (steps.size() == 0) return 0.0;
    const long centre = std::lround(time_s * fps);
    const long lo = std::max(0L, centre - static_cast<long>(half_window) - 1);
    const long hi = std::min(static_cast<long>(steps.size()) - 1, centre + static_cast<long>(half_window));
    double best = 0.0;
    for (long s = lo; s <= hi; ++s) best = std::max(best, steps[s]);
    return best;
}

double joint_discontinuity_at(const Motion& m, double time_s, std::size_t half_window) {
    const long n = static_cast<long>(m.frame_count());
    if (n < 4) return 0.0;
    const long centre = std::lround(time_s * m.fps);
    const long lo = std::max(1L, centre - static_cast<long>(half_window) - 1);
    const long hi = std::min(n - 3, centre + static_cast<long>(half_window));
    double best = 0.0;
    for (long s = lo; s <= hi; ++s)
        for (std::size_t j = 0; j < m.joint_count(); ++j) {
            const auto f = static_cast<std::size_t>(s);
            const Eigen::Vector3d before = m.position(f, j) - m.position(f - 1, j);
            const Eigen::Vector3d step = m.position(f + 1, j) - m.position(f, j);
            const Eigen::Vector3d after = m.position(f + 2, j) - m.position(f + 1, j);
            best = std::max(best, (step - 0.5 * (before + after)).norm());
        }
    return best;
}

double foot_sliding_per_s(const Motion& m, const BodyMap& map, const std::vector<ContactInterval>& contacts) {
    const Eigen::Vector3d up = up_vector(map.up_axis, map.up_sign);
    double path = 0.0, time = 0.0;
    for (const auto& c : contacts) {
        const bool left = c.foot == Side::Left;
        std::vector<std::size_t> points;
        for (Role r : {left ? Role::LeftAnkle : Role::RightAnkle, left ? Role::LeftToe : Role::RightToe,
                       left ? Role::LeftHeel : Role::RightHeel})
            if (map.has(r)) points.push_back(*map[r]);
        if (points.empty() || c.end_frame >= m.frame_count()) continue;
        for (std::size_t f = c.start_frame; f < c.end_frame; ++f) {
            double slowest = INFINITY;
            for (std::size_t j : points) {
                Eigen::Vector3d d = m.position(f + 1, j) - m.position(f, j);
                d -= d.dot(up) * up;
                slowest = std::min(slowest, d.norm());
            }
            path += slowest;
            time += 1.0 / m.fps;
        }
    }
    return time > 0.0 ? path / time : 0.0;
}

}  // namespace choreoseg::motion
