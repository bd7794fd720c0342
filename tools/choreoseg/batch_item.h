// SPDX-License-Identifier: GPL-3.0-or-later
// One unit of a batch run: what to process (BatchItem) and what came of it (ItemResult).
// The engine only knows these two types and an ItemRunner, so it can be tested with a
// fake runner and wired to the real analysis without change.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace choreoseg::cli::batch {

struct BatchItem {
    std::size_t index = 0;  // position in the full, unsharded input; orders every summary
    std::string id;         // names the result file: <id><suffix>
    std::string mocap;      // empty in --beats-only runs
    std::string audio;
    std::optional<double> offset_s;   // audio time of mocap frame 0
    std::optional<double> bpm;        // tempo to hold while tracking; without audio, the hand grid's
    std::optional<double> first_beat_s;  // without audio: a beat that starts an 8-count
    std::optional<double> first_downbeat_s;  // a count one: pins the heard (or hand-built) 8-counts
    std::optional<double> check_bpm;  // manual BPM to check the estimate against
    std::optional<int> meter;
    std::string truth;  // boundary truth file; empty when none
    // Set when the item was broken before it could run (e.g. a mocap file without audio);
    // the engine reports it as failed with this message and never calls the runner.
    std::string listing_error;
};

enum class ItemStatus { Ok, Failed, Skipped, BpmMismatch };

// "ok", "failed", "skipped", "bpm_mismatch".
const char* status_name(ItemStatus s);
// Inverse of status_name; nullopt for an unknown spelling.
std::optional<ItemStatus> parse_status(const std::string& name);

struct ItemResult {
    ItemStatus status = ItemStatus::Failed;
    std::string error;  // one line; empty when ok
    std::optional<double> tempo_bpm;
    std::optional<double> manual_bpm;
    std::string bpm_relation;  // "same", "double", ... empty when no manual BPM was checked
    std::optional<std::size_t> segments;
    std::optional<double> precision;
    std::optional<double> recall;
    std::optional<double> f1;
    std::optional<double> seconds;  // wall time of this item; nullopt when recalled by --resume
    std::vector<std::string> warnings;  // one line each, e.g. the audio ends before the take
    // The result file's content; the engine writes it atomically and then drops it, so
    // memory holds only the results of items in flight.
    std::string result_json;
};

// Processes one item. `stop` turns true when the batch is being stopped; a runner may use
// it to abandon long work early but need not (items in flight are allowed to finish).
// Throwing is allowed: the engine turns any exception into a failed item.
using ItemRunner = std::function<ItemResult(const BatchItem&, const std::atomic<bool>& stop)>;

// Rebuilds the summary row of an item from its stored result file (for --resume). Throws
// when the stored result is not a complete result of this kind.
using ResultRecaller = std::function<ItemResult(const BatchItem&, const nlohmann::json& stored)>;

// What a batch computes per item, and how its results are stored and recalled.
struct ItemKind {
    std::string result_suffix;  // ".segments.json" or ".beats.json"
    ItemRunner run;
    ResultRecaller recall;
    // The run-wide settings that shape a result (method, tunables, tolerances), recorded in
    // each result file so --resume re-runs an item whose settings changed.
    nlohmann::json parameters = nlohmann::json::object();
};

}  // namespace choreoseg::cli::batch
