// SPDX-License-Identifier: GPL-3.0-or-later
#include "segment_clips.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "choreoseg/batch_csv.h"
#include "choreoseg/cli_common.h"
#include "choreoseg/fusion/boundary.h"
#include "choreoseg/motion/bvh_writer.h"
#include "choreoseg/pipeline/json_document.h"
#include "json_rounding.h"

namespace choreoseg::cli {

namespace {

namespace fs = std::filesystem;

// Dance-with-Melody takes are all called skeletons.json; their folder tells them apart.
std::string take_name(const motion::LoadedMocap& m) {
    const fs::path p(m.path);
    const std::string stem = p.stem().string();
    if (m.format == "dwm-json" && stem == "skeletons" && p.has_parent_path()) {
        const std::string folder = fs::absolute(p).parent_path().filename().string();
        if (!folder.empty()) return folder;
    }
    return stem;
}

std::string clip_name(const std::string& take, std::size_t index, const fusion::Segment& s, const char* ext) {
    char number[32];
    std::snprintf(number, sizeof number, "_%03zu_", index);
    return take + number + (s.start_beat ? std::to_string(*s.start_beat) : std::string("offbeat")) + ext;
}

std::string bvh_clip(const motion::BvhDocument& whole, const fusion::Segment& s) {
    motion::BvhDocument clip = whole;
    const auto rows = static_cast<Eigen::Index>(s.end_frame - s.start_frame + 1);
    clip.frames = whole.frames.middleRows(static_cast<Eigen::Index>(s.start_frame), rows);
    std::ostringstream out;
    motion::write_bvh(clip, out);
    return out.str();
}

// The input document with its per-frame arrays cut to the segment; every other key kept.
std::string dwm_clip(const nlohmann::json& whole, const fusion::Segment& s) {
    nlohmann::json clip = whole;
    for (const char* key : {"skeletons", "center"}) {
        const auto& all = whole.at(key);
        nlohmann::json part = nlohmann::json::array();
        for (std::size_t f = s.start_frame; f <= s.end_frame && f < all.size(); ++f) part.push_back(all[f]);
        clip[key] = std::move(part);
    }
    if (clip.contains("length")) clip["length"] = clip["skeletons"].size();
    return clip.dump() + "\n";
}

std::string number_text(double v) { return nlohmann::json(v).dump(); }

// The clip files an earlier index in `dir` lists (bare names only: an index never points
// outside its directory).
std::set<std::string> clips_listed_in(const fs::path& index) {
    std::set<std::string> names;
    std::error_code ec;
    if (!fs::is_regular_file(index, ec)) return names;
    std::ifstream in(index, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    try {
        const auto records = batch::parse_csv(text.str(), index.string());
        for (std::size_t i = 1; i < records.size(); ++i) {
            if (records[i].fields.empty()) continue;
            const std::string& name = records[i].fields[0];
            if (!name.empty() && fs::path(name).filename() == fs::path(name) && name != "." && name != "..")
                names.insert(name);
        }
    } catch (const std::exception&) {
        // An index we cannot read lists nothing we may remove.
    }
    return names;
}

}  // namespace

void write_segment_clips(const std::string& dir, const pipeline::SegmentResult& result) {
    const motion::LoadedMocap& take = result.take;
    const bool bvh = take.bvh.has_value();
    if (!bvh && take.format != "dwm-json")
        throw InputError(take.path + ": --clips cannot write " + take.format + " takes");
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir)) throw InputError(dir + ": cannot create directory" + (ec ? ": " + ec.message() : ""));
    const fs::path out(dir);
    const nlohmann::json dwm = bvh ? nlohmann::json() : pipeline::read_json_document(take.path);

    std::map<std::size_t, std::string> cues_at;  // frame -> "eight_count+footstep"
    for (const auto& b : result.segmentation.boundaries) {
        std::string cues;
        for (auto s : b.sources) {
            if (!cues.empty()) cues += "+";
            cues += fusion::source_name(s);
        }
        cues_at[b.frame] = cues;
    }

    const std::string name = take_name(take);
    std::string index = std::string(kClipIndexHeader) + "\n";
    std::set<std::string> written;
    const auto& segments = result.segmentation.segments;
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const auto& s = segments[i];
        const std::string file = clip_name(name, i, s, bvh ? ".bvh" : ".json");
        write_output((out / file).string(), bvh ? bvh_clip(*take.bvh, s) : dwm_clip(dwm, s));
        written.insert(file);
        const auto cues = cues_at.find(s.start_frame);
        index += batch::csv_line({file, std::to_string(i), number_text(round_time_s(s.start_s)),
                                  number_text(round_time_s(s.end_s)), std::to_string(s.start_frame),
                                  std::to_string(s.end_frame), number_text(round_other(s.beats)),
                                  cues == cues_at.end() ? std::string() : cues->second});
    }
    for (const auto& stale : clips_listed_in(out / kClipIndexName)) {
        if (written.count(stale)) continue;
        std::error_code rm;
        fs::remove(out / stale, rm);
    }
    write_output((out / kClipIndexName).string(), index);
}

}  // namespace choreoseg::cli
