// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/report_view.h"

#include <cmath>
#include <optional>

namespace choreoseg::report {

namespace {
using motion::Role;

// Below this horizontal length (in the take's units) a frame's left-right vector is a
// degenerate pose (joints on top of one another) and says nothing about facing.
constexpr double kMinLateralLength = 1e-6;

struct Horizontal {
    double x = 0.0, z = 0.0;
    double length() const { return std::hypot(x, z); }
};

// Right minus left of one joint pair in one frame, horizontal part only.
Horizontal right_minus_left(const std::vector<float>& p, std::size_t base, std::size_t left, std::size_t right) {
    return {static_cast<double>(p[base + 3 * right]) - p[base + 3 * left],
            static_cast<double>(p[base + 3 * right + 2]) - p[base + 3 * left + 2]};
}

ViewAxes axes_for_right(Horizontal r) {
    const double n = r.length();
    r.x /= n;
    r.z /= n;
    // Forward is up x right (right-handed, y up); the front view's x grows towards the dancer's
    // left as a viewer facing them sees it, the side view's against forward.
    const Horizontal forward{r.z, -r.x};
    ViewAxes v;
    v.front = {-r.x, 0.0, -r.z};
    v.side = {-forward.x, 0.0, -forward.z};
    v.from_body = true;
    return v;
}
}  // namespace

ViewAxes view_axes(const std::vector<float>& y_up_positions, std::size_t joint_count, const motion::BodyMap& map) {
    const std::pair<Role, Role> pairs[] = {{Role::LeftHip, Role::RightHip}, {Role::LeftShoulder, Role::RightShoulder}};
    if (joint_count == 0) return {};
    const std::size_t frames = y_up_positions.size() / (3 * joint_count);
    Horizontal sum, first;
    bool have_first = false;
    std::size_t used = 0;
    for (std::size_t f = 0; f < frames; ++f) {
        const std::size_t base = 3 * joint_count * f;
        Horizontal r;
        for (const auto& [l, rt] : pairs) {
            const auto li = map[l], ri = map[rt];
            if (!li || !ri || *li >= joint_count || *ri >= joint_count) continue;
            const Horizontal d = right_minus_left(y_up_positions, base, *li, *ri);
            r.x += d.x;
            r.z += d.z;
        }
        const double n = r.length();
        if (!(n > kMinLateralLength)) continue;
        if (!have_first) first = r, have_first = true;
        sum.x += r.x / n;
        sum.z += r.z / n;
        ++used;
    }
    if (used == 0) return {};
    const double consistency = sum.length() / static_cast<double>(used);
    return axes_for_right(consistency >= kMinFacingConsistency ? sum : first);
}

}  // namespace choreoseg::report
