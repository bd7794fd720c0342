// SPDX-License-Identifier: GPL-3.0-or-later
// SIGINT/SIGTERM during a batch: the first one asks the run to stop taking items (those in
// flight finish and the summary is written); a second one kills the process as usual.
#pragma once

#include <atomic>

namespace choreoseg::cli::batch {

class StopSignals {
public:
    // Installs the handlers; the "stopping" note goes to `message_fd`.
    explicit StopSignals(int message_fd = 2);
    ~StopSignals();  // restores the previous ones
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

    static const std::atomic<bool>& requested();
    static int signal_number();  // the signal received, 0 if none
};

}  // namespace choreoseg::cli::batch
