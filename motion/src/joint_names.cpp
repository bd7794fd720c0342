// SPDX-License-Identifier: GPL-3.0-or-later
#include "joint_names.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace choreoseg::motion {

namespace {

// Body words a one-letter side prefix may precede (ASF "lhumerus", CMU "LHipJoint"); without
// this list "leg" would read as {Left, "eg"}.
constexpr std::array<std::string_view, 26> kBodyWords = {
    "shoulder", "collar", "clavicle", "humerus", "radius", "wrist", "hand", "elbow", "arm",
    "upperarm", "forearm", "lowerarm", "femur", "tibia", "foot", "toes", "toe", "toebase",
    "hip", "hipjoint", "knee", "ankle", "heel", "upleg", "leg", "thigh"};

bool is_sep(char c) { return c == '_' || c == '-' || c == '.' || c == ' '; }

std::string compact(std::string_view s) {
    std::string out;
    for (char c : s)
        if (!is_sep(c)) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

bool known_body_word(const std::string& s) {
    return std::find(kBodyWords.begin(), kBodyWords.end(), s) != kBodyWords.end();
}

}  // namespace

ParsedJointName parse_joint_name(std::string_view name) {
    // Namespaces: "mixamorig:", "Character1|", "Armature/".
    if (const auto cut = name.find_last_of(":|/"); cut != std::string_view::npos) name = name.substr(cut + 1);
    std::string s;
    for (char c : name) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    ParsedJointName out;
    auto take = [&](Side side, std::string_view rest) {
        out.side = side;
        out.base = compact(rest);
    };
    const std::string_view v(s);
    if (v.starts_with("left")) {
        take(Side::Left, v.substr(4));
    } else if (v.starts_with("right")) {
        take(Side::Right, v.substr(5));
    } else if (v.size() > 4 && v.ends_with("left")) {
        take(Side::Left, v.substr(0, v.size() - 4));
    } else if (v.size() > 5 && v.ends_with("right")) {
        take(Side::Right, v.substr(0, v.size() - 5));
    } else if (v.size() > 2 && (v[0] == 'l' || v[0] == 'r') && is_sep(v[1])) {
        take(v[0] == 'l' ? Side::Left : Side::Right, v.substr(2));
    } else if (v.size() > 2 && (v.back() == 'l' || v.back() == 'r') && is_sep(v[v.size() - 2])) {
        take(v.back() == 'l' ? Side::Left : Side::Right, v.substr(0, v.size() - 2));
    } else if (v.size() > 1 && (v[0] == 'l' || v[0] == 'r') && known_body_word(compact(v.substr(1)))) {
        take(v[0] == 'l' ? Side::Left : Side::Right, v.substr(1));
    } else {
        out.base = compact(v);
    }
    return out;
}

}  // namespace choreoseg::motion
