// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/fusion/timeline.h"

#include <cmath>

namespace choreoseg::fusion {

std::size_t Timeline::nearest_frame(double mocap_time_s) const {
    if (frame_count == 0) return 0;
    const double f = std::round(mocap_time_s * fps);
    if (!(f > 0.0)) return 0;
    const auto last = static_cast<double>(frame_count - 1);
    return static_cast<std::size_t>(f > last ? last : f);
}

bool Timeline::contains(double mocap_time_s) const {
    const double half_frame_s = 0.5 / fps;
    return frame_count > 0 && mocap_time_s >= -half_frame_s &&
           mocap_time_s <= duration_s() + half_frame_s;
}

}  // namespace choreoseg::fusion
