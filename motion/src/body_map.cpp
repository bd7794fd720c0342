// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/body_map.h"

#include <algorithm>
#include <charconv>
#include <vector>

#include "body_scale.h"
#include "choreoseg/motion/dwm_json_reader.h"
#include "joint_names.h"
#include "marker_body_map.h"

namespace choreoseg::motion {

namespace {

constexpr std::array<const char*, kRoleCount> kRoleNames = {
    "root",       "left_shoulder", "right_shoulder", "left_elbow", "right_elbow", "left_wrist",
    "right_wrist", "left_hip",     "right_hip",      "left_knee",  "right_knee",  "left_ankle",
    "right_ankle", "left_toe",     "right_toe",      "left_heel",  "right_heel"};

std::size_t idx(Role r) { return static_cast<std::size_t>(r); }

// Base names per limb role, most specific first: a Mixamo "LeftShoulder" is the clavicle and
// "LeftArm" the shoulder joint, while Perfume's "RightShoulder" sits under a "RightCollar", so
// "arm" must win over "shoulder" whenever both exist.
struct LimbNames {
    Role left, right;
    std::vector<std::string> bases;
};

const std::vector<LimbNames>& limb_names() {
    static const std::vector<LimbNames> kLimbs = {
        {Role::LeftShoulder, Role::RightShoulder, {"upperarm", "arm", "humerus", "shoulder"}},
        {Role::LeftElbow, Role::RightElbow, {"forearm", "lowerarm", "elbow", "radius"}},
        {Role::LeftWrist, Role::RightWrist, {"wrist", "hand"}},
        {Role::LeftHip, Role::RightHip, {"upleg", "upperleg", "thigh", "femur", "hip"}},
        {Role::LeftKnee, Role::RightKnee, {"knee", "lowerleg", "shin", "calf", "tibia", "leg"}},
        {Role::LeftAnkle, Role::RightAnkle, {"ankle", "foot"}},
        {Role::LeftToe, Role::RightToe, {"toebase", "toe", "toes", "ball"}},
        {Role::LeftHeel, Role::RightHeel, {"heel"}},
    };
    return kLimbs;
}

const std::vector<std::string> kRootBases = {"hips", "pelvis", "hip", "root"};

std::optional<std::size_t> find_joint(const Motion& m, const std::string& ref) {
    for (std::size_t j = 0; j < m.joint_names.size(); ++j)
        if (m.joint_names[j] == ref) return j;
    std::size_t index = 0;
    const auto [ptr, ec] = std::from_chars(ref.data(), ref.data() + ref.size(), index);
    if (ec == std::errc() && ptr == ref.data() + ref.size() && index < m.joint_names.size()) return index;
    return std::nullopt;
}

void apply_overrides(const Motion& m, const BodyMapOverrides& o, const std::string& how, BodyMap& map) {
    for (const auto& [role, ref] : o.joints) {
        const auto j = find_joint(m, ref);
        if (!j)
            throw BodyMapError(std::string("no joint named '") + ref + "' for " + role_name(role) +
                               (o.source.empty() ? "" : " (from " + o.source + ")"));
        map.joints[idx(role)] = *j;
        map.found_by[idx(role)] = how;
    }
}

void resolve_by_name(const Motion& m, BodyMap& map) {
    std::vector<ParsedJointName> parsed;
    parsed.reserve(m.joint_names.size());
    for (const auto& n : m.joint_names) parsed.push_back(parse_joint_name(n));
    auto first_match = [&](std::optional<Side> side, const std::string& base) -> std::optional<std::size_t> {
        for (std::size_t j = 0; j < parsed.size(); ++j)
            if (parsed[j].side == side && parsed[j].base == base) return j;
        return std::nullopt;
    };
    auto set = [&](Role r, std::optional<std::size_t> j) {
        if (!map.joints[idx(r)] && j) {
            map.joints[idx(r)] = j;
            map.found_by[idx(r)] = "name";
        }
    };
    for (const auto& base : kRootBases)
        if (auto j = first_match(std::nullopt, base)) {
            set(Role::Root, j);
            break;
        }
    for (const LimbNames& limb : limb_names()) {
        for (Side side : {Side::Left, Side::Right}) {
            const Role role = side == Side::Left ? limb.left : limb.right;
            for (const auto& base : limb.bases)
                if (auto j = first_match(side, base)) {
                    set(role, j);
                    break;
                }
        }
    }
}

// Fills a role from its neighbour in the chain when names did not: the parent of a wrist is
// an elbow, the parent of an elbow a shoulder, the only child of an ankle a toe...
void resolve_by_topology(const Motion& m, BodyMap& map) {
    if (m.parents.size() != m.joint_names.size()) return;
    auto only_child = [&](std::size_t j) -> std::optional<std::size_t> {
        std::optional<std::size_t> child;
        for (std::size_t k = 0; k < m.parents.size(); ++k)
            if (m.parents[k] == static_cast<int>(j)) {
                if (child) return std::nullopt;
                child = k;
            }
        return child;
    };
    auto parent = [&](std::size_t j) -> std::optional<std::size_t> {
        if (m.parents[j] < 0) return std::nullopt;
        return static_cast<std::size_t>(m.parents[j]);
    };
    auto fill = [&](Role r, std::optional<std::size_t> j) {
        if (!map.joints[idx(r)] && j) {
            map.joints[idx(r)] = j;
            map.found_by[idx(r)] = "topology";
        }
    };
    if (!map.has(Role::Root))
        for (std::size_t j = 0; j < m.parents.size(); ++j)
            if (m.parents[j] < 0) {
                fill(Role::Root, j);
                break;
            }
    // Chains from the body outwards; two passes let a filled role fill its neighbour.
    const std::array<std::array<Role, 3>, 4> chains = {{
        {Role::LeftShoulder, Role::LeftElbow, Role::LeftWrist},
        {Role::RightShoulder, Role::RightElbow, Role::RightWrist},
        {Role::LeftHip, Role::LeftKnee, Role::LeftAnkle},
        {Role::RightHip, Role::RightKnee, Role::RightAnkle},
    }};
    for (int pass = 0; pass < 2; ++pass) {
        for (const auto& c : chains) {
            for (std::size_t k = 1; k < 3; ++k) {
                if (auto inner = map[c[k]]) fill(c[k - 1], parent(*inner));
                if (auto outer = map[c[k - 1]]) fill(c[k], only_child(*outer));
            }
        }
    }
    if (auto a = map[Role::LeftAnkle]) fill(Role::LeftToe, only_child(*a));
    if (auto a = map[Role::RightAnkle]) fill(Role::RightToe, only_child(*a));
}

bool is_dance_with_melody_layout(const Motion& m) { return m.joint_names == dwm_joint_names(); }

}  // namespace

const char* role_name(Role r) { return kRoleNames[idx(r)]; }

std::optional<Role> parse_role(std::string_view name) {
    for (std::size_t i = 0; i < kRoleCount; ++i)
        if (name == kRoleNames[i]) return static_cast<Role>(i);
    return std::nullopt;
}

bool role_required(Role r) {
    return r != Role::LeftToe && r != Role::RightToe && r != Role::LeftHeel && r != Role::RightHeel;
}

std::size_t BodyMap::at(Role r) const {
    if (!joints[idx(r)]) throw std::logic_error(std::string("body role not mapped: ") + role_name(r));
    return *joints[idx(r)];
}

BodyMap resolve_body_map(const Motion& motion, const BodyMapOverrides& overrides) {
    BodyMap map;
    apply_overrides(motion, overrides, "override", map);
    if (is_dance_with_melody_layout(motion)) apply_overrides(motion, dance_with_melody_profile(), "profile", map);
    resolve_by_marker_labels(motion, map);
    resolve_by_name(motion, map);
    resolve_by_topology(motion, map);

    std::string missing;
    for (std::size_t i = 0; i < kRoleCount; ++i) {
        const Role r = static_cast<Role>(i);
        if (role_required(r) && !map.joints[i]) missing += std::string(missing.empty() ? "" : ", ") + role_name(r);
    }
    if (!missing.empty()) {
        std::string found;
        for (const auto& n : motion.joint_names) found += (found.empty() ? "" : " ") + n;
        throw BodyMapError("cannot find the body role(s) " + missing + " among the " +
                           std::to_string(motion.joint_count()) + " joints [" + found +
                           "]; name them with --joint ROLE=JOINT (e.g. --joint left_elbow=" +
                           (motion.joint_names.empty() ? std::string("NAME") : motion.joint_names.back()) +
                           ") or a JSON profile (--profile FILE: {\"left_elbow\": \"NAME\", ...})");
    }
    estimate_body_scale(motion, map);
    if (motion.units != "unknown") map.units = motion.units;
    return map;
}

}  // namespace choreoseg::motion
