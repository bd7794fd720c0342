// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <cmath>

#include "choreoseg/motion/detectors.h"

namespace choreoseg::motion {

std::vector<ContactInterval> detect_contacts(const FootTrack& foot, Side side, double fps, double height,
                                             const FootstepParams& p) {
    const auto n = static_cast<std::size_t>(foot.speed.size());
    std::vector<ContactInterval> out;
    if (n == 0 || !(height > 0.0)) return out;
    const double enter_speed = p.contact_speed_hps * height;
    const double release_speed = enter_speed * p.release_speed_factor;
    const double liftoff_accel = p.liftoff_accel_hps2 * height;
    const double floor_height = p.floor_contact_height_h * height;
    const double max_height = p.max_contact_height_h * height;

    std::vector<bool> contact(n, false);
    bool in_contact = false;
    for (std::size_t f = 0; f < n; ++f) {
        const auto i = static_cast<Eigen::Index>(f);
        const double v = foot.speed[i], a = foot.accel[i];
        const bool low = foot.height[i] < max_height;
        if (in_contact) {
            if (!low || v > release_speed || (a > liftoff_accel && v > enter_speed)) in_contact = false;
        } else if (v < enter_speed && low) {
            in_contact = true;
        }
        if (foot.height[i] < floor_height) in_contact = true;  // on the floor, whatever speed says
        contact[f] = in_contact;
    }

    // Run lengths; close short swings first (jitter inside one contact), then drop short contacts.
    const auto min_contact = static_cast<std::size_t>(std::lround(p.min_contact_s * fps));
    const auto min_swing = static_cast<std::size_t>(std::lround(p.min_swing_s * fps));
    std::vector<ContactInterval> raw;
    for (std::size_t f = 0; f < n; ++f) {
        if (!contact[f]) continue;
        if (!raw.empty() && raw.back().end_frame + 1 == f) {
            raw.back().end_frame = f;
        } else {
            raw.push_back({f, f, side});
        }
    }
    for (const auto& c : raw) {
        if (!out.empty() && c.start_frame - out.back().end_frame - 1 < min_swing) {
            out.back().end_frame = c.end_frame;
        } else {
            out.push_back(c);
        }
    }
    out.erase(std::remove_if(out.begin(), out.end(),
                             [&](const ContactInterval& c) { return c.end_frame - c.start_frame + 1 < min_contact; }),
              out.end());
    return out;
}

}  // namespace choreoseg::motion
