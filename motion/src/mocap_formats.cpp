// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/mocap_formats.h"

#include <algorithm>
#include <cctype>

namespace choreoseg::motion {

// One line per format: its entry, defined in the format's own mocap_format_*.cpp.
MocapReader bvh_mocap_reader();
MocapReader dwm_json_mocap_reader();
MocapReader c3d_mocap_reader();

const std::vector<MocapReader>& mocap_readers() {
    static const std::vector<MocapReader> kReaders = {
        bvh_mocap_reader(),
        dwm_json_mocap_reader(),
        c3d_mocap_reader(),
    };
    return kReaders;
}

const MocapReader* find_mocap_reader(std::string_view name) {
    for (const MocapReader& r : mocap_readers())
        if (r.name == name) return &r;
    return nullptr;
}

const MocapReader* mocap_reader_for_extension(const std::string& path) {
    const auto slash = path.find_last_of('/');
    const auto dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return nullptr;
    std::string ext = path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    for (const MocapReader& r : mocap_readers())
        if (std::find(r.extensions.begin(), r.extensions.end(), ext) != r.extensions.end()) return &r;
    return nullptr;
}

std::vector<std::string> mocap_format_choices() {
    std::vector<std::string> out{std::string(kAutoMocapFormat)};
    for (const MocapReader& r : mocap_readers()) out.push_back(r.name);
    return out;
}

std::string mocap_format_help() {
    std::string out = std::string(kAutoMocapFormat) + " (by extension, then content)";
    for (const MocapReader& r : mocap_readers()) out += ", " + r.name + " (" + r.description + ")";
    return out;
}

std::string mocap_format_descriptions() {
    std::string out;
    const auto& all = mocap_readers();
    for (std::size_t i = 0; i < all.size(); ++i)
        out += (i == 0 ? "" : i + 1 == all.size() ? " or " : ", ") + all[i].description;
    return out;
}

std::vector<std::string> batch_mocap_extensions() {
    std::vector<std::string> out;
    for (const MocapReader& r : mocap_readers())
        if (r.pairs_by_stem)
            for (const auto& e : r.extensions) out.push_back("." + e);
    return out;
}

}  // namespace choreoseg::motion
