// SPDX-License-Identifier: GPL-3.0-or-later
// Which joint is the left elbow, whatever the file calls it; and how big and which way up
// the body is, so detector thresholds can be relative to the body rather than to units.
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "choreoseg/motion/motion.h"
#include "choreoseg/motion/parse_error.h"

namespace choreoseg::motion {

enum class Role : std::size_t {
    Root,
    LeftShoulder, RightShoulder,
    LeftElbow, RightElbow,
    LeftWrist, RightWrist,
    LeftHip, RightHip,
    LeftKnee, RightKnee,
    LeftAnkle, RightAnkle,
    LeftToe, RightToe,
    LeftHeel, RightHeel,
};
inline constexpr std::size_t kRoleCount = 17;

// JSON / command-line name: "root", "left_elbow", ...
const char* role_name(Role r);
std::optional<Role> parse_role(std::string_view name);
// Toes and heels are optional (many skeletons end at the ankle); every other role is needed.
bool role_required(Role r);

// A joint named by the user: by name, or by index when the value is a plain integer and no
// joint has that name.
struct BodyMapOverrides {
    std::map<Role, std::string> joints;
    std::string source;  // where they came from, for messages ("--joint", a profile path)
};

// Adds "left_elbow=NAME" to `overrides`; throws std::invalid_argument for a bad spec.
void add_joint_override(BodyMapOverrides& overrides, const std::string& spec);

// A JSON profile: {"left_elbow": "NAME" | index, ...}, optionally wrapped as {"joints": {...}}.
// Throws ParseError naming the file. The name "dance-with-melody-23" gives the built-in profile.
BodyMapOverrides read_body_profile(const std::string& path_or_builtin);

// The built-in profile for the Dance-with-Melody 23-point layout (by index).
BodyMapOverrides dance_with_melody_profile();

struct BodyMap {
    std::array<std::optional<std::size_t>, kRoleCount> joints{};  // joint index per role
    std::array<std::string, kRoleCount> found_by{};  // "name", "marker", "override", "profile", "topology"
    Axis up_axis = Axis::Y;
    double up_sign = 1.0;       // -1 when the skeleton stands along the negative axis
    double height = 0.0;        // typical head-to-floor extent, in source units
    std::string units = "unknown";

    std::optional<std::size_t> operator[](Role r) const { return joints[static_cast<std::size_t>(r)]; }
    bool has(Role r) const { return joints[static_cast<std::size_t>(r)].has_value(); }
    // Throws std::logic_error when the role is unmapped (only optional roles can be).
    std::size_t at(Role r) const;
};

// The error resolve_body_map throws: one line listing the roles missing, the joints found,
// and how to name them.
class BodyMapError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Resolves every role: overrides first, then optical marker labels (Vicon LSHO, LELB, LWRA...,
// marker_body_map.cpp), then joint names across conventions (Perfume,
// CMU/cgspeed, Mixamo `mixamorig:`, ASF `lhumerus`/`lradius`, Rokoko, LaFAN `LeftToe`,
// Unreal `upperarm_l`), then the skeleton's topology (the parent of a wrist is an elbow...).
// A motion with the Dance-with-Melody joint names gets that built-in profile. Also
// estimates the up axis, body height and units. Throws BodyMapError.
BodyMap resolve_body_map(const Motion& motion, const BodyMapOverrides& overrides = {});

}  // namespace choreoseg::motion
