// SPDX-License-Identifier: GPL-3.0-or-later
#include "body_scale.h"

#include <algorithm>
#include <cmath>
#include <vector>
#include "choreoseg/core/median.h"

namespace choreoseg::motion {

namespace {

// Enough frames for a stable median; more only costs time on long takes.
constexpr std::size_t kMaxSampledFrames = 400;

// Head-joint height ranges a standing adult has in each unit (about 1.2-2.2 m of body; the
// highest joint is the head joint, below the crown).
struct UnitRange {
    const char* name;
    double lo, hi;
};
constexpr UnitRange kUnitRanges[] = {{"m", 1.0, 2.1}, {"in", 50.0, 80.0}, {"cm", 100.0, 210.0}, {"mm", 1000.0, 2100.0}};

}  // namespace

void estimate_body_scale(const Motion& m, BodyMap& map) {
    const std::size_t nf = m.frame_count();
    if (nf == 0 || m.joint_count() == 0) return;
    const std::size_t step = std::max<std::size_t>(1, nf / kMaxSampledFrames);

    // Up: the axis the shoulders sit above the ankles along, on average over the take.
    Eigen::Vector3d torso = Eigen::Vector3d::Zero();
    for (std::size_t f = 0; f < nf; f += step) {
        const Eigen::Vector3d shoulders = 0.5 * (m.position(f, map.at(Role::LeftShoulder)) + m.position(f, map.at(Role::RightShoulder)));
        const Eigen::Vector3d ankles = 0.5 * (m.position(f, map.at(Role::LeftAnkle)) + m.position(f, map.at(Role::RightAnkle)));
        torso += shoulders - ankles;
    }
    Eigen::Index axis = 0;
    torso.cwiseAbs().maxCoeff(&axis);
    map.up_axis = static_cast<Axis>(axis);
    map.up_sign = torso[axis] < 0 ? -1.0 : 1.0;

    // Height: the median over frames of the body's extent along up (crouches and jumps are
    // the minority of a dance, so the median is close to standing height).
    std::vector<double> extents;
    for (std::size_t f = 0; f < nf; f += step) {
        double lo = INFINITY, hi = -INFINITY;
        for (std::size_t j = 0; j < m.joint_count(); ++j) {
            const double v = m.positions(static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(3 * j) + axis);
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        extents.push_back(hi - lo);
    }
    map.height = median(std::move(extents));
    map.units = "unknown";
    for (const auto& u : kUnitRanges)
        if (map.height >= u.lo && map.height <= u.hi) map.units = u.name;
}

}  // namespace choreoseg::motion
