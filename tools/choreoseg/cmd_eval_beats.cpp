// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg eval beats --truth FILE --pred FILE`: MIREX-style beat metrics, equal to
// mir_eval 0.7's, plus downbeat F-measure and tempo Acc1/Acc2.
#include <charconv>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "choreoseg/commands.h"
#include "choreoseg/eval/beat_metrics.h"
#include "choreoseg/eval/time_list_reader.h"
#include "number_checks.h"
#include "json_rounding.h"

namespace choreoseg::cli {

namespace {

namespace fu = choreoseg::fusion;
using nlohmann::json;

struct EvalBeatsOptions {
    std::string truth;
    std::string pred;
    double trim_s = fu::BeatMetricParams{}.trim_before_s;
    std::string format = "json";
    std::string truth_bpm;  // a number or a file holding one
    std::string pred_bpm;
    std::string output;
};

// "--truth-bpm 120.5" or "--truth-bpm song.bpm".
std::optional<double> tempo_argument(const std::string& arg, const char* flag) {
    if (arg.empty()) return std::nullopt;
    double v = 0.0;
    const auto r = std::from_chars(arg.data(), arg.data() + arg.size(), v);
    if (r.ec == std::errc() && r.ptr == arg.data() + arg.size()) {
        if (!(std::isfinite(v) && v > 0.0))
            throw CLI::ValidationError(flag, "tempo must be a positive number of BPM");
        return v;
    }
    require_readable_file(arg);
    return fu::read_bpm_file(arg);
}

json precision_recall_json(const fu::PrecisionRecall& pr, std::size_t ref_n, std::size_t est_n) {
    return {{"reference_count", ref_n}, {"estimated_count", est_n},  {"matched", pr.matched},
            {"f_measure", pr.f_measure}, {"precision", pr.precision}, {"recall", pr.recall}};
}

std::string text_report(const json& r) {
    std::ostringstream out;
    const json& b = r["beats"];
    out << "truth  " << r["truth"].get<std::string>() << " (" << b["reference_count"].get<std::size_t>()
        << " beats from " << r["trim_s"].get<double>() << " s on)\n";
    out << std::fixed << std::setprecision(4);
    out << "pred   " << r["pred"].get<std::string>() << " (" << b["estimated_count"].get<std::size_t>()
        << " beats)\n";
    const auto row = [&](const char* label, double v) { out << std::left << std::setw(22) << label << v << "\n"; };
    row("F-measure", b["f_measure"].get<double>());
    row("  precision", b["precision"].get<double>());
    row("  recall", b["recall"].get<double>());
    row("Cemgil", b["cemgil"].get<double>());
    row("Cemgil best level", b["cemgil_best_metric_level"].get<double>());
    row("P-score", b["p_score"].get<double>());
    row("CMLc", b["cmlc"].get<double>());
    row("CMLt", b["cmlt"].get<double>());
    row("AMLc", b["amlc"].get<double>());
    row("AMLt", b["amlt"].get<double>());
    row("Information gain", b["information_gain"].get<double>());
    if (!r["downbeats"].is_null()) row("Downbeat F-measure", r["downbeats"]["f_measure"].get<double>());
    if (!r["tempo"].is_null()) {
        const json& t = r["tempo"];
        out << std::left << std::setw(22) << "Tempo" << std::setprecision(2)
            << t["estimated_bpm"].get<double>() << " BPM vs " << t["reference_bpm"].get<double>()
            << " BPM: Acc1 " << t["acc1"].get<double>() << ", Acc2 " << t["acc2"].get<double>() << "\n";
    }
    return out.str();
}

int run_eval_beats(const EvalBeatsOptions& opts) {
    require_readable_file(opts.truth);
    require_readable_file(opts.pred);
    const fu::TimeList truth = fu::read_time_list(opts.truth);
    const fu::TimeList pred = fu::read_time_list(opts.pred);
    std::optional<double> truth_bpm = tempo_argument(opts.truth_bpm, "--truth-bpm");
    std::optional<double> pred_bpm = tempo_argument(opts.pred_bpm, "--pred-bpm");
    if (!truth_bpm) truth_bpm = truth.bpm;
    if (!pred_bpm) pred_bpm = pred.bpm;

    fu::BeatMetricParams params;
    params.trim_before_s = opts.trim_s;
    const fu::BeatScores s = fu::score_beats(truth.times, pred.times, params);
    for (const auto& [count, path] : {std::pair{s.reference_count, opts.truth},
                                      std::pair{s.estimated_count, opts.pred}})
        if (count == 0)
            std::cerr << "choreoseg eval beats: warning: " << path << " has no beats from "
                      << opts.trim_s << " s on; its scores are 0\n";

    json r;
    r["truth"] = opts.truth;
    r["pred"] = opts.pred;
    r["trim_s"] = opts.trim_s;
    json beats = precision_recall_json(s.f, s.reference_count, s.estimated_count);
    beats["cemgil"] = s.cemgil.correct_level;
    beats["cemgil_best_metric_level"] = s.cemgil.best_level;
    beats["p_score"] = s.p_score;
    beats["cmlc"] = s.continuity.cmlc;
    beats["cmlt"] = s.continuity.cmlt;
    beats["amlc"] = s.continuity.amlc;
    beats["amlt"] = s.continuity.amlt;
    beats["information_gain"] = s.information_gain;
    r["beats"] = beats;

    r["downbeats"] = nullptr;
    if (truth.downbeats && pred.downbeats) {
        const auto d = fu::score_downbeats(*truth.downbeats, *pred.downbeats, params);
        r["downbeats"] = precision_recall_json(d, fu::trim_beats(*truth.downbeats, opts.trim_s).size(),
                                               fu::trim_beats(*pred.downbeats, opts.trim_s).size());
    }
    r["tempo"] = nullptr;
    if (truth_bpm && pred_bpm)
        r["tempo"] = {{"reference_bpm", *truth_bpm},
                      {"estimated_bpm", *pred_bpm},
                      {"tolerance", fu::kTempoToleranceFraction},
                      {"acc1", fu::tempo_accuracy1(*pred_bpm, *truth_bpm)},
                      {"acc2", fu::tempo_accuracy2(*pred_bpm, *truth_bpm)}};

    write_output(opts.output, opts.format == "text" ? text_report(r) : json_output_text(r));
    return kExitOk;
}

}  // namespace

void add_eval_beats_command(CLI::App& eval, CommandRunner& selected) {
    auto opts = std::make_shared<EvalBeatsOptions>();
    auto* cmd = eval.add_subcommand(
        "beats", "Beat metrics as mir_eval defines them (F-measure, Cemgil, P-score, CMLc/CMLt/AMLc/"
                 "AMLt, information gain), downbeat F-measure, tempo Acc1/Acc2");
    cmd->add_option("--truth", opts->truth,
                    "Reference beats: one time per line, 'time position' (.beats), CSV with "
                    "time_s, or beats JSON")
        ->required();
    cmd->add_option("--pred", opts->pred, "Estimated beats, in any of the same formats")->required();
    cmd->add_option("--trim-s", opts->trim_s, "Ignore beats before this time (MIREX: 5 s)")
        ->check(non_negative_number())
        ->capture_default_str();
    cmd->add_option("--format", opts->format, "json or text")
        ->check(CLI::IsMember({"json", "text"}))
        ->capture_default_str();
    cmd->add_option("--truth-bpm", opts->truth_bpm,
                    "Reference tempo: a number or a file holding one (overrides the truth JSON's)");
    cmd->add_option("--pred-bpm", opts->pred_bpm,
                    "Estimated tempo: a number or a file holding one (overrides the pred JSON's)");
    cmd->add_option("-o,--output", opts->output, "Write the report here (default: stdout)");
    cmd->callback([opts, &selected] { selected = [opts] { return run_eval_beats(*opts); }; });
}

}  // namespace choreoseg::cli
