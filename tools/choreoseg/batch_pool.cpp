// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/batch_pool.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace choreoseg::cli::batch {

PoolOutcome run_pool(const std::vector<BatchItem>& items, const PoolOptions& options, const ItemRunner& work,
                     const DoneCallback& on_done, const TickCallback& on_tick) {
    const std::size_t n = items.size();
    PoolOutcome out;
    out.results.resize(n);
    std::atomic<bool> stop{false};
    std::atomic<std::size_t> next{0};
    std::mutex mu;
    std::condition_variable cv;
    std::size_t workers_left = 0;
    bool fail_fast_hit = false;

    auto worker = [&] {
        for (;;) {
            if (stop.load()) break;
            const std::size_t i = next.fetch_add(1);
            if (i >= n) break;
            ItemResult r;
            try {
                r = work(items[i], stop);
            } catch (const std::exception& e) {
                r = ItemResult{};
                r.status = ItemStatus::Failed;
                r.error = e.what();
            } catch (...) {
                r = ItemResult{};
                r.status = ItemStatus::Failed;
                r.error = "unknown error";
            }
            std::lock_guard<std::mutex> lock(mu);
            out.results[i] = std::move(r);
            if (on_done) on_done(items[i], out.results[i]);
            if (options.fail_fast && out.results[i].status == ItemStatus::Failed) {
                fail_fast_hit = true;
                stop.store(true);
            }
        }
        std::lock_guard<std::mutex> lock(mu);
        --workers_left;
        cv.notify_all();
    };

    const unsigned jobs = std::max(1u, std::min<unsigned>(options.jobs, static_cast<unsigned>(std::max<std::size_t>(n, 1))));
    std::vector<std::thread> threads;
    workers_left = jobs;
    threads.reserve(jobs);
    for (unsigned t = 0; t < jobs; ++t) threads.emplace_back(worker);

    const auto tick = std::chrono::duration<double>(options.tick_s);
    bool interrupted = false;
    {
        std::unique_lock<std::mutex> lock(mu);
        while (workers_left > 0) {
            cv.wait_for(lock, tick);
            if (options.interrupt && options.interrupt->load() && !interrupted) {
                interrupted = true;
                stop.store(true);
            }
            // Under the lock: the tick reads what on_done updates.
            if (on_tick) on_tick();
        }
    }
    for (auto& t : threads) t.join();

    const std::size_t started = std::min(next.load(), n);
    const char* why = interrupted ? "not run: the batch was interrupted" : "not run: --fail-fast stopped the batch";
    for (std::size_t i = started; i < n; ++i) {
        out.results[i] = ItemResult{};
        out.results[i].status = ItemStatus::Skipped;
        out.results[i].error = why;
    }
    if (interrupted) out.stopped = StopReason::Interrupted;
    else if (fail_fast_hit) out.stopped = StopReason::FailFast;
    return out;
}

}  // namespace choreoseg::cli::batch
