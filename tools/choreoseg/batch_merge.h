// SPDX-License-Identifier: GPL-3.0-or-later
// --merge DIR...: joins the summaries of shards (or of separate runs) into one.
#pragma once

#include <string>
#include <vector>

#include "choreoseg/batch_summary.h"

namespace choreoseg::cli::batch {

// Each input is a summary JSON file or a directory; a directory contributes its
// summary.shard-K-of-N.json files, or its summary.json when it has no shard summaries.
// Rows are ordered by their index in the original input; result paths are rewritten
// relative to `out_dir`. Throws InputError naming the file when a summary is unreadable,
// the summaries mix kinds or shard counts, an id appears twice, or a shard is missing.
Summary merge_summaries(const std::vector<std::string>& inputs, const std::string& out_dir);

}  // namespace choreoseg::cli::batch
