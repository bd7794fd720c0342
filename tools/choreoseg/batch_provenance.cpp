// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/batch_provenance.h"

#include <sys/stat.h>

namespace choreoseg::cli::batch {

namespace {

using nlohmann::json;

json file_stamp(const std::string& path) {
    json j{{"path", path}};
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) {
        j["size"] = static_cast<std::int64_t>(st.st_size);
        j["mtime_ns"] = static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec;
    }
    return j;
}

json optional_number(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

}  // namespace

json item_provenance(const BatchItem& item, const json& run_parameters) {
    json inputs = json::object();
    if (!item.mocap.empty()) inputs["mocap"] = file_stamp(item.mocap);
    if (!item.audio.empty()) inputs["audio"] = file_stamp(item.audio);
    if (!item.truth.empty()) inputs["truth"] = file_stamp(item.truth);
    json parameters = run_parameters.is_object() ? run_parameters : json::object();
    parameters["offset_s"] = optional_number(item.offset_s);
    parameters["bpm"] = optional_number(item.bpm);
    parameters["first_beat_s"] = optional_number(item.first_beat_s);
    parameters["first_downbeat_s"] = optional_number(item.first_downbeat_s);
    parameters["check_bpm"] = optional_number(item.check_bpm);
    parameters["meter"] = item.meter ? json(*item.meter) : json(nullptr);
    return json{{"inputs", std::move(inputs)}, {"parameters", std::move(parameters)}};
}

std::string provenance_change(const json& stored_result, const json& now) {
    if (!stored_result.is_object()) return "no provenance recorded";
    const auto it = stored_result.find(kProvenanceKey);
    if (it == stored_result.end() || !it->is_object() || !it->contains("inputs") || !it->contains("parameters"))
        return "no provenance recorded";
    if ((*it)["inputs"] != now.at("inputs")) return "inputs changed";
    if ((*it)["parameters"] != now.at("parameters")) return "parameters changed";
    return "";
}

}  // namespace choreoseg::cli::batch
