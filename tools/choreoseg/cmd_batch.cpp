// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg batch DIR|MANIFEST --out DIR`: whole databases. See docs/batch.md.
#include <memory>

#include "choreoseg/batch_cli.h"
#include "choreoseg/batch_runners.h"
#include "choreoseg/batch_stderr.h"
#include "choreoseg/commands.h"
#include "flag_rules.h"
#include "help_layout.h"
#include "choreoseg/pipeline/trackers.h"
#include "detector_params_cli.h"
#include "segment_params_cli.h"
#include "tracker_params_cli.h"
#include "segment_request_cli.h"
#include "number_checks.h"

namespace choreoseg::cli {

void add_batch_command(CLI::App& app, CommandRunner& selected) {
    auto opts = std::make_shared<batch::BatchCliOptions>();
    auto* cmd = app.add_subcommand("batch", "Segment or tempo-check a directory or manifest of items");
    cmd->add_option("input", opts->input,
                    "Directory of mocap+audio pairs (matched by stem) or a manifest CSV with columns "
                    "id,mocap,audio[,offset_s,bpm,first_beat_s,first_downbeat_s,check_bpm,meter,truth]");
    cmd->add_option("--out", opts->out_dir, "Output directory for <id>.segments.json|.beats.json and summary.*")
        ->required();
    cmd->add_flag("--beats-only", opts->beats_only, "Audio only: beat grids and --check-bpm per item");
    cmd->add_flag("--recursive", opts->recursive, "Look for pairs in subdirectories too");
    cmd->add_option("-j,--jobs", opts->jobs, "Items processed at once (default: the machine's cores)")
        ->check(positive_number());
    cmd->add_flag("--fail-fast", opts->fail_fast, "Stop at the first failed item");
    cmd->add_flag("--resume", opts->resume, "Skip items whose result file is already complete");
    cmd->add_option("--shard", opts->shard, "Process the K-th of N deterministic slices, e.g. 2/8");
    cmd->add_option("--merge", opts->merge, "Join shard summaries found in these directories into --out")
        ->expected(1, -1);
    cmd->add_flag("-q,--quiet", opts->quiet, "No progress, warnings or final line on stderr");
    auto kind = std::make_shared<batch::KindOptions>();
    cmd->add_option("--method", kind->method, "Segmentation method, as for `segment`")
        ->check(CLI::IsMember(method_choices()))
        ->capture_default_str();
    cmd->add_flag("--auto-offset", kind->auto_offset,
                  "Estimate each item's offset (searching around its offset_s), as `segment --auto-offset`");
    cmd->add_flag("--count-with-dancer,!--no-count-with-dancer", kind->count_with_dancer,
                  "Count each item's heard grid as its dancer does, as `segment --count-with-dancer` (default: on)");
    cmd->add_option("--offset-range", kind->offset_range_s, "With --auto-offset: search within +-this many seconds")
        ->check(non_negative_number())
        ->capture_default_str();
    cmd->add_option("--tracker", kind->tracker, "Beat tracker for every item's audio, as for `segment`")
        ->check(CLI::IsMember(pipeline::tracker_choices(true)))
        ->capture_default_str();
    cmd->add_option("--meter", kind->meter, "Beats per bar for items without a meter column")->check(number_in(1, 16));
    cmd->add_option("--fps", kind->fps, "Segment mode: override every take's frame rate")->check(positive_number());
    cmd->add_option("--joint", kind->joints, "Segment mode: name a body role's joint, ROLE=NAME; repeatable");
    cmd->add_option("--clips", kind->clips_dir,
                    "Segment mode: each item's segments as clips in DIR/<id>/ (as `segment --clips`)");
    add_tracker_param_options(cmd, kind->hearing);
    add_segment_param_options(cmd, kind->params);
    add_detector_param_options(cmd, kind->detectors);
    cmd->add_option("--bpm-tolerance", kind->bpm_tolerance_pct,
                    "Tolerance of the check_bpm column in percent (default 2)")
        ->check(positive_number());
    cmd->add_option("--tolerance-beats", kind->truth_tolerance_beats,
                    "Truth boundaries match within this many beats (default 0.5)")
        ->check(positive_number());
    arrange_help(cmd, {"choreoseg batch dances/ --out results/ --jobs 4 --resume",
                       "choreoseg batch songs.csv --beats-only --out grids/ --bpm-tolerance 3"});
    cmd->callback([opts, kind, cmd, &selected] {
        refuse_ignored_flags(*cmd);
        selected = [opts, kind] {
            const batch::KindFactory factory = [kind](batch::BatchMode mode) {
                return std::optional<batch::ItemKind>(batch::make_item_kind(mode, *kind));
            };
            batch::SavedStderr err;
            return batch::run_batch_cli(*opts, factory, err.stream(), std::nullopt, err.fd());
        };
    });
}

}  // namespace choreoseg::cli
