// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/batch_runners.h"

namespace choreoseg::cli::batch {

// The beat analysis (issue 3) and the segmentation (issue 5) have not landed yet.
std::optional<ItemKind> make_item_kind(BatchMode) { return std::nullopt; }

}  // namespace choreoseg::cli::batch
