// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/batch_engine.h"

#include <chrono>
#include <filesystem>
#include <optional>
#include <set>

#include "choreoseg/batch_pool.h"
#include "choreoseg/batch_provenance.h"
#include "choreoseg/batch_resume.h"
#include "choreoseg/cli_common.h"

namespace choreoseg::cli::batch {

namespace {

namespace fs = std::filesystem;

double since_s(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool has_result(ItemStatus s) { return s == ItemStatus::Ok || s == ItemStatus::BpmMismatch; }

// The result file's text with its provenance and warnings added (so --resume recalls both),
// indented as the kinds write it.
std::string with_provenance(const std::string& result_json, const nlohmann::json& provenance,
                            const std::vector<std::string>& warnings) {
    nlohmann::json j = nlohmann::json::parse(result_json);
    if (!j.is_object()) throw std::runtime_error("result is not a JSON object");
    j[kProvenanceKey] = provenance;
    j[kWarningsKey] = warnings;
    return j.dump(2) + "\n";
}

// Runs one item: the runner, then its result file. Never throws.
ItemResult run_one(const BatchItem& item, const ItemKind& kind, const std::string& result_path,
                   const std::atomic<bool>& stop) {
    const auto t0 = std::chrono::steady_clock::now();
    // Stamped before the run: an input changed while it runs makes the next --resume redo it.
    const nlohmann::json provenance = item_provenance(item, kind.parameters);
    ItemResult r;
    if (!item.listing_error.empty()) {
        r.status = ItemStatus::Failed;
        r.error = item.listing_error;
    } else {
        try {
            r = kind.run(item, stop);
            if (has_result(r.status)) {
                if (r.result_json.empty()) throw InputError(item.id + ": the runner produced no result");
                write_output(result_path, with_provenance(r.result_json, provenance, r.warnings));
            }
        } catch (const std::exception& e) {
            r = ItemResult{};
            r.status = ItemStatus::Failed;
            r.error = e.what();
        }
    }
    r.result_json.clear();
    r.result_json.shrink_to_fit();
    if (!has_result(r.status)) {
        // A result left by an earlier run would make a later --resume skip this item.
        std::error_code ec;
        fs::remove(result_path, ec);
    }
    r.seconds = since_s(t0);
    return r;
}

}  // namespace

Summary run_batch(const std::vector<BatchItem>& items, const ItemKind& kind, const BatchConfig& config) {
    const auto t0 = std::chrono::steady_clock::now();
    std::error_code ec;
    fs::create_directories(config.out_dir, ec);
    if (ec || !fs::is_directory(config.out_dir))
        throw InputError(config.out_dir + ": cannot create output directory" + (ec ? ": " + ec.message() : ""));
    const fs::path out(config.out_dir);

    std::set<std::string> names;
    for (const auto& item : items) names.insert(item.id + kind.result_suffix);
    remove_stale_temporaries(config.out_dir, names);

    Summary s;
    s.kind = config.kind_name;
    s.shard = config.shard;
    s.input_items = config.input_items;
    s.jobs = config.jobs;
    s.rows.resize(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
        s.rows[i].index = items[i].index;
        s.rows[i].id = items[i].id;
    }

    // Resume first: what is already complete is not queued at all.
    std::vector<BatchItem> todo;
    std::vector<std::size_t> todo_row;
    for (std::size_t i = 0; i < items.size(); ++i) {
        const std::string name = items[i].id + kind.result_suffix;
        Recall recalled;
        if (config.resume && items[i].listing_error.empty())
            recalled = recall_complete_result(items[i], kind, (out / name).string(),
                                              item_provenance(items[i], kind.parameters));
        if (recalled.result) {
            s.rows[i].result = std::move(*recalled.result);
            s.rows[i].result_file = name;
            ++s.resumed;
        } else {
            if (!recalled.rerun_reason.empty()) {
                s.rows[i].note = "rerun: " + recalled.rerun_reason;
                ++s.rerun;
            }
            todo.push_back(items[i]);
            todo_row.push_back(i);
        }
    }
    if (config.progress) config.progress->add_done(s.resumed);

    PoolOptions pool;
    pool.jobs = config.jobs;
    pool.fail_fast = config.fail_fast;
    pool.interrupt = config.interrupt;
    auto work = [&](const BatchItem& item, const std::atomic<bool>& stop) {
        return run_one(item, kind, (out / (item.id + kind.result_suffix)).string(), stop);
    };
    DoneCallback on_done;
    TickCallback on_tick;
    if (config.progress) {
        on_done = [&](const BatchItem& item, const ItemResult& r) { config.progress->item_done(item, r); };
        on_tick = [&] { config.progress->tick(); };
    }
    PoolOutcome outcome = run_pool(todo, pool, work, on_done, on_tick);

    for (std::size_t t = 0; t < todo.size(); ++t) {
        SummaryRow& row = s.rows[todo_row[t]];
        row.result = std::move(outcome.results[t]);
        if (has_result(row.result.status)) row.result_file = todo[t].id + kind.result_suffix;
    }
    s.stopped = outcome.stopped;
    if (s.stopped == StopReason::Interrupted && config.interrupt_signal) s.stop_signal = config.interrupt_signal();
    s.wall_seconds = since_s(t0);
    if (config.progress) config.progress->finish();
    write_summary(s, config.out_dir, summary_basename(config.shard));
    return s;
}

}  // namespace choreoseg::cli::batch
