// SPDX-License-Identifier: GPL-3.0-or-later
// What a batch result was computed from: its input files (path, size, modification time)
// and every setting that shapes it (the item's columns and the run's flags). Stored in the
// result file under "provenance", so --resume can tell a result that still answers this
// run from one made with other inputs or settings.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "choreoseg/batch_item.h"

namespace choreoseg::cli::batch {

// The key under which a result file records its provenance.
inline constexpr const char* kProvenanceKey = "provenance";
// The key under which a result file keeps the item's warnings, for the recalled row.
inline constexpr const char* kWarningsKey = "batch_warnings";

// {"inputs": {"mocap"|"audio"|"truth": {"path", "size", "mtime_ns"}}, "parameters": {...}}:
// the item's files as they are now on disk (a missing file records only its path) and its
// columns merged with `run_parameters` (the kind's flags).
nlohmann::json item_provenance(const BatchItem& item, const nlohmann::json& run_parameters);

// Why a stored result no longer answers `now`: "inputs changed", "parameters changed",
// "no provenance recorded" (a result from before provenance was kept); empty when it does.
std::string provenance_change(const nlohmann::json& stored_result, const nlohmann::json& now);

}  // namespace choreoseg::cli::batch
