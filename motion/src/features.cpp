// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/features.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

namespace choreoseg::motion {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

using Track = Eigen::Matrix<double, Eigen::Dynamic, 3>;  // frames x (x, y, z)

Track joint_track(const Motion& m, std::size_t j) {
    return m.positions.middleCols(static_cast<Eigen::Index>(3 * j), 3);
}

// Centred moving average over `half` frames each side, shrinking at the ends.
Track smooth(const Track& t, Eigen::Index half) {
    if (half <= 0 || t.rows() < 3) return t;
    const Eigen::Index n = t.rows();
    Track prefix(n + 1, 3);
    prefix.row(0).setZero();
    for (Eigen::Index i = 0; i < n; ++i) prefix.row(i + 1) = prefix.row(i) + t.row(i);
    Track out(n, 3);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::Index lo = std::max<Eigen::Index>(0, i - half), hi = std::min<Eigen::Index>(n - 1, i + half);
        out.row(i) = (prefix.row(hi + 1) - prefix.row(lo)) / static_cast<double>(hi - lo + 1);
    }
    return out;
}

// Central differences (one-sided at the ends), per second.
Track derivative(const Track& t, double fps) {
    const Eigen::Index n = t.rows();
    Track d = Track::Zero(n, 3);
    if (n < 2) return d;
    for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::Index a = std::max<Eigen::Index>(0, i - 1), b = std::min<Eigen::Index>(n - 1, i + 1);
        d.row(i) = (t.row(b) - t.row(a)) * (fps / static_cast<double>(b - a));
    }
    return d;
}

Eigen::VectorXd derivative(const Eigen::VectorXd& v, double fps) {
    const Eigen::Index n = v.size();
    Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
    if (n < 2) return d;
    for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::Index a = std::max<Eigen::Index>(0, i - 1), b = std::min<Eigen::Index>(n - 1, i + 1);
        d[i] = (v[b] - v[a]) * (fps / static_cast<double>(b - a));
    }
    return d;
}

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    // atan2 of |a x b| and a.b stays accurate near 0 and 180 degrees, unlike acos.
    return std::atan2(a.cross(b).norm(), a.dot(b));
}

double quantile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    const auto k = static_cast<std::ptrdiff_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + k, v.end());
    return v[static_cast<std::size_t>(k)];
}

struct FootPoints {
    std::vector<Track> smoothed;  // ankle, then toe and heel where mapped
};

FootPoints foot_points(const Motion& m, const BodyMap& map, Side side, Eigen::Index half) {
    const bool left = side == Side::Left;
    FootPoints fp;
    for (Role r : {left ? Role::LeftAnkle : Role::RightAnkle, left ? Role::LeftToe : Role::RightToe,
                   left ? Role::LeftHeel : Role::RightHeel})
        if (auto j = map[r]) fp.smoothed.push_back(smooth(joint_track(m, *j), half));
    return fp;
}

FootTrack foot_track(const FootPoints& fp, const BodyMap& map, const Eigen::VectorXd& floor, double fps) {
    const Eigen::Index n = fp.smoothed.front().rows();
    const auto up = static_cast<Eigen::Index>(map.up_axis);
    FootTrack t;
    t.speed = Eigen::VectorXd::Constant(n, INFINITY);
    t.height = Eigen::VectorXd::Constant(n, INFINITY);
    for (const Track& p : fp.smoothed) {
        const Eigen::VectorXd s = derivative(p, fps).rowwise().norm();
        t.speed = t.speed.cwiseMin(s);
        t.height = t.height.cwiseMin(p.col(up) * map.up_sign - floor);
    }
    t.accel = derivative(t.speed, fps);
    return t;
}

}  // namespace

Eigen::VectorXd elbow_angle_deg(const Motion& m, std::size_t shoulder, std::size_t elbow, std::size_t wrist) {
    const std::size_t n = m.frame_count();
    Eigen::VectorXd out(static_cast<Eigen::Index>(n));
    for (std::size_t f = 0; f < n; ++f) {
        const Eigen::Vector3d e = m.position(f, elbow);
        out[static_cast<Eigen::Index>(f)] = angle_between(m.position(f, shoulder) - e, m.position(f, wrist) - e) * kRadToDeg;
    }
    return out;
}

MotionFeatures compute_features(const Motion& m, const BodyMap& map, const FeatureParams& params) {
    MotionFeatures out;
    out.fps = m.fps;
    const auto n = static_cast<Eigen::Index>(m.frame_count());
    const auto half = static_cast<Eigen::Index>(std::lround(params.smoothing_s * m.fps / 2.0));

    out.elbow_left_deg = elbow_angle_deg(m, map.at(Role::LeftShoulder), map.at(Role::LeftElbow), map.at(Role::LeftWrist));
    out.elbow_right_deg = elbow_angle_deg(m, map.at(Role::RightShoulder), map.at(Role::RightElbow), map.at(Role::RightWrist));
    out.theta_dif_deg = (out.elbow_right_deg - out.elbow_left_deg).cwiseAbs();

    const FootPoints left = foot_points(m, map, Side::Left, half);
    const FootPoints right = foot_points(m, map, Side::Right, half);
    const auto up = static_cast<Eigen::Index>(map.up_axis);
    std::vector<double> lowest(static_cast<std::size_t>(n));
    for (Eigen::Index f = 0; f < n; ++f) {
        double lo = INFINITY;
        for (const FootPoints* fp : {&left, &right})
            for (const Track& p : fp->smoothed) lo = std::min(lo, p(f, up) * map.up_sign);
        lowest[static_cast<std::size_t>(f)] = lo;
    }
    out.floor.resize(n);
    const auto w = static_cast<Eigen::Index>(std::lround(params.floor_window_s * m.fps));
    std::vector<double> window;
    for (Eigen::Index f = 0; f < n; ++f) {
        const Eigen::Index lo = std::max<Eigen::Index>(0, f - w), hi = std::min<Eigen::Index>(n - 1, f + w);
        window.assign(lowest.begin() + lo, lowest.begin() + hi + 1);
        out.floor[f] = quantile(std::move(window), params.floor_quantile);
    }
    out.left_foot = foot_track(left, map, out.floor, m.fps);
    out.right_foot = foot_track(right, map, out.floor, m.fps);

    // Bones as pairs of roles, so the sum means the same on every skeleton (finger joints of
    // Rokoko or Mixamo files would otherwise dominate it).
    std::vector<std::pair<Track, Track>> bones;
    auto add_bone = [&](Role a, Role b) {
        if (map.has(a) && map.has(b))
            bones.emplace_back(smooth(joint_track(m, map.at(a)), half), smooth(joint_track(m, map.at(b)), half));
    };
    for (const auto& [a, b] : std::initializer_list<std::pair<Role, Role>>{
             {Role::LeftShoulder, Role::LeftElbow}, {Role::LeftElbow, Role::LeftWrist},
             {Role::RightShoulder, Role::RightElbow}, {Role::RightElbow, Role::RightWrist},
             {Role::LeftHip, Role::LeftKnee}, {Role::LeftKnee, Role::LeftAnkle},
             {Role::RightHip, Role::RightKnee}, {Role::RightKnee, Role::RightAnkle},
             {Role::LeftAnkle, Role::LeftToe}, {Role::RightAnkle, Role::RightToe},
             {Role::LeftShoulder, Role::RightShoulder}, {Role::LeftHip, Role::RightHip},
             {Role::Root, Role::LeftShoulder}, {Role::Root, Role::RightShoulder}})
        add_bone(a, b);
    out.weight_effort = Eigen::VectorXd::Zero(n);
    if (n >= 2) {
        for (const auto& [a, b] : bones) {
            const Track dir = b - a;
            for (Eigen::Index f = 0; f < n; ++f) {
                const Eigen::Index lo = std::max<Eigen::Index>(0, f - 1), hi = std::min<Eigen::Index>(n - 1, f + 1);
                const double ang = angle_between(dir.row(lo).transpose(), dir.row(hi).transpose());
                out.weight_effort[f] += ang * m.fps / static_cast<double>(hi - lo);
            }
        }
    }
    out.shape = body_shape_track(m, map);
    return out;
}

}  // namespace choreoseg::motion
