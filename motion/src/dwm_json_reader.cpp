// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/dwm_json_reader.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "choreoseg/core/input_limits.h"
#include "choreoseg/core/json_scan.h"
#include "text_file.h"

namespace choreoseg::motion {

namespace {

using nlohmann::json;

// Refused before parsing: see json_too_deep_at.
void check_nesting(std::string_view text, const std::string& name, int max_depth) {
    if (const auto at = json_too_deep_at(text, max_depth))
        throw ParseError(name, line_of_byte(text, *at), "JSON nested deeper than " + std::to_string(max_depth) + " levels");
}

// Parent of each point in the inferred layout; -1 where no bone is known (the two extra
// points near the hands, and the pelvis which is the root).
const std::vector<int>& dwm_parents() {
    static const std::vector<int> kParents = {1, 2, -1, 2,  3,  4,  5,  2,  7,  8,  9,  9,
                                              2, 12, 13, 14, 2, 16, 17, 18, 18, -1, -1};
    return kParents;
}

Eigen::Vector3d point(const json& v, const std::string& name, const std::string& where) {
    if (!v.is_array() || v.size() != 3) throw ParseError(name, where + " is not an [x, y, z] triple");
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) {
        if (!v[static_cast<std::size_t>(k)].is_number()) throw ParseError(name, where + " has a non-numeric coordinate");
        p[k] = v[static_cast<std::size_t>(k)].get<double>();
        if (!std::isfinite(p[k])) throw ParseError(name, where + " has a non-finite coordinate");
    }
    return p;
}

}  // namespace

const std::vector<std::string>& dwm_joint_names() {
    static const std::vector<std::string> kNames = {
        "head_top",      "head",         "pelvis",      "right_shoulder", "right_elbow", "right_wrist",
        "right_hand",    "right_hip",    "right_knee",  "right_ankle",    "right_heel",  "right_toe",
        "left_shoulder", "left_elbow",   "left_wrist",  "left_hand",      "left_hip",    "left_knee",
        "left_ankle",    "left_heel",    "left_toe",    "extra_21",       "extra_22"};
    return kNames;
}

Motion parse_dwm_json(std::string_view text, const std::string& name, double fps) {
    if (!(fps > 0.0) || !std::isfinite(fps)) throw ParseError(name, "frame rate must be positive");
    check_nesting(text, name, input_limits().max_json_depth);
    json doc;
    try {
        doc = json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        throw ParseError(name, line_of_byte(text, e.byte > 0 ? e.byte - 1 : 0), "invalid JSON: " + json_error_reason(e.what()));
    } catch (const json::exception& e) {
        // Not a syntax error but still the file's fault, e.g. a number beyond double's range
        // (out_of_range.406, found by fuzzing); nlohmann gives no position for these.
        throw ParseError(name, "invalid JSON: " + json_error_reason(e.what()));
    }
    if (!doc.is_object() || !doc.contains("skeletons") || !doc.contains("center"))
        throw ParseError(name, 1, "not a Dance-with-Melody skeletons file: expected an object with \"center\" and \"skeletons\"");
    const json& sk = doc["skeletons"];
    const json& center = doc["center"];
    if (!sk.is_array() || !center.is_array()) throw ParseError(name, 1, "\"skeletons\" and \"center\" must be arrays");
    if (sk.size() != center.size())
        throw ParseError(name, 1, "\"skeletons\" has " + std::to_string(sk.size()) + " frames but \"center\" has " +
                                      std::to_string(center.size()));
    if (doc.contains("length")) {
        if (!doc["length"].is_number_integer() || doc["length"].get<long long>() != static_cast<long long>(sk.size()))
            throw ParseError(name, 1, "\"length\" does not match the " + std::to_string(sk.size()) + " frames present");
    }
    Motion m;
    m.fps = fps;
    m.joint_names = dwm_joint_names();
    m.parents = dwm_parents();
    m.up_axis = Axis::Y;
    m.units = "cm";
    m.positions.resize(static_cast<Eigen::Index>(sk.size()), static_cast<Eigen::Index>(3 * kDwmJointCount));
    for (std::size_t f = 0; f < sk.size(); ++f) {
        const std::string frame = "frame " + std::to_string(f);
        const Eigen::Vector3d c = point(center[f], name, frame + " center");
        if (!sk[f].is_array() || sk[f].size() != kDwmJointCount)
            throw ParseError(name, frame + " does not hold " + std::to_string(kDwmJointCount) + " points");
        for (std::size_t j = 0; j < kDwmJointCount; ++j) {
            const Eigen::Vector3d p = point(sk[f][j], name, frame + " point " + std::to_string(j)) + c;
            m.positions.block<1, 3>(static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(3 * j)) = p.transpose();
        }
    }
    return m;
}

Motion read_dwm_json(const std::string& path, double fps) { return parse_dwm_json(read_text_file(path), path, fps); }

}  // namespace choreoseg::motion
