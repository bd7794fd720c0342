// SPDX-License-Identifier: GPL-3.0-or-later
// read_boundary_file (segment_json.h): boundary times from any of the files people keep them in.
#include "segment_json.h"

#include <fstream>

#include "choreoseg/cli_common.h"
#include "choreoseg/eval/time_list_reader.h"

namespace choreoseg::cli {

using nlohmann::json;

BoundaryFile read_boundary_file(const std::string& path, const std::string& timeline) {
    require_readable_file(path);
    fusion::TimeListOptions options;
    options.json_key = "boundaries";
    // On the audio clock a take that starts before its music has boundaries before 0.
    options.json_time_field = timeline == "mocap" ? "time_s" : "audio_time_s";
    options.min_time_s = timeline == "mocap" ? 0.0 : -options.max_time_s;
    options.sort_times = true;
    BoundaryFile f;
    fusion::TimeList list;
    try {
        list = fusion::read_time_list(path, options);
    } catch (const fusion::TimeListError& e) {
        throw InputError(e.what());
    }
    f.times_s = std::move(list.times);
    if (list.format == fusion::TimeListFormat::Json) {
        // A segment JSON carries the grid its boundaries were snapped to (for beat tolerances).
        std::ifstream in(path, std::ios::binary);
        const json j = json::parse(in, nullptr, false);
        if (j.is_object() && j.contains("grid")) f.grid = grid_from_json(j["grid"]);
    }
    return f;
}

}  // namespace choreoseg::cli
