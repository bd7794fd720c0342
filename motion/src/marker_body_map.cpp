// SPDX-License-Identifier: GPL-3.0-or-later
#include "marker_body_map.h"

#include <cctype>
#include <string>
#include <string_view>
#include <vector>

namespace choreoseg::motion {

namespace {

struct MarkerRole {
    Role role;
    std::vector<std::string_view> labels;  // first present wins
};

// The wrist is one of the two wrist-bar markers (LWRA thumb side, LWRB little-finger side),
// not their midpoint: the body map names existing points, and the 2-3 cm between them moves
// the elbow angle by a few degrees, the same on both arms. The hip is the front pelvis marker
// (ASIS, called front waist in some marker sets). The root anchors only the torso bones of
// weight effort, so a central back marker serves: the sacrum where the set has one, else
// T10 (mid back).
const std::vector<MarkerRole>& marker_roles() {
    static const std::vector<MarkerRole> kRoles = {
        {Role::Root, {"SACR", "T10"}},
        {Role::LeftShoulder, {"LSHO"}},       {Role::RightShoulder, {"RSHO"}},
        {Role::LeftElbow, {"LELB"}},          {Role::RightElbow, {"RELB"}},
        {Role::LeftWrist, {"LWRA", "LWRB"}},  {Role::RightWrist, {"RWRA", "RWRB"}},
        {Role::LeftHip, {"LASI", "LFWT"}},    {Role::RightHip, {"RASI", "RFWT"}},
        {Role::LeftKnee, {"LKNE"}},           {Role::RightKnee, {"RKNE"}},
        {Role::LeftAnkle, {"LANK"}},          {Role::RightAnkle, {"RANK"}},
        {Role::LeftToe, {"LTOE"}},            {Role::RightToe, {"RTOE"}},
        {Role::LeftHeel, {"LHEE"}},           {Role::RightHeel, {"RHEE"}},
    };
    return kRoles;
}

std::string marker_key(std::string_view label) {
    if (const auto cut = label.find_last_of(':'); cut != std::string_view::npos) label = label.substr(cut + 1);
    std::string out;
    for (char c : label) out += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return out;
}

}  // namespace

void resolve_by_marker_labels(const Motion& m, BodyMap& map) {
    std::vector<std::string> keys;
    keys.reserve(m.joint_names.size());
    for (const auto& n : m.joint_names) keys.push_back(marker_key(n));
    for (const MarkerRole& mr : marker_roles()) {
        const auto r = static_cast<std::size_t>(mr.role);
        if (map.joints[r]) continue;
        for (std::string_view label : mr.labels) {
            std::optional<std::size_t> found;
            for (std::size_t j = 0; j < keys.size() && !found; ++j)
                if (keys[j] == label) found = j;
            if (found) {
                map.joints[r] = found;
                map.found_by[r] = "marker";
                break;
            }
        }
    }
}

}  // namespace choreoseg::motion
