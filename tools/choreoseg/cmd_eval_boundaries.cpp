// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg eval boundaries --truth FILE --pred FILE`: precision/recall/F1.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

#include "choreoseg/commands.h"
#include "choreoseg/eval/boundary_metrics.h"
#include "segment_json.h"
#include "number_checks.h"
#include "json_rounding.h"

namespace choreoseg::cli {

namespace {
struct EvalBoundariesOptions {
    std::string truth;
    std::string pred;
    // Half a beat either side: a boundary one count off is wrong, one a frame or two off is not.
    double tolerance_beats = 0.5;
    double tolerance_s = -1.0;  // < 0: use tolerance_beats
    double bpm = 0.0;           // beat period for lists without a grid
    std::string timeline = "audio";
    double from_s = -INFINITY;
    double to_s = INFINITY;
    std::string output;
    std::string format = "json";
};

std::vector<double> within(const std::vector<double>& t, double from, double to) {
    std::vector<double> out;
    std::copy_if(t.begin(), t.end(), std::back_inserter(out),
                 [&](double x) { return x >= from && x <= to; });
    return out;
}

int run(const EvalBoundariesOptions& o) {
    const auto truth_file = read_boundary_file(o.truth, o.timeline);
    const auto pred_file = read_boundary_file(o.pred, o.timeline);
    const auto truth = within(truth_file.times_s, o.from_s, o.to_s);
    const auto pred = within(pred_file.times_s, o.from_s, o.to_s);
    nlohmann::json tolerance;
    fusion::BoundaryScore s;
    if (o.tolerance_s >= 0.0) {
        s = fusion::score_boundaries(truth, pred, o.tolerance_s);
        tolerance = {{"seconds", o.tolerance_s}};
    } else {
        const std::optional<audio::BeatGrid> grid =
            pred_file.grid ? pred_file.grid : truth_file.grid;
        if (grid && grid->beats.size() >= 2) {
            s = fusion::score_boundaries(
                truth, pred, fusion::beat_tolerances_s(*grid, truth, o.tolerance_beats));
        } else if (o.bpm > 0.0) {
            s = fusion::score_boundaries(truth, pred, o.tolerance_beats * 60.0 / o.bpm);
        } else {
            throw CLI::ValidationError(
                "--tolerance-beats",
                "neither file carries a beat grid: give --bpm N or --tolerance-s X");
        }
        tolerance = {{"beats", o.tolerance_beats}};
    }
    std::string out;
    if (o.format == "text") {
        char buf[256];
        std::snprintf(
            buf, sizeof buf,
            "precision %.4f  recall %.4f  F1 %.4f  (matched %zu of %zu truth, %zu predicted)\n",
            s.precision, s.recall, s.f1, s.matched, s.truth, s.predicted);
        out = buf;
    } else {
        nlohmann::json j{{"truth", o.truth},       {"pred", o.pred},
                         {"timeline", o.timeline}, {"tolerance", tolerance},
                         {"truth_count", s.truth}, {"predicted_count", s.predicted},
                         {"matched", s.matched},   {"precision", s.precision},
                         {"recall", s.recall},     {"f1", s.f1}};
        out = json_output_text(j);
    }
    write_output(o.output, out);
    return kExitOk;
}
}  // namespace

void add_eval_boundaries_command(CLI::App& eval, CommandRunner& selected) {
    auto opts = std::make_shared<EvalBoundariesOptions>();
    auto* cmd = eval.add_subcommand("boundaries",
                                    "Boundary precision, recall and F1 (one-to-one matching)");
    cmd->add_option("--truth", opts->truth,
                    "Reference boundaries: times one per line, a CSV with time_s (or "
                    "start_time_s/end_time_s), "
                    "or segment JSON")
        ->required();
    cmd->add_option("--pred", opts->pred, "Predicted boundaries: segment JSON or a list of times")
        ->required();
    auto* tb = cmd->add_option("--tolerance-beats", opts->tolerance_beats,
                               "Match within this many local beat periods (default 0.5)");
    auto* ts = cmd->add_option("--tolerance-s", opts->tolerance_s,
                               "Match within this many seconds instead");
    tb->excludes(ts);
    cmd->add_option("--bpm", opts->bpm,
                    "Beat period for --tolerance-beats when neither file has a grid")
        ->check(positive_number());
    cmd->add_option("--timeline", opts->timeline,
                    "Which times of segment JSON to compare: audio or mocap")
        ->check(CLI::IsMember({"audio", "mocap"}));
    cmd->add_option("--from", opts->from_s, "Score only boundaries at or after this time (s)");
    cmd->add_option("--to", opts->to_s, "Score only boundaries at or before this time (s)");
    cmd->add_option("--format", opts->format, "json or text")
        ->check(CLI::IsMember({"json", "text"}));
    cmd->add_option("-o,--output", opts->output, "Write the result here instead of stdout");
    cmd->callback([opts, &selected] { selected = [opts] { return run(*opts); }; });
}

}  // namespace choreoseg::cli
