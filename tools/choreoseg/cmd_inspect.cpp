// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg inspect MOCAP`: what a user needs to trust a mocap file: its format,
// size and rate, the body map and scale, and every motion detector's candidates.
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "choreoseg/commands.h"
#include "choreoseg/motion/body_map.h"
#include "choreoseg/motion/detectors.h"
#include "choreoseg/motion/mocap_formats.h"
#include "choreoseg/motion/plausibility.h"
#include "choreoseg/pipeline/run_segmentation.h"
#include "detector_params_cli.h"
#include "number_checks.h"
#include "json_rounding.h"
#include "text_format.h"

namespace choreoseg::cli {

namespace {

namespace mo = choreoseg::motion;
using nlohmann::ordered_json;

struct InspectOptions {
    pipeline::MocapSource mocap;  // read the way every command reads a take
    std::string output;
    std::string format;  // empty: text on a terminal, json otherwise
    mo::DetectorParams detectors;
};

// Rounded for people reading the JSON; the candidates' frames are exact.
double rounded(double v, int decimals = 4) {
    const double k = std::pow(10.0, decimals);
    return std::round(v * k) / k;
}

const char* axis_name(mo::Axis a) { return a == mo::Axis::X ? "x" : a == mo::Axis::Y ? "y" : "z"; }
const char* side_name(mo::Side s) { return s == mo::Side::Left ? "left" : "right"; }

// Frames the file had no position for, per joint that had any (marker gaps the reader filled).
ordered_json gaps_json(const mo::Motion& m, const std::vector<std::size_t>& gap_frames) {
    ordered_json per_joint = ordered_json::object();
    std::size_t total = 0;
    for (std::size_t j = 0; j < gap_frames.size() && j < m.joint_count(); ++j) {
        if (gap_frames[j] > 0) per_joint[m.joint_names[j]] = gap_frames[j];
        total += gap_frames[j];
    }
    return {{"filled_frames", total}, {"by_joint", per_joint}};
}

ordered_json inspect(const InspectOptions& o) {
    const pipeline::DetectedTake take = pipeline::detect_take(o.mocap, o.detectors);
    const mo::LoadedMocap& in = take.read.take;
    const mo::Motion& m = in.motion;
    const mo::BodyMap& map = take.read.body_map;
    const mo::DetectorParams& params = take.detectors;
    const mo::MotionFeatures& features = take.read.features;
    const mo::MotionCandidates& c = take.candidates;
    const mo::SymmetryAnalysis& sym = take.symmetry;

    ordered_json body = ordered_json::object(), found_by = ordered_json::object();
    for (std::size_t r = 0; r < mo::kRoleCount; ++r) {
        if (!map.joints[r]) continue;
        const char* role = mo::role_name(static_cast<mo::Role>(r));
        body[role] = m.joint_names[*map.joints[r]];
        found_by[role] = map.found_by[r];
    }
    auto t = [&](std::size_t frame) { return rounded(m.time_s(frame)); };
    ordered_json runs = ordered_json::array(), sym_candidates = ordered_json::array();
    for (const auto& r : sym.runs)
        runs.push_back({{"start_frame", r.start_frame}, {"end_frame", r.end_frame}, {"start_s", t(r.start_frame)},
                        {"end_s", t(r.end_frame)}, {"symmetric", r.symmetric}});
    for (const auto& s : c.symmetry)
        sym_candidates.push_back({{"frame", s.frame}, {"time_s", t(s.frame)},
                                  {"becomes", s.becomes_symmetric ? "symmetric" : "asymmetric"},
                                  {"theta_dif_deg", rounded(s.theta_dif_deg, 2)}});
    ordered_json steps = ordered_json::array(), contacts = {{"left", ordered_json::array()}, {"right", ordered_json::array()}};
    for (const auto& s : c.footsteps) steps.push_back({{"frame", s.frame}, {"time_s", t(s.frame)}, {"foot", side_name(s.foot)}});
    for (const auto& k : c.contacts)
        contacts[side_name(k.foot)].push_back({{"start_frame", k.start_frame}, {"end_frame", k.end_frame},
                                               {"start_s", t(k.start_frame)}, {"end_s", t(k.end_frame)}});
    ordered_json beats = ordered_json::array();
    for (const auto& b : c.motion_beats)
        beats.push_back({{"frame", b.frame}, {"time_s", t(b.frame)}, {"weight_effort", rounded(b.weight_effort, 3)}});

    ordered_json out = {{"file", in.path},
            {"format", in.format},
            {"frames", m.frame_count()},
            {"fps", rounded(m.fps, 6)},
            {"duration_s", rounded(m.duration_s())},
            {"joint_count", m.joint_count()},
            {"joints", m.joint_names},
            {"body_map", body},
            {"body_map_found_by", found_by},
            {"up_axis", std::string(map.up_sign < 0 ? "-" : "") + axis_name(map.up_axis)},
            {"units", map.units},
            {"height", rounded(map.height, 3)},
            {"floor", features.floor.size() ? rounded(features.floor.mean(), 3) : 0.0},
            {"detectors",
             {{"params", param_json_ordered(detector_param_table(), params)},
              {"symmetry", {{"runs", runs}, {"candidates", sym_candidates}}},
              {"footsteps", {{"candidates", steps}, {"contacts", contacts}}},
              {"motion_beats", {{"candidates", beats}}}}},
            {"warnings", mo::plausibility_warnings(features, map, params)}};
    if (!in.gap_frames.empty()) out["gaps"] = gaps_json(m, in.gap_frames);
    return out;
}

}  // namespace

void add_inspect_command(CLI::App& app, CommandRunner& selected) {
    auto opts = std::make_shared<InspectOptions>();
    auto* cmd = app.add_subcommand("inspect", "Show a mocap file's skeleton, body map and detector candidates");
    cmd->add_option("mocap", opts->mocap.path, "Mocap file (" + mo::mocap_format_descriptions() + ")")->required();
    cmd->add_option("-o,--output", opts->output, "Write the result here instead of stdout");
    cmd->add_option("--format", opts->format, "json or text (a summary); default text on a terminal, json otherwise")
        ->check(CLI::IsMember({"json", "text"}));
    cmd->add_option("--mocap-format", opts->mocap.format, "Input format: " + mo::mocap_format_help())
        ->check(CLI::IsMember(mo::mocap_format_choices()));
    cmd->add_option("--fps", opts->mocap.fps, "Frame rate to use instead of the file's")->check(positive_number());
    cmd->add_option("--joint", opts->mocap.joints, "Name a body role's joint: ROLE=JOINT (e.g. left_elbow=LeftForeArm)");
    cmd->add_option("--profile", opts->mocap.body_profile,
                    "JSON body profile {\"left_elbow\": \"NAME\", ...}, or the built-in dance-with-melody-23");
    add_detector_param_options(cmd, opts->detectors);
    cmd->callback([opts, &selected] {
        selected = [opts] {
            const std::string format = opts->format.empty() ? default_format(opts->output) : opts->format;
            const nlohmann::json result = rounded_for_output(inspect(*opts));
            write_output(opts->output, format == "text" ? inspect_text(result) : result.dump(2) + "\n");
            return kExitOk;
        };
    });
}

}  // namespace choreoseg::cli
