// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/batch_runners.h"

namespace choreoseg::cli::batch {

ItemKind make_item_kind(BatchMode mode, const KindOptions& options) {
    // Items run on several threads: both kinds rely on the audio module's analysis being
    // safe to call concurrently (it serialises FFTW planning itself).
    return mode == BatchMode::BeatsOnly ? beats_kind(options) : segments_kind(options);
}

}  // namespace choreoseg::cli::batch
