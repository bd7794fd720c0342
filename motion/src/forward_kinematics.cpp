// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/forward_kinematics.h"

#include <Eigen/Geometry>
#include <cmath>

namespace choreoseg::motion {

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

// Right-multiplies m by a rotation of `deg` degrees about one axis, without building a matrix.
void rotate_about(Eigen::Matrix3d& m, int axis, double deg) {
    const double a = deg * kDegToRad;
    const double c = std::cos(a), s = std::sin(a);
    const int i = (axis + 1) % 3, k = (axis + 2) % 3;  // the two columns the rotation mixes
    const Eigen::Vector3d ci = m.col(i), ck = m.col(k);
    m.col(i) = c * ci + s * ck;
    m.col(k) = -s * ci + c * ck;
}

// Some ASF-converted files (CMU's Indian_Dance_Odissi005) write *world* positions into the
// position channels of non-root joints. The OFFSET is the bone as the skeleton defines it, so
// in frame 0 compare the bone length each reading implies with the OFFSET's length and take
// the reading that agrees; Mixamo's local translations match exactly.
std::vector<bool> world_position_channels(const BvhDocument& doc, const std::vector<std::size_t>& col,
                                          const std::vector<Eigen::Vector3d>& frame0_world) {
    std::vector<bool> world(doc.joints.size(), false);
    if (doc.frames.rows() == 0) return world;
    for (std::size_t j = 0; j < doc.joints.size(); ++j) {
        const BvhJoint& joint = doc.joints[j];
        if (joint.parent < 0) continue;
        Eigen::Vector3d chan = joint.offset;
        int seen = 0;
        for (std::size_t c = 0; c < joint.channels.size(); ++c) {
            const int ch = static_cast<int>(joint.channels[c]);
            if (ch < 3) {
                chan[ch] = doc.frames(0, static_cast<Eigen::Index>(col[j] + c));
                ++seen;
            }
        }
        if (seen < 3) continue;
        const double bone = joint.offset.norm();
        const double as_local = std::abs(chan.norm() - bone);
        const double as_world = std::abs((chan - frame0_world[static_cast<std::size_t>(joint.parent)]).norm() - bone);
        world[j] = as_world < as_local;
    }
    return world;
}

}  // namespace

Motion forward_kinematics(const BvhDocument& doc) {
    Motion m;
    m.fps = doc.fps();
    const std::size_t nj = doc.joints.size();
    m.joint_names.reserve(nj);
    m.parents.reserve(nj);
    for (const auto& j : doc.joints) {
        m.joint_names.push_back(j.name);
        m.parents.push_back(j.parent);
    }
    const Eigen::Index nf = doc.frames.rows();
    m.positions.resize(nf, static_cast<Eigen::Index>(3 * nj));
    const std::vector<std::size_t> col = doc.channel_offsets();

    std::vector<Eigen::Matrix3d> world_rot(nj);
    std::vector<Eigen::Vector3d> world_pos(nj);
    std::vector<bool> world_channels(nj, false);
    auto solve_frame = [&](Eigen::Index f) {
        for (std::size_t j = 0; j < nj; ++j) {
            const BvhJoint& joint = doc.joints[j];
            Eigen::Vector3d local_pos = joint.offset;
            Eigen::Matrix3d local_rot = Eigen::Matrix3d::Identity();
            for (std::size_t c = 0; c < joint.channels.size(); ++c) {
                const double v = doc.frames(f, static_cast<Eigen::Index>(col[j] + c));
                const int ch = static_cast<int>(joint.channels[c]);
                if (ch < 3) {
                    local_pos[ch] = v;
                } else {
                    rotate_about(local_rot, ch - 3, v);
                }
            }
            if (joint.parent < 0) {
                world_rot[j] = local_rot;
                world_pos[j] = local_pos;
                continue;
            }
            const auto p = static_cast<std::size_t>(joint.parent);
            world_pos[j] = world_channels[j] ? local_pos : Eigen::Vector3d(world_pos[p] + world_rot[p] * local_pos);
            world_rot[j] = world_rot[p] * local_rot;
        }
    };
    if (nf > 0) {
        solve_frame(0);  // reading every position channel as local, to decide which are world
        world_channels = world_position_channels(doc, col, world_pos);
    }
    for (Eigen::Index f = 0; f < nf; ++f) {
        solve_frame(f);
        for (std::size_t j = 0; j < nj; ++j)
            m.positions.block<1, 3>(f, static_cast<Eigen::Index>(3 * j)) = world_pos[j].transpose();
    }
    return m;
}

}  // namespace choreoseg::motion
