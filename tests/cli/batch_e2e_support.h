// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers for the batch end-to-end tests: songs the tests write themselves (a click track
// with accented downbeats, so the tempo is known exactly), and starting processes that the
// test can signal while they run.
#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "support/test_support.h"


namespace choreoseg::test {

// A mono 16-bit WAV of `duration_s` with a click on every beat at `bpm`, louder on the
// first beat of each bar of four.
inline void write_click_wav(const std::filesystem::path& path, double bpm, double duration_s) {
    constexpr int kRate = 22050;
    constexpr double kClickS = 0.03;       // long enough to carry low-band energy
    constexpr double kClickHz = 1000.0;
    const std::size_t n = static_cast<std::size_t>(duration_s * kRate);
    std::vector<float> pcm(n, 0.0f);
    const double period = 60.0 / bpm;
    int beat = 0;
    for (double t = 0.25; t < duration_s - kClickS; t += period, ++beat) {
        const double gain = beat % 4 == 0 ? 0.9 : 0.45;
        const std::size_t start = static_cast<std::size_t>(t * kRate);
        for (std::size_t i = 0; i < static_cast<std::size_t>(kClickS * kRate) && start + i < n; ++i) {
            const double x = static_cast<double>(i) / kRate;
            const double v = gain * std::exp(-x / 0.006) * std::sin(2 * M_PI * kClickHz * x);
            pcm[start + i] = static_cast<float>(v);
        }
    }
    write_wav_pcm16(path, pcm, kRate);
}

// A process started in the background, stdout/stderr to files, stdin /dev/null.
class Process {
public:
    Process(const std::vector<std::string>& argv, const std::filesystem::path& log_dir)
        : pid_(spawn_process(argv, (log_dir / "stdout").string(), (log_dir / "stderr").string())) {}
    ~Process() {
        if (pid_ > 0) {
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, nullptr, 0);
        }
    }
    Process(const Process&) = delete;
    Process& operator=(const Process&) = delete;

    void signal(int sig) const { ::kill(pid_, sig); }

    // The exit status as a shell reports it (128 + signal when killed).
    int wait() {
        const int code = wait_process(pid_);
        pid_ = -1;
        return code;
    }

private:
    pid_t pid_ = -1;
};

// Runs a command to completion; returns its exit status.
inline int run_to_end(const std::vector<std::string>& argv, const std::filesystem::path& log_dir) {
    Process p(argv, log_dir);
    return p.wait();
}

// Waits until `dir` holds at least `count` files ending in `suffix`; false after `timeout`.
inline bool wait_for_files(const std::filesystem::path& dir, const std::string& suffix, std::size_t count,
                           std::chrono::seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
        std::size_t n = 0;
        std::error_code ec;
        for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
            const std::string name = it->path().filename().string();
            if (name.size() > suffix.size() && name.front() != '.' &&
                name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
                ++n;
        }
        if (n >= count) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
}

inline bool on_path(const std::string& program) {
    const char* path = std::getenv("PATH");
    if (!path) return false;
    std::string p = path;
    std::size_t start = 0;
    while (start <= p.size()) {
        const std::size_t end = p.find(':', start);
        const std::string dir = p.substr(start, end == std::string::npos ? std::string::npos : end - start);
        if (!dir.empty() && ::access((std::filesystem::path(dir) / program).c_str(), X_OK) == 0) return true;
        if (end == std::string::npos) break;
        start = end + 1;
    }
    return false;
}

}  // namespace choreoseg::test
