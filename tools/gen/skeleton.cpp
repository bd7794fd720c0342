// SPDX-License-Identifier: GPL-3.0-or-later
#include "gen/skeleton.h"

namespace choreoseg::gen {

using motion::BvhJoint;
using motion::Channel;

const BodyDims& body_dims() {
    static const BodyDims d;
    return d;
}

motion::BvhDocument make_skeleton() {
    const BodyDims& d = body_dims();
    const std::vector<Channel> rot = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
    motion::BvhDocument doc;
    auto add = [&](const char* name, int parent, Eigen::Vector3d offset) {
        BvhJoint j;
        j.name = name;
        j.parent = parent;
        j.offset = offset;
        j.channels = rot;
        doc.joints.push_back(j);
        return static_cast<int>(doc.joints.size()) - 1;
    };
    auto end_site = [&](int joint, Eigen::Vector3d offset) {
        doc.joints[static_cast<std::size_t>(joint)].has_end_site = true;
        doc.joints[static_cast<std::size_t>(joint)].end_site = offset;
    };
    add("Hips", -1, {0, 0, 0});
    doc.joints[0].channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                              Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
    add("Spine", kHips, {0, 8, 0});
    add("Chest", kSpine, {0, 16, 0});
    add("Neck", kChest, {0, 24, 0});
    end_site(add("Head", kNeck, {0, 9, 0}), {0, 18, 0});
    for (int side : {+1, -1}) {
        const double s = side;
        const int shoulder =
            add(side > 0 ? "LeftShoulder" : "RightShoulder", kChest, {4 * s, 20, 0});
        const int arm = add(side > 0 ? "LeftArm" : "RightArm", shoulder, {13 * s, 0, 0});
        const int fore = add(side > 0 ? "LeftForeArm" : "RightForeArm", arm, {28 * s, 0, 0});
        end_site(add(side > 0 ? "LeftHand" : "RightHand", fore, {25 * s, 0, 0}), {17 * s, 0, 0});
    }
    for (int side : {+1, -1}) {
        const double s = side;
        const int up = add(side > 0 ? "LeftUpLeg" : "RightUpLeg", kHips,
                           {d.hip_half_width_cm * s, -d.hip_drop_cm, 0});
        const int leg = add(side > 0 ? "LeftLeg" : "RightLeg", up, {0, -d.thigh_cm, 0});
        const int foot = add(side > 0 ? "LeftFoot" : "RightFoot", leg, {0, -d.shin_cm, 0});
        end_site(add(side > 0 ? "LeftToeBase" : "RightToeBase", foot,
                     {0, -(d.ankle_height_cm - 2.0), d.toe_forward_cm}),
                 {0, 0, 6});
    }
    return doc;
}

}  // namespace choreoseg::gen
