// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/batch_signals.h"

#include <unistd.h>

#include <csignal>

namespace choreoseg::cli::batch {

namespace {

std::atomic<bool> g_requested{false};
std::atomic<int> g_signal{0};
std::atomic<int> g_message_fd{STDERR_FILENO};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "the handler may only touch lock-free atomics");

struct sigaction g_old_int {};
struct sigaction g_old_term {};

extern "C" void on_stop_signal(int sig) {
    g_signal.store(sig);
    g_requested.store(true);
    // A second signal takes the default action: the user insists.
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    ::sigaction(sig, &dfl, nullptr);
    static const char msg[] =
        "\nchoreoseg batch: stopping after the items in flight (signal again to abort)\n";
    const ssize_t ignored = ::write(g_message_fd.load(), msg, sizeof msg - 1);
    (void)ignored;
}

}  // namespace

StopSignals::StopSignals(int message_fd) {
    g_message_fd.store(message_fd);
    g_requested.store(false);
    g_signal.store(0);
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    ::sigaction(SIGINT, &sa, &g_old_int);
    ::sigaction(SIGTERM, &sa, &g_old_term);
}

StopSignals::~StopSignals() {
    ::sigaction(SIGINT, &g_old_int, nullptr);
    ::sigaction(SIGTERM, &g_old_term, nullptr);
}

const std::atomic<bool>& StopSignals::requested() { return g_requested; }
int StopSignals::signal_number() { return g_signal.load(); }

}  // namespace choreoseg::cli::batch
