// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/report_joint_sides.h"

#include <optional>

namespace choreoseg::report {

namespace {
using motion::Role;

constexpr unsigned kLeftBit = 1, kRightBit = 2;

unsigned role_side_bit(Role r) {
    switch (r) {
        case Role::LeftShoulder:
        case Role::LeftElbow:
        case Role::LeftWrist:
        case Role::LeftHip:
        case Role::LeftKnee:
        case Role::LeftAnkle:
        case Role::LeftToe:
        case Role::LeftHeel:
            return kLeftBit;
        case Role::RightShoulder:
        case Role::RightElbow:
        case Role::RightWrist:
        case Role::RightHip:
        case Role::RightKnee:
        case Role::RightAnkle:
        case Role::RightToe:
        case Role::RightHeel:
            return kRightBit;
        case Role::Root:
            return 0;
    }
    return 0;
}

char side_letter(unsigned bits) {
    if (bits == kLeftBit) return 'L';
    if (bits == kRightBit) return 'R';
    return 'C';
}

// The parent of `j`, or nothing for a root or a parent index out of range.
std::optional<std::size_t> parent_of(const std::vector<int>& parents, std::size_t j,
                                     std::size_t n) {
    if (j >= parents.size() || parents[j] < 0 || static_cast<std::size_t>(parents[j]) >= n)
        return std::nullopt;
    return static_cast<std::size_t>(parents[j]);
}
}  // namespace

std::string joint_sides(const std::vector<int>& parents, std::size_t joint_count,
                        const motion::BodyMap& map) {
    std::vector<unsigned> own(joint_count, 0);
    for (std::size_t r = 0; r < motion::kRoleCount; ++r) {
        const auto j = map.joints[r];
        if (j && *j < joint_count) own[*j] |= role_side_bit(static_cast<Role>(r));
    }
    // Walks are bounded by the joint count, so a malformed hierarchy with a cycle ends.
    std::vector<unsigned> below(joint_count,
                                0);  // sides of the mapped joints at or under each joint
    for (std::size_t j = 0; j < joint_count; ++j) {
        if (!own[j]) continue;
        std::optional<std::size_t> k = j;
        for (std::size_t steps = 0; k && steps <= joint_count;
             ++steps, k = parent_of(parents, *k, joint_count))
            below[*k] |= own[j];
    }
    std::string sides(joint_count, 'C');
    for (std::size_t j = 0; j < joint_count; ++j) {
        unsigned inherited = 0;  // the side of the nearest mapped joint above, itself included
        std::optional<std::size_t> k = j;
        for (std::size_t steps = 0; k && steps <= joint_count;
             ++steps, k = parent_of(parents, *k, joint_count))
            if (own[*k]) {
                inherited = own[*k];
                break;
            }
        sides[j] = side_letter(inherited ? inherited : below[j]);
    }
    return sides;
}

}  // namespace choreoseg::report
