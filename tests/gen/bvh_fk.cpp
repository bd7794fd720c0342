// SPDX-License-Identifier: GPL-3.0-or-later
#include "bvh_fk.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace choreoseg::gen::test {

int FkTake::index(const std::string& name) const {
    for (std::size_t i = 0; i < joints.size(); ++i)
        if (joints[i].name == name) return static_cast<int>(i);
    throw std::runtime_error("no joint " + name);
}

FkTake parse_bvh(const std::string& text) {
    std::istringstream in(text);
    FkTake t;
    std::string tok;
    std::vector<int> stack;
    bool in_end_site = false;
    in >> tok;
    if (tok != "HIERARCHY") throw std::runtime_error("no HIERARCHY");
    while (in >> tok) {
        if (tok == "ROOT" || tok == "JOINT") {
            FkJoint j;
            in >> j.name;
            j.parent = stack.empty() ? -1 : stack.back();
            t.joints.push_back(j);
        } else if (tok == "End") {
            in >> tok;  // Site
            in_end_site = true;
        } else if (tok == "{") {
            if (!in_end_site) stack.push_back(static_cast<int>(t.joints.size()) - 1);
        } else if (tok == "}") {
            if (in_end_site)
                in_end_site = false;
            else
                stack.pop_back();
        } else if (tok == "OFFSET") {
            Eigen::Vector3d o;
            in >> o.x() >> o.y() >> o.z();
            if (!in_end_site) t.joints.back().offset = o;
        } else if (tok == "CHANNELS") {
            int n;
            in >> n;
            for (int i = 0; i < n; ++i) {
                in >> tok;
                t.joints.back().channels.push_back(tok);
            }
        } else if (tok == "MOTION") {
            break;
        }
    }
    std::size_t width = 0;
    for (const auto& j : t.joints) width += j.channels.size();
    std::string frames_word, time_word1, time_word2;
    std::size_t n;
    in >> frames_word >> n >> time_word1 >> time_word2 >> t.frame_time_s;
    if (frames_word != "Frames:" || time_word2 != "Time:")
        throw std::runtime_error("bad MOTION header");
    t.frames.assign(n, std::vector<double>(width));
    for (auto& f : t.frames)
        for (double& v : f)
            if (!(in >> v)) throw std::runtime_error("short frame data");
    return t;
}

std::vector<Eigen::Vector3d> FkTake::positions(std::size_t frame) const {
    std::vector<Eigen::Vector3d> pos(joints.size());
    std::vector<Eigen::Matrix3d> rot(joints.size());
    std::size_t c = 0;
    for (std::size_t i = 0; i < joints.size(); ++i) {
        const FkJoint& j = joints[i];
        Eigen::Vector3d local = j.offset;
        Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
        for (const std::string& ch : j.channels) {
            const double v = frames[frame][c++];
            const double rad = v * std::numbers::pi / 180.0;
            if (ch == "Xposition")
                local.x() += v;
            else if (ch == "Yposition")
                local.y() += v;
            else if (ch == "Zposition")
                local.z() += v;
            // Rotations compose in file order: the first listed is outermost.
            else if (ch == "Xrotation")
                r = r * Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
            else if (ch == "Yrotation")
                r = r * Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
            else if (ch == "Zrotation")
                r = r * Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        }
        if (j.parent < 0) {
            pos[i] = local;
            rot[i] = r;
        } else {
            const auto p = static_cast<std::size_t>(j.parent);
            pos[i] = pos[p] + rot[p] * local;
            rot[i] = rot[p] * r;
        }
    }
    return pos;
}

}  // namespace choreoseg::gen::test
