// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/batch_cli.h"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <thread>

#include "choreoseg/batch_engine.h"
#include "choreoseg/batch_merge.h"
#include "choreoseg/batch_pairing.h"
#include "choreoseg/batch_shard.h"
#include "choreoseg/batch_signals.h"
#include "choreoseg/cli_common.h"

namespace choreoseg::cli::batch {

namespace {

unsigned default_jobs() {
    const unsigned cores = std::thread::hardware_concurrency();
    return cores > 0 ? cores : 1;
}

int run_merge(const BatchCliOptions& o, std::ostream& err) {
    std::error_code ec;
    std::filesystem::create_directories(o.out_dir, ec);
    if (!std::filesystem::is_directory(o.out_dir)) throw InputError(o.out_dir + ": cannot create output directory");
    Summary merged = merge_summaries(o.merge, o.out_dir);
    write_summary(merged, o.out_dir, "summary");
    if (!o.quiet) err << "choreoseg batch: merged " << summary_line(merged) << "\n";
    return exit_code(merged);
}

}  // namespace

std::vector<BatchItem> list_items(const BatchCliOptions& o, std::ostream& err) {
    const BatchMode mode = o.beats_only ? BatchMode::BeatsOnly : BatchMode::Segment;
    std::error_code ec;
    if (std::filesystem::is_directory(o.input, ec)) {
        PairingResult paired = pair_directory(o.input, o.recursive, mode);
        if (!o.quiet)
            for (const auto& w : paired.warnings) err << "choreoseg batch: " << w << "\n";
        return std::move(paired.items);
    }
    if (o.recursive) throw CLI::ValidationError("--recursive", "applies to a directory input only");
    return read_manifest(o.input, mode);
}

int run_batch_cli(const BatchCliOptions& o, const KindFactory& kinds, std::ostream& err,
                  std::optional<ProgressStyle> style, int err_fd) {
    if (o.out_dir.empty()) throw CLI::ValidationError("--out", "is required");
    if (!o.merge.empty()) {
        if (!o.input.empty()) throw CLI::ValidationError("--merge", "takes summaries, not an input to run");
        return run_merge(o, err);
    }
    if (o.input.empty()) throw CLI::ValidationError("input", "a directory or manifest CSV is required");
    ShardSpec shard;
    if (!o.shard.empty()) {
        try {
            shard = parse_shard(o.shard);
        } catch (const std::invalid_argument& e) {
            throw CLI::ValidationError("--shard", e.what());
        }
    }
    const BatchMode mode = o.beats_only ? BatchMode::BeatsOnly : BatchMode::Segment;
    const std::optional<ItemKind> kind = kinds(mode);
    if (!kind) return not_built_yet(o.beats_only ? "batch --beats-only" : "batch", o.beats_only ? 3 : 5);

    const std::vector<BatchItem> all = list_items(o, err);
    const std::vector<BatchItem> items = select_shard(all, shard);

    BatchConfig config;
    config.kind_name = mode == BatchMode::BeatsOnly ? "beats" : "segments";
    config.out_dir = o.out_dir;
    config.jobs = o.jobs > 0 ? o.jobs : default_jobs();
    config.fail_fast = o.fail_fast;
    config.resume = o.resume;
    config.shard = shard;
    config.input_items = all.size();

    const ProgressStyle chosen = o.quiet ? ProgressStyle::Quiet : style.value_or(default_progress_style(err_fd));
    ProgressReporter progress(chosen, err, items.size());
    config.progress = &progress;

    StopSignals signals(err_fd);
    config.interrupt = &StopSignals::requested();
    config.interrupt_signal = &StopSignals::signal_number;
    const Summary s = run_batch(items, *kind, config);
    if (!o.quiet) {
        err << "choreoseg batch: " << summary_line(s);
        if (s.resumed) err << " (" << s.resumed << " recalled by --resume)";
        if (s.rerun) err << " (" << s.rerun << " rerun: inputs or parameters changed, see summary.csv)";
        err << "\n";
    }
    return exit_code(s);
}

}  // namespace choreoseg::cli::batch
