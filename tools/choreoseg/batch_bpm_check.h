// SPDX-License-Identifier: GPL-3.0-or-later
// The manual-BPM check of one batch item, shared by the beats and the segments kinds: the
// same comparison `choreoseg beats --check-bpm` makes (audio::check_bpm), stored in the
// result as "check_bpm" and read back by --resume.
#pragma once

#include <optional>

#include <nlohmann/json.hpp>

#include "choreoseg/batch_item.h"

namespace choreoseg::cli::batch {

// Fills tempo_bpm from the beats JSON and, when the item has check_bpm, the check's fields
// and status (bpm_mismatch when it disagrees); adds "check_bpm" to `grid_json`.
void apply_bpm_check(const BatchItem& item, double tolerance_pct, nlohmann::json& grid_json, ItemResult& r);

// The same fields read back from a stored beats JSON; throws std::runtime_error when the
// stored check does not match the item's current check_bpm (then the item is recomputed).
void recall_bpm_check(const BatchItem& item, const nlohmann::json& grid_json, ItemResult& r);

}  // namespace choreoseg::cli::batch
