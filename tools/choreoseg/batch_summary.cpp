// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/batch_summary.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "choreoseg/batch_csv.h"
#include "choreoseg/cli_common.h"
#include "json_rounding.h"

namespace choreoseg::cli::batch {

namespace {

using nlohmann::json;

json opt(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

std::optional<double> opt_number(const json& j, const char* key) {
    const auto it = j.find(key);
    if (it == j.end() || it->is_null()) return std::nullopt;
    return it->get<double>();
}

std::string text(const std::optional<double>& v, const char* fmt) {
    if (!v) return "";
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, *v);
    return buf;
}

const char* stop_name(StopReason r) {
    switch (r) {
        case StopReason::None: return nullptr;
        case StopReason::Interrupted: return "interrupted";
        case StopReason::FailFast: return "fail_fast";
    }
    return nullptr;
}

// Several warnings share one CSV cell, split by " | " (a bar appears in no warning text).
std::string joined_warnings(const std::vector<std::string>& warnings) {
    std::string out;
    for (const auto& w : warnings) {
        if (!out.empty()) out += " | ";
        out += w;
    }
    return out;
}

std::optional<double> mean(double sum, std::size_t n) {
    if (n == 0) return std::nullopt;
    return sum / static_cast<double>(n);
}

}  // namespace

Aggregate aggregate(const std::vector<SummaryRow>& rows) {
    Aggregate a;
    double p = 0, r = 0, f = 0;
    for (const auto& row : rows) {
        const ItemResult& res = row.result;
        ++a.items;
        switch (res.status) {
            case ItemStatus::Ok: ++a.ok; break;
            case ItemStatus::Failed: ++a.failed; break;
            case ItemStatus::Skipped: ++a.skipped; break;
            case ItemStatus::BpmMismatch: ++a.bpm_mismatch; break;
        }
        if (res.f1) {
            ++a.with_truth;
            p += res.precision.value_or(0.0);
            r += res.recall.value_or(0.0);
            f += *res.f1;
        }
        if (!res.bpm_relation.empty()) {
            ++a.bpm_checked;
            if (res.status != ItemStatus::BpmMismatch) ++a.bpm_agreed;
        }
        if (res.seconds) a.item_seconds += *res.seconds;
    }
    a.mean_precision = mean(p, a.with_truth);
    a.mean_recall = mean(r, a.with_truth);
    a.mean_f1 = mean(f, a.with_truth);
    return a;
}

int exit_code(const Summary& s) {
    if (s.stopped == StopReason::Interrupted) return 128 + (s.stop_signal > 0 ? s.stop_signal : 2);
    const Aggregate a = aggregate(s.rows);
    if (a.failed > 0 || a.skipped > 0) return kExitInputError;
    if (a.bpm_mismatch > 0) return kExitCheckFailed;
    return kExitOk;
}

json row_to_json(const SummaryRow& row) {
    const ItemResult& r = row.result;
    return json{{"index", row.index},
                {"id", row.id},
                {"status", status_name(r.status)},
                {"error", r.error.empty() ? json(nullptr) : json(r.error)},
                {"tempo_bpm", opt(r.tempo_bpm)},
                {"manual_bpm", opt(r.manual_bpm)},
                {"bpm_relation", r.bpm_relation.empty() ? json(nullptr) : json(r.bpm_relation)},
                {"segments", r.segments ? json(*r.segments) : json(nullptr)},
                {"precision", opt(r.precision)},
                {"recall", opt(r.recall)},
                {"f1", opt(r.f1)},
                {"seconds", opt(r.seconds)},
                {"result", row.result_file.empty() ? json(nullptr) : json(row.result_file)},
                {"warnings", r.warnings},
                {"note", row.note.empty() ? json(nullptr) : json(row.note)}};
}

SummaryRow row_from_json(const json& j) {
    SummaryRow row;
    row.index = j.at("index").get<std::size_t>();
    row.id = j.at("id").get<std::string>();
    const auto status = parse_status(j.at("status").get<std::string>());
    if (!status) throw std::invalid_argument("unknown status \"" + j.at("status").get<std::string>() + "\"");
    ItemResult& r = row.result;
    r.status = *status;
    if (j.contains("error") && !j["error"].is_null()) r.error = j["error"].get<std::string>();
    r.tempo_bpm = opt_number(j, "tempo_bpm");
    r.manual_bpm = opt_number(j, "manual_bpm");
    if (j.contains("bpm_relation") && !j["bpm_relation"].is_null())
        r.bpm_relation = j["bpm_relation"].get<std::string>();
    if (j.contains("segments") && !j["segments"].is_null()) r.segments = j["segments"].get<std::size_t>();
    r.precision = opt_number(j, "precision");
    r.recall = opt_number(j, "recall");
    r.f1 = opt_number(j, "f1");
    r.seconds = opt_number(j, "seconds");
    if (j.contains("result") && !j["result"].is_null()) row.result_file = j["result"].get<std::string>();
    if (j.contains("note") && !j["note"].is_null()) row.note = j["note"].get<std::string>();
    if (j.contains("warnings") && j["warnings"].is_array())
        for (const auto& w : j["warnings"]) r.warnings.push_back(w.get<std::string>());
    return row;
}

namespace {

json aggregate_json(const Aggregate& a) {
    return json{{"items", a.items},
                {"ok", a.ok},
                {"failed", a.failed},
                {"skipped", a.skipped},
                {"bpm_mismatch", a.bpm_mismatch},
                {"with_truth", a.with_truth},
                {"mean_precision", opt(a.mean_precision)},
                {"mean_recall", opt(a.mean_recall)},
                {"mean_f1", opt(a.mean_f1)},
                {"bpm_checked", a.bpm_checked},
                {"bpm_agreed", a.bpm_agreed}};
}

json run_json(const Summary& s, const Aggregate& a) {
    const char* stop = stop_name(s.stopped);
    return json{{"jobs", s.jobs},
                {"wall_seconds", s.wall_seconds},
                {"item_seconds", a.item_seconds},
                {"resumed", s.resumed},
                {"rerun", s.rerun},
                {"stopped", stop ? json(stop) : json(nullptr)},
                {"exit_code", exit_code(s)}};
}

}  // namespace

json summary_to_json(const Summary& s) {
    json items = json::array();
    for (const auto& row : s.rows) items.push_back(row_to_json(row));
    const Aggregate a = aggregate(s.rows);
    return rounded_for_output(json{{"kind", s.kind},
                                   {"shard", json{{"k", s.shard.k}, {"n", s.shard.n}}},
                                   {"input_items", s.input_items},
                                   {"items", items},
                                   {"aggregate", aggregate_json(a)},
                                   {"run", run_json(s, a)}});
}

Summary summary_from_json(const json& j, const std::string& file) {
    try {
        Summary s;
        s.kind = j.at("kind").get<std::string>();
        s.shard.k = j.at("shard").at("k").get<std::size_t>();
        s.shard.n = j.at("shard").at("n").get<std::size_t>();
        s.input_items = j.at("input_items").get<std::size_t>();
        for (const auto& item : j.at("items")) s.rows.push_back(row_from_json(item));
        if (j.contains("run")) {
            const json& run = j["run"];
            s.jobs = run.value("jobs", 1u);
            s.wall_seconds = run.value("wall_seconds", 0.0);
            s.resumed = run.value("resumed", std::size_t{0});
            s.rerun = run.value("rerun", std::size_t{0});
            const auto stop = run.find("stopped");
            if (stop != run.end() && stop->is_string())
                s.stopped = *stop == "interrupted" ? StopReason::Interrupted : StopReason::FailFast;
        }
        return s;
    } catch (const std::exception& e) {
        throw InputError(file + ": not a batch summary (" + e.what() + ")");
    }
}

std::string summary_to_csv(const Summary& s) {
    std::string out = csv_line({"id", "status", "error", "tempo_bpm", "manual_bpm", "bpm_relation", "segments",
                                "precision", "recall", "f1", "seconds", "warnings", "note"});
    for (const auto& row : s.rows) {
        const ItemResult& r = row.result;
        out += csv_line({row.id, status_name(r.status), r.error, text(r.tempo_bpm, "%.2f"),
                         text(r.manual_bpm, "%.2f"), r.bpm_relation,
                         r.segments ? std::to_string(*r.segments) : "", text(r.precision, "%.4f"),
                         text(r.recall, "%.4f"), text(r.f1, "%.4f"), text(r.seconds, "%.3f"), joined_warnings(r.warnings), row.note});
    }
    return out;
}

std::string summary_json_text(const Summary& s) {
    // Row by row: a summary of many items never exists twice (as a JSON tree and as text),
    // so memory grows with the item count only by the rows themselves.
    const Aggregate a = aggregate(s.rows);
    std::string out = "{\n  \"kind\": " + json(s.kind).dump() + ",\n";
    out += "  \"shard\": " + json{{"k", s.shard.k}, {"n", s.shard.n}}.dump() + ",\n";
    out += "  \"input_items\": " + std::to_string(s.input_items) + ",\n";
    out += "  \"items\": [";
    for (std::size_t i = 0; i < s.rows.size(); ++i) {
        out += i ? ",\n    " : "\n    ";
        out += rounded_for_output(row_to_json(s.rows[i])).dump();
    }
    out += s.rows.empty() ? "],\n" : "\n  ],\n";
    out += "  \"aggregate\": " + rounded_for_output(aggregate_json(a)).dump() + ",\n";
    out += "  \"run\": " + rounded_for_output(run_json(s, a)).dump() + "\n}\n";
    return out;
}

void write_summary(const Summary& s, const std::string& out_dir, const std::string& base) {
    const std::filesystem::path dir(out_dir);
    write_output((dir / (base + ".json")).string(), summary_json_text(s));
    write_output((dir / (base + ".csv")).string(), summary_to_csv(s));
}

std::string summary_line(const Summary& s) {
    const Aggregate a = aggregate(s.rows);
    std::string line = std::to_string(a.items) + " items: " + std::to_string(a.ok) + " ok, " +
                       std::to_string(a.failed) + " failed, " + std::to_string(a.skipped) + " skipped, " +
                       std::to_string(a.bpm_mismatch) + " bpm_mismatch";
    if (a.mean_f1) line += "; mean F1 " + text(a.mean_f1, "%.3f") + " over " + std::to_string(a.with_truth);
    return line;
}

}  // namespace choreoseg::cli::batch
