// SPDX-License-Identifier: GPL-3.0-or-later
// A stick-figure dancer built directly from positions, whose elbow angles and footfalls are
// chosen by the test: ground truth by construction, at any frame rate and scale.
#pragma once

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "choreoseg/motion/motion.h"

namespace choreoseg::test {

struct DancerScript {
    double fps = 40.0;
    double duration_s = 8.0;
    double scale = 1.0;  // 1 = centimetres, 0.01 = metres
    std::function<double(double)> left_elbow_deg = [](double) { return 150.0; };
    std::function<double(double)> right_elbow_deg = [](double) { return 150.0; };
    std::vector<double> left_touchdowns_s;   // the foot lands here after a swing
    std::vector<double> right_touchdowns_s;
    double swing_s = 0.3;  // each swing ends at its touch-down
    double step_cm = 30.0;
    double lift_cm = 12.0;
};

// Joint names follow Perfume's convention.
inline const std::vector<std::string>& dancer_joint_names() {
    static const std::vector<std::string> kNames = {
        "Hips",         "Chest",      "Head",       "LeftShoulder", "LeftElbow", "LeftWrist",
        "RightShoulder", "RightElbow", "RightWrist", "LeftHip",     "LeftKnee",  "LeftAnkle",
        "LeftToe",      "RightHip",   "RightKnee",  "RightAnkle",   "RightToe"};
    return kNames;
}

inline motion::Motion build_dancer(const DancerScript& s) {
    using Eigen::Vector3d;
    motion::Motion m;
    m.fps = s.fps;
    m.joint_names = dancer_joint_names();
    m.parents = {-1, 0, 1, 1, 3, 4, 1, 6, 7, 0, 9, 10, 11, 0, 13, 14, 15};
    const auto n = static_cast<Eigen::Index>(std::lround(s.duration_s * s.fps)) + 1;
    m.positions.resize(n, 3 * static_cast<Eigen::Index>(m.joint_names.size()));

    // Forward position of a foot at time t: it advances one step per swing, smoothly.
    auto foot = [&](const std::vector<double>& downs, double t, double& forward, double& lift) {
        forward = 0.0;
        lift = 0.0;
        for (double td : downs) {
            const double start = td - s.swing_s;
            if (t >= td) {
                forward += s.step_cm;
            } else if (t > start) {
                const double u = (t - start) / s.swing_s;  // 0..1 through the swing
                forward += s.step_cm * (1.0 - std::cos(M_PI * u)) / 2.0;
                lift = s.lift_cm * std::sin(M_PI * u);
            }
        }
    };
    for (Eigen::Index f = 0; f < n; ++f) {
        const double t = static_cast<double>(f) / s.fps;
        std::vector<Vector3d> p(m.joint_names.size());
        // The body travels with its feet: the pelvis stays midway between them.
        double fl = 0, fr = 0, unused = 0;
        foot(s.left_touchdowns_s, t, fl, unused);
        foot(s.right_touchdowns_s, t, fr, unused);
        const double body = (fl + fr) / 2.0;
        p[0] = {0, 95, body};
        p[1] = {0, 125, body};
        p[2] = {0, 160, body};
        auto arm = [&](std::size_t sh, double x, double elbow_deg) {
            p[sh] = {x, 140, body};
            p[sh + 1] = p[sh] + Vector3d(0, -28, 0);
            const double bend = (180.0 - elbow_deg) * M_PI / 180.0;  // 0 = straight arm
            p[sh + 2] = p[sh + 1] + 25.0 * Vector3d(0, -std::cos(bend), std::sin(bend));
        };
        arm(3, 18, s.left_elbow_deg(t));
        arm(6, -18, s.right_elbow_deg(t));
        auto leg = [&](std::size_t hip, double x, const std::vector<double>& downs) {
            double fwd = 0, lift = 0;
            foot(downs, t, fwd, lift);
            p[hip] = {x, 90, body};
            p[hip + 2] = {x, 8 + lift, fwd};          // ankle
            p[hip + 3] = {x, 2 + lift, fwd + 14};     // toe
            p[hip + 1] = {x, 49 + lift / 2, (fwd + body) / 2 + 4};  // knee, bent a little forward
        };
        leg(9, 10, s.left_touchdowns_s);
        leg(13, -10, s.right_touchdowns_s);
        for (std::size_t j = 0; j < p.size(); ++j)
            m.positions.block<1, 3>(f, static_cast<Eigen::Index>(3 * j)) = (s.scale * p[j]).transpose();
    }
    return m;
}

}  // namespace choreoseg::test
