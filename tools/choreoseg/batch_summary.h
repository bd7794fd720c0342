// SPDX-License-Identifier: GPL-3.0-or-later
// The batch summary: one row per item plus aggregates, as summary.json and summary.csv.
// summary.json is also the input of --merge, so it round-trips through from_json.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "choreoseg/batch_item.h"
#include "choreoseg/batch_shard.h"

namespace choreoseg::cli::batch {

struct SummaryRow {
    std::size_t index = 0;    // position in the unsharded input
    std::string id;
    std::string result_file;  // file name inside the output directory; empty without a result
    ItemResult result;        // result_json unused
    std::string note;         // e.g. "rerun: parameters changed" when --resume could not recall it
};

enum class StopReason { None, Interrupted, FailFast };

struct Summary {
    std::string kind;  // "segments" or "beats"
    ShardSpec shard;
    std::size_t input_items = 0;  // items in the whole, unsharded input
    std::vector<SummaryRow> rows;  // ordered by index
    // How the run went; not part of the per-item comparison of two runs.
    unsigned jobs = 1;
    double wall_seconds = 0.0;
    std::size_t resumed = 0;
    std::size_t rerun = 0;  // --resume found a result but ran the item again (see SummaryRow::note)
    StopReason stopped = StopReason::None;
    int stop_signal = 0;  // the signal that interrupted the run, 0 if none
};

struct Aggregate {
    std::size_t items = 0, ok = 0, failed = 0, skipped = 0, bpm_mismatch = 0;
    std::size_t with_truth = 0;  // items scored against a truth file
    std::optional<double> mean_precision, mean_recall, mean_f1;
    std::size_t bpm_checked = 0, bpm_agreed = 0;
    double item_seconds = 0.0;  // sum over items timed in this run
};

Aggregate aggregate(const std::vector<SummaryRow>& rows);

// 0 all ok; 1 any failed; 3 only BPM checks disagreed; an interrupted run exits
// 128 + signal (130 for SIGINT, 143 for SIGTERM) as a shell would report it.
int exit_code(const Summary& s);

nlohmann::json row_to_json(const SummaryRow& row);
SummaryRow row_from_json(const nlohmann::json& j);  // throws std::exception on a malformed row
nlohmann::json summary_to_json(const Summary& s);
// The same JSON as text, built row by row (what write_summary writes).
std::string summary_json_text(const Summary& s);
// Throws InputError naming `file` when the JSON is not a batch summary.
Summary summary_from_json(const nlohmann::json& j, const std::string& file);

// Header "id,status,error,tempo_bpm,manual_bpm,bpm_relation,segments,precision,recall,f1,seconds,warnings,note".
std::string summary_to_csv(const Summary& s);

// Writes DIR/<base>.json and DIR/<base>.csv atomically.
void write_summary(const Summary& s, const std::string& out_dir, const std::string& base);

// One human line: "200 items: 190 ok, 6 failed, 0 skipped, 4 bpm_mismatch; mean F1 0.97 over 150".
std::string summary_line(const Summary& s);

}  // namespace choreoseg::cli::batch
