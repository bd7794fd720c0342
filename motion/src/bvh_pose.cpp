// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/bvh_pose.h"

#include <cmath>
#include <string>

namespace choreoseg::motion {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPi;

Eigen::Vector3d unit_axis(int axis) { return Eigen::Vector3d::Unit(axis); }

// a + 360 k nearest to `near`.
double unwrap_deg(double a, double near) { return a + 360.0 * std::round((near - a) / 360.0); }
}  // namespace

Eigen::Quaterniond compose_rotations(const int* axes, const double* degrees, std::size_t count) {
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    for (std::size_t i = 0; i < count; ++i)
        q = q * Eigen::Quaterniond(Eigen::AngleAxisd(degrees[i] / kDegPerRad, unit_axis(axes[i])));
    return q.normalized();
}

Eigen::Vector3d decompose_rotation(const Eigen::Quaterniond& q, const int axes[3], const Eigen::Vector3d& ref) {
    const Eigen::Matrix3d m = q.normalized().toRotationMatrix();
    const Eigen::Vector3d e = m.eulerAngles(axes[0], axes[1], axes[2]) * kDegPerRad;
    // The other solution of a Tait-Bryan triple: (a + 180, 180 - b, c + 180).
    const Eigen::Vector3d alt(e[0] + 180.0, 180.0 - e[1], e[2] + 180.0);
    Eigen::Vector3d best = e;
    double best_d = INFINITY;
    for (const Eigen::Vector3d& cand : {e, alt}) {
        Eigen::Vector3d u;
        for (int i = 0; i < 3; ++i) u[i] = unwrap_deg(cand[i], ref[i]);
        const double d = (u - ref).squaredNorm();
        if (d < best_d) best_d = d, best = u;
    }
    return best;
}

BvhPoseCodec::BvhPoseCodec(const BvhDocument& doc) {
    channel_count_ = doc.channel_count();
    const auto cols = doc.channel_offsets();
    joints_.resize(doc.joints.size());
    for (std::size_t j = 0; j < doc.joints.size(); ++j) {
        const BvhJoint& joint = doc.joints[j];
        JointLayout& l = joints_[j];
        l.first_column = cols[j];
        l.offset = joint.offset;
        for (std::size_t c = 0; c < joint.channels.size(); ++c) {
            const int ch = static_cast<int>(joint.channels[c]);
            if (ch < 3)
                l.positions.emplace_back(cols[j] + c, ch);
            else
                l.rotations.emplace_back(cols[j] + c, ch - 3);
        }
        const auto& r = l.rotations;
        const bool distinct3 = r.size() == 3 && r[0].second != r[1].second && r[1].second != r[2].second &&
                               r[0].second != r[2].second;
        if (!r.empty() && !distinct3)
            throw UnsupportedChannelsError("joint " + joint.name + " has " + std::to_string(r.size()) +
                                           " rotation channel(s) that are not three distinct axes; "
                                           "synthesis needs 0 or 3");
    }
}

BvhPose BvhPoseCodec::decode(const BvhDocument& doc, std::size_t frame) const {
    BvhPose p;
    p.rotations.resize(joints_.size());
    p.translations.resize(joints_.size());
    const auto row = static_cast<Eigen::Index>(frame);
    for (std::size_t j = 0; j < joints_.size(); ++j) {
        const JointLayout& l = joints_[j];
        Eigen::Vector3d t = l.offset;
        for (const auto& [col, axis] : l.positions) t[axis] = doc.frames(row, static_cast<Eigen::Index>(col));
        p.translations[j] = t;
        int axes[3];
        double deg[3];
        for (std::size_t k = 0; k < l.rotations.size(); ++k) {
            axes[k] = l.rotations[k].second;
            deg[k] = doc.frames(row, static_cast<Eigen::Index>(l.rotations[k].first));
        }
        p.rotations[j] = compose_rotations(axes, deg, l.rotations.size());
    }
    return p;
}

Eigen::RowVectorXd BvhPoseCodec::encode(const BvhPose& pose, const Eigen::RowVectorXd* reference) const {
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(static_cast<Eigen::Index>(channel_count_));
    for (std::size_t j = 0; j < joints_.size(); ++j) {
        const JointLayout& l = joints_[j];
        for (const auto& [col, axis] : l.positions) row[static_cast<Eigen::Index>(col)] = pose.translations[j][axis];
        if (l.rotations.empty()) continue;
        int axes[3];
        Eigen::Vector3d ref = Eigen::Vector3d::Zero();
        for (int k = 0; k < 3; ++k) {
            axes[k] = l.rotations[static_cast<std::size_t>(k)].second;
            if (reference) ref[k] = (*reference)[static_cast<Eigen::Index>(l.rotations[static_cast<std::size_t>(k)].first)];
        }
        const Eigen::Vector3d deg = decompose_rotation(pose.rotations[j], axes, ref);
        for (int k = 0; k < 3; ++k) row[static_cast<Eigen::Index>(l.rotations[static_cast<std::size_t>(k)].first)] = deg[k];
    }
    return row;
}

}  // namespace choreoseg::motion
