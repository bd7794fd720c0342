// SPDX-License-Identifier: GPL-3.0-or-later
// --resume: an item whose result file exists, parses, is complete and was computed from the
// same inputs and settings (its provenance) is not run again; its summary row is rebuilt
// from the file. Any other item runs, and its row says why ("rerun: parameters changed"). Results are written atomically, so a killed
// run leaves either a whole file or none (plus perhaps a hidden temporary, removed here).
#pragma once

#include <optional>
#include <set>
#include <string>

#include "choreoseg/batch_item.h"

namespace choreoseg::cli::batch {

struct Recall {
    std::optional<ItemResult> result;  // set when the stored result still answers this run
    // Why a complete stored result was not used ("parameters changed", "inputs changed",
    // "no provenance recorded"); empty when there was none, it was truncated, or it was used.
    std::string rerun_reason;
};

// The row recalled from `result_path` when the file parses, kind.recall accepts it and its
// provenance matches `provenance` (item_provenance of this run). seconds is left empty:
// nothing was timed.
Recall recall_complete_result(const BatchItem& item, const ItemKind& kind, const std::string& result_path,
                              const nlohmann::json& provenance);

// Removes the hidden temporaries write_output leaves behind when killed mid-write
// (".<name>.tmp.XXXXXX") for the given file names in `dir`, in one pass. Only this run's
// names: other shards may be writing their own files into the same directory.
void remove_stale_temporaries(const std::string& dir, const std::set<std::string>& names);

}  // namespace choreoseg::cli::batch
