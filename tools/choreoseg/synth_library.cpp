// SPDX-License-Identifier: GPL-3.0-or-later
#include "synth_library.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "choreoseg/cli_common.h"
#include "choreoseg/motion/bvh_reader.h"
#include "segment_json.h"
#include "choreoseg/pipeline/json_document.h"

namespace choreoseg::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
bool is_segment_output(const json& j) {
    return j.is_object() && j.contains("mocap") && j["mocap"].is_object() && j.contains("segments") &&
           j["segments"].is_array();
}

double number(const json& j, const char* key, const std::string& path) {
    if (!j.contains(key) || !j[key].is_number()) throw InputError(path + ": a segment without a numeric \"" + key + "\"");
    return j[key].get<double>();
}

std::vector<fusion::Segment> segments_of(const json& j, const std::string& path) {
    std::vector<fusion::Segment> out;
    for (const auto& s : j["segments"]) {
        if (!s.is_object()) throw InputError(path + ": a segment that is not an object");
        fusion::Segment seg;
        seg.start_s = number(s, "start_s", path);
        seg.end_s = number(s, "end_s", path);
        seg.beats = number(s, "beats", path);
        const double sf = number(s, "start_frame", path), ef = number(s, "end_frame", path);
        if (sf < 0 || ef < sf) throw InputError(path + ": a segment with frames " + std::to_string(sf) + ".." + std::to_string(ef));
        seg.start_frame = static_cast<std::size_t>(sf);
        seg.end_frame = static_cast<std::size_t>(ef);
        if (s.contains("start_beat") && s["start_beat"].is_number_unsigned())
            seg.start_beat = s["start_beat"].get<std::size_t>();
        seg.label = s.value("label", "");
        out.push_back(std::move(seg));
    }
    return out;
}

std::string find_bvh(const std::string& json_path, const json& mocap) {
    const fs::path dir = fs::path(json_path).parent_path();
    std::vector<fs::path> tried;
    if (mocap.contains("path") && mocap["path"].is_string()) {
        const fs::path named(mocap["path"].get<std::string>());
        tried.push_back(dir / named.filename());
        tried.push_back(named);
    }
    tried.push_back(dir / (fs::path(json_path).stem().string() + ".bvh"));
    std::string list;
    for (const auto& p : tried) {
        std::error_code ec;
        if (fs::is_regular_file(p, ec)) return p.string();
        list += (list.empty() ? "" : ", ") + p.string();
    }
    throw InputError(json_path + ": its BVH is not beside it (looked for " + list + ")");
}
}  // namespace

fusion::LibraryDance read_library_dance(const std::string& path, const std::string& bvh_path) {
    const json j = pipeline::read_json_document(path);
    if (!is_segment_output(j)) throw InputError(path + ": not a `choreoseg segment` JSON (no \"mocap\" and \"segments\")");
    const json& mocap = j["mocap"];
    if (mocap.contains("format") && mocap["format"] != "bvh")
        throw InputError(path + ": synth needs BVH takes; this one was " + mocap["format"].dump());
    fusion::LibraryDance d;
    d.segments_path = path;
    d.bvh_path = bvh_path.empty() ? find_bvh(path, mocap) : bvh_path;
    require_readable_file(d.bvh_path);
    d.bvh = motion::read_bvh(d.bvh_path);
    // `segment --fps` overrides the file's frame rate; its times are on that clock.
    if (mocap.contains("fps") && mocap["fps"].is_number() && mocap["fps"].get<double>() > 0.0 &&
        std::fabs(mocap["fps"].get<double>() - d.bvh.fps()) > 1e-6)
        d.bvh.frame_time_s = 1.0 / mocap["fps"].get<double>();
    if (!j.contains("grid")) throw InputError(path + ": no \"grid\": the take's beats are needed to retime it");
    auto grid = grid_from_json(j["grid"]);
    if (!grid || grid->beats.size() < 2) throw InputError(path + ": its \"grid\" has no usable beats");
    d.grid = std::move(*grid);
    d.offset_s = j.contains("offset_s") && j["offset_s"].is_number() ? j["offset_s"].get<double>() : 0.0;
    d.segments = segments_of(j, path);
    return d;
}

std::vector<fusion::LibraryDance> read_library(const std::string& lib) {
    std::error_code ec;
    if (!fs::exists(lib, ec)) throw InputError(lib + ": no such library folder or manifest");
    std::vector<fusion::LibraryDance> out;
    if (fs::is_directory(lib, ec)) {
        std::vector<fs::path> files;
        for (const auto& e : fs::directory_iterator(lib, ec))
            if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
        std::sort(files.begin(), files.end());
        for (const auto& f : files) {
            if (!is_segment_output(pipeline::read_json_document(f.string()))) {
                std::cerr << "choreoseg synth: " << f.string() << ": not a `segment` output, skipped\n";
                continue;
            }
            out.push_back(read_library_dance(f.string()));
        }
        return out;
    }
    require_readable_file(lib);
    std::ifstream in(lib, std::ios::binary);
    const fs::path dir = fs::path(lib).parent_path();
    std::string line;
    std::size_t line_no = 0;
    while (std::getline(in, line)) {
        ++line_no;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const auto a = line.find_first_not_of(" \t");
        if (a == std::string::npos || line[a] == '#') continue;
        const auto b = line.find_last_not_of(" \t");
        line = line.substr(a, b - a + 1);
        std::string seg = line, bvh;
        const auto sep = line.find_first_of(",\t");
        if (sep != std::string::npos) {
            seg = line.substr(0, sep);
            bvh = line.substr(sep + 1);
            bvh.erase(0, bvh.find_first_not_of(" \t"));
        }
        auto resolve = [&](const std::string& p) { return fs::path(p).is_absolute() ? p : (dir / p).string(); };
        const std::string seg_path = resolve(seg);
        std::error_code e2;
        if (!fs::is_regular_file(seg_path, e2))
            throw InputError(lib + ":" + std::to_string(line_no) + ": cannot read " + seg_path);
        out.push_back(read_library_dance(seg_path, bvh.empty() ? "" : resolve(bvh)));
    }
    return out;
}

}  // namespace choreoseg::cli
