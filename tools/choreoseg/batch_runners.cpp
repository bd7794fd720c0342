// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/batch_runners.h"

#include "choreoseg/batch_fftw_threads.h"

namespace choreoseg::cli::batch {

ItemKind make_item_kind(BatchMode mode, const KindOptions& options) {
    ItemKind k = mode == BatchMode::BeatsOnly ? beats_kind(options) : segments_kind(options);
    // Both kinds run the audio analysis, whose FFT plans need a thread-safe planner.
    k.concurrent = make_fftw_planner_thread_safe();
    return k;
}

}  // namespace choreoseg::cli::batch
