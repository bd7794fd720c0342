// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <cmath>

#include "choreoseg/motion/detectors.h"

namespace choreoseg::motion {

std::vector<MotionBeat> detect_motion_beats(const Eigen::VectorXd& we, double fps, const MotionBeatParams& p) {
    std::vector<MotionBeat> out;
    const Eigen::Index n = we.size();
    if (n < 3) return out;
    const auto half_smooth = static_cast<Eigen::Index>(std::lround(p.smoothing_s * fps / 2.0));
    Eigen::VectorXd s(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::Index lo = std::max<Eigen::Index>(0, i - half_smooth), hi = std::min<Eigen::Index>(n - 1, i + half_smooth);
        s[i] = we.segment(lo, hi - lo + 1).mean();
    }
    const auto w = std::max<Eigen::Index>(1, static_cast<Eigen::Index>(std::lround(p.half_window_s * fps)));
    for (Eigen::Index i = 1; i + 1 < n; ++i) {
        const Eigen::Index lo = std::max<Eigen::Index>(0, i - w), hi = std::min<Eigen::Index>(n - 1, i + w);
        // The window must lie inside the take: a minimum at the edge may continue beyond it.
        if (i - w < 0 || i + w > n - 1) continue;
        bool is_min = true;
        double left_max = s[i], right_max = s[i];
        for (Eigen::Index k = lo; k <= hi && is_min; ++k) {
            if (k < i) left_max = std::max(left_max, s[k]);
            if (k > i) right_max = std::max(right_max, s[k]);
            // Strictly lower than everything before it in the window and not higher after, so
            // a flat bottom yields one beat (its first frame).
            if (k < i && s[k] <= s[i]) is_min = false;
            if (k > i && s[k] < s[i]) is_min = false;
        }
        const double prominence = std::min(left_max, right_max) - s[i];
        if (is_min && prominence >= p.min_prominence_rad_s) out.push_back({static_cast<std::size_t>(i), s[i]});
    }
    return out;
}

}  // namespace choreoseg::motion
