// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg segment MOCAP --audio SONG`: the choreographic primitives of a dance (issue 5).
// The pipeline itself is segment_pipeline.cpp; this file is the command's outputs.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "choreoseg/commands.h"
#include "choreoseg/motion/bvh_writer.h"
#include "segment_json.h"
#include "segment_pipeline.h"

namespace choreoseg::cli {

namespace {
struct SegmentOptions {
    SegmentRequest request;
    std::string output;
    std::string format = "json";
    std::string clips_dir;
    bool candidates = false;
};

void write_clips(const SegmentOptions& o, const motion::LoadedMocap& m,
                 const fusion::Segmentation& s) {
    if (!m.bvh) throw InputError(o.request.mocap.path + ": --clips needs BVH input (this is " + m.format + ")");
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(o.clips_dir, ec);
    if (ec) throw InputError(o.clips_dir + ": cannot create directory: " + ec.message());
    const std::string stem = fs::path(o.request.mocap.path).stem().string();
    for (std::size_t i = 0; i < s.segments.size(); ++i) {
        const auto& seg = s.segments[i];
        motion::BvhDocument clip = *m.bvh;
        const auto rows = static_cast<Eigen::Index>(seg.end_frame - seg.start_frame + 1);
        clip.frames = m.bvh->frames.middleRows(static_cast<Eigen::Index>(seg.start_frame), rows);
        char name[64];
        std::snprintf(name, sizeof name, "_%03zu_", i);
        const std::string beat =
            seg.start_beat ? std::to_string(*seg.start_beat) : std::string("offbeat");
        std::ostringstream out;
        motion::write_bvh(clip, out);
        write_output((fs::path(o.clips_dir) / (stem + name + beat + ".bvh")).string(), out.str());
    }
}

int run(const SegmentOptions& o) {
    SegmentRun r = run_segment_pipeline(o.request);
    r.report.include_candidates = o.candidates;
    std::string out;
    if (o.format == "csv")
        out = segments_csv(r.report);
    else if (o.format == "labels")
        out = segments_labels(r.report);
    else
        out = report_to_json(r.report).dump(2) + "\n";
    if (!o.clips_dir.empty()) write_clips(o, r.mocap, r.report.segmentation);
    write_output(o.output, out);
    return kExitOk;
}
}  // namespace

void add_segment_command(CLI::App& app, CommandRunner& selected) {
    auto o = std::make_shared<SegmentOptions>();
    auto* cmd = app.add_subcommand("segment", "Segment a dance into choreographic primitives");
    cmd->add_option("mocap", o->request.mocap.path, "Mocap file (BVH, Dance-with-Melody JSON)")->required();
    cmd->add_option("-o,--output", o->output, "Write the result here instead of stdout");
    cmd->add_option("--format", o->format, "json, csv (one segment a row), labels (Audacity regions)")
        ->check(CLI::IsMember({"json", "csv", "labels"}))
        ->capture_default_str();
    cmd->add_option("--clips", o->clips_dir, "Write each segment as its own BVH into this directory");
    cmd->add_flag("--boundary-candidates", o->candidates,
                  "JSON: also list every candidate okada weighed, with its features (for fitting the model)");
    add_segment_request_options(cmd, o->request);
    cmd->callback([o, &selected] { selected = [o] { return run(*o); }; });
}

}  // namespace choreoseg::cli
