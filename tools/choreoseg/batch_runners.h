// SPDX-License-Identifier: GPL-3.0-or-later
// The real per-item analyses: a beat grid (--beats-only) or a segmentation.
#pragma once

#include <optional>

#include "choreoseg/batch_item.h"
#include "choreoseg/batch_manifest.h"

namespace choreoseg::cli::batch {

// nullopt while the analysis the mode needs is not built.
std::optional<ItemKind> make_item_kind(BatchMode mode);

}  // namespace choreoseg::cli::batch
