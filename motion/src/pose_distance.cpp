// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/pose_distance.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace choreoseg::motion {

Eigen::MatrixX3d positions_at(const Motion& m, double time_s) {
    const auto nj = static_cast<Eigen::Index>(m.joint_count());
    Eigen::MatrixX3d out(nj, 3);
    if (m.frame_count() == 0) return Eigen::MatrixX3d::Zero(nj, 3);
    const double x = std::clamp(time_s * m.fps, 0.0, static_cast<double>(m.frame_count() - 1));
    const auto i = static_cast<Eigen::Index>(std::floor(x));
    const auto k = std::min<Eigen::Index>(i + 1, static_cast<Eigen::Index>(m.frame_count()) - 1);
    const double w = x - static_cast<double>(i);
    for (Eigen::Index j = 0; j < nj; ++j)
        out.row(j) = (1.0 - w) * m.positions.block<1, 3>(i, 3 * j) + w * m.positions.block<1, 3>(k, 3 * j);
    return out;
}

PoseFeature pose_feature(const Motion& m, double t, double heading, const PoseFeatureSpec& s) {
    const Eigen::MatrixX3d p = positions_at(m, t);
    // Central difference, kept inside the take at its ends.
    const double t0 = std::clamp(t - s.velocity_window_s / 2.0, 0.0, m.duration_s());
    const double t1 = std::clamp(t + s.velocity_window_s / 2.0, 0.0, m.duration_s());
    const Eigen::MatrixX3d v = t1 > t0 ? Eigen::MatrixX3d((positions_at(m, t1) - positions_at(m, t0)) / (t1 - t0))
                                       : Eigen::MatrixX3d::Zero(p.rows(), 3);
    // Undo the heading so two clips facing different ways compare alike.
    const Eigen::Matrix3d unturn = Eigen::AngleAxisd(-heading, s.up).toRotationMatrix();
    Eigen::RowVector3d origin = p.row(static_cast<Eigen::Index>(s.root));
    origin -= origin.dot(s.up.transpose()) * s.up.transpose();
    PoseFeature f;
    f.positions = ((p.rowwise() - origin) * unturn.transpose()) / s.height;
    f.velocities = (v * unturn.transpose()) * (s.beat_period_s / s.height);
    return f;
}

namespace {
double rms_rows(const Eigen::MatrixX3d& d) {
    return d.rows() > 0 ? std::sqrt(d.rowwise().squaredNorm().mean()) : 0.0;
}
}  // namespace

double pose_distance_h(const PoseFeature& a, const PoseFeature& b) { return rms_rows(a.positions - b.positions); }

double velocity_mismatch_h_per_beat(const PoseFeature& a, const PoseFeature& b) {
    return rms_rows(a.velocities - b.velocities);
}

}  // namespace choreoseg::motion
