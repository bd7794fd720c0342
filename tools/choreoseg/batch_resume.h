// SPDX-License-Identifier: GPL-3.0-or-later
// --resume: an item whose result file exists, parses and is complete is not run again;
// its summary row is rebuilt from the file. Results are written atomically, so a killed
// run leaves either a whole file or none (plus perhaps a hidden temporary, removed here).
#pragma once

#include <optional>
#include <set>
#include <string>

#include "choreoseg/batch_item.h"

namespace choreoseg::cli::batch {

// The row recalled from `result_path`, or nullopt when the file is missing, unreadable,
// not JSON, or rejected by kind.recall. seconds is left empty: nothing was timed.
std::optional<ItemResult> recall_complete_result(const BatchItem& item, const ItemKind& kind,
                                                 const std::string& result_path);

// Removes the hidden temporaries write_output leaves behind when killed mid-write
// (".<name>.tmp.XXXXXX") for the given file names in `dir`, in one pass. Only this run's
// names: other shards may be writing their own files into the same directory.
void remove_stale_temporaries(const std::string& dir, const std::set<std::string>& names);

}  // namespace choreoseg::cli::batch
