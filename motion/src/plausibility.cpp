// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/plausibility.h"

#include <cstdio>

namespace choreoseg::motion {

double resting_foot_fraction(const MotionFeatures& f, const BodyMap& map, const FootstepParams& p) {
    const Eigen::Index n = f.left_foot.speed.size();
    if (n == 0 || !(map.height > 0.0)) return 0.0;
    const double limit = p.contact_speed_hps * map.height;
    const Eigen::ArrayXd slower = f.left_foot.speed.cwiseMin(f.right_foot.speed).array();
    return (slower < limit).cast<double>().mean();
}

std::vector<std::string> plausibility_warnings(const MotionFeatures& f, const BodyMap& map, const DetectorParams& p) {
    std::vector<std::string> out;
    char buf[320];
    if (f.frame_count() > 1) {
        const double rest = resting_foot_fraction(f, map, p.footsteps);
        if (rest < kMinRestingFootFraction) {
            std::snprintf(buf, sizeof buf,
                          "a foot is at rest in only %.0f%% of frames (expected most): the frame rate (%.4g fps) "
                          "may be wrong (pass --fps if you know the real one), or the feet slide",
                          100.0 * rest, f.fps);
            out.emplace_back(buf);
        }
    }
    if (map.units == "unknown") {
        std::snprintf(buf, sizeof buf,
                      "body height %.4g matches no usual unit (m, cm, mm, in); thresholds are relative to it anyway",
                      map.height);
        out.emplace_back(buf);
    }
    return out;
}

}  // namespace choreoseg::motion
