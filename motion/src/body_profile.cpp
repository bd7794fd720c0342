// SPDX-License-Identifier: GPL-3.0-or-later
// Body-map overrides from the command line and from JSON profiles.
#include <nlohmann/json.hpp>

#include "choreoseg/motion/body_map.h"
#include "choreoseg/motion/parse_error.h"
#include "text_file.h"
#include "choreoseg/core/input_limits.h"
#include "choreoseg/core/json_scan.h"
#include "choreoseg/core/quote_input.h"

namespace choreoseg::motion {

namespace {
constexpr const char* kDwmProfileName = "dance-with-melody-23";

std::string valid_roles() {
    std::string s;
    for (std::size_t i = 0; i < kRoleCount; ++i) s += std::string(i ? ", " : "") + role_name(static_cast<Role>(i));
    return s;
}
}  // namespace

void add_joint_override(BodyMapOverrides& overrides, const std::string& spec) {
    const auto eq = spec.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
        throw std::invalid_argument("--joint expects ROLE=JOINT, got " + quote_input(spec));
    const auto role = parse_role(spec.substr(0, eq));
    if (!role) throw std::invalid_argument("unknown body role " + quote_input(spec.substr(0, eq)) + " (roles: " + valid_roles() + ")");
    overrides.joints[*role] = spec.substr(eq + 1);
    if (overrides.source.empty()) overrides.source = "--joint";
}

BodyMapOverrides dance_with_melody_profile() {
    // Point indices from shared/data/dance_with_melody/SOURCES.md; sides from the geometry.
    BodyMapOverrides o;
    o.source = kDwmProfileName;
    const std::pair<Role, int> kIndices[] = {
        {Role::Root, 2},        {Role::RightShoulder, 3}, {Role::RightElbow, 4}, {Role::RightWrist, 5},
        {Role::RightHip, 7},    {Role::RightKnee, 8},     {Role::RightAnkle, 9}, {Role::RightHeel, 10},
        {Role::RightToe, 11},   {Role::LeftShoulder, 12}, {Role::LeftElbow, 13}, {Role::LeftWrist, 14},
        {Role::LeftHip, 16},    {Role::LeftKnee, 17},     {Role::LeftAnkle, 18}, {Role::LeftHeel, 19},
        {Role::LeftToe, 20}};
    for (const auto& [role, index] : kIndices) o.joints[role] = std::to_string(index);
    return o;
}

BodyMapOverrides read_body_profile(const std::string& path) {
    if (path == kDwmProfileName) return dance_with_melody_profile();
    const std::string text = read_text_file(path);
    if (const auto at = json_too_deep_at(text, input_limits().max_json_depth))
        throw ParseError(path, line_of_byte(text, *at),
                         "JSON nested deeper than " + std::to_string(input_limits().max_json_depth) + " levels");
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw ParseError(path, line_of_byte(text, e.byte > 0 ? e.byte - 1 : 0), "invalid JSON body profile");
    } catch (const nlohmann::json::exception& e) {
        throw ParseError(path, "invalid JSON body profile: " + json_error_reason(e.what()));
    }
    if (doc.is_object() && doc.contains("joints")) doc = doc["joints"];
    if (!doc.is_object()) throw ParseError(path, 1, "a body profile is a JSON object {\"left_elbow\": \"NAME\", ...}");
    BodyMapOverrides o;
    o.source = path;
    for (const auto& [key, value] : doc.items()) {
        const auto role = parse_role(key);
        if (!role) throw ParseError(path, "unknown body role " + quote_input(key) + " (roles: " + valid_roles() + ")");
        if (value.is_string()) {
            o.joints[*role] = value.get<std::string>();
        } else if (value.is_number_unsigned()) {
            o.joints[*role] = std::to_string(value.get<std::size_t>());
        } else {
            throw ParseError(path, "role " + quote_input(key) + " must name a joint (a string) or give its index");
        }
    }
    return o;
}

}  // namespace choreoseg::motion
