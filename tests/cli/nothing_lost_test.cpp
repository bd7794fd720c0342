// SPDX-License-Identifier: GPL-3.0-or-later
// SIGKILL at random points while a subcommand writes its result: the output file must be
// either the previous complete file or the new complete one, never a torn mixture.
#include <fcntl.h>
#include <sndfile.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>
#include <vector>

#include "support/test_support.h"

namespace fs = std::filesystem;
using choreoseg::test::read_file;
using choreoseg::test::TempDir;
using choreoseg::test::write_file;

namespace {

// 60 s of stereo 44.1 kHz kick-like clicks at 120 BPM: long enough that analysis takes a
// noticeable time, so kills land before, during and after the write.
void write_click_track(const fs::path& path) {
    constexpr int kRate = 44100;
    constexpr int kSeconds = 60;
    SF_INFO info{};
    info.samplerate = kRate;
    info.channels = 2;
    info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
    SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
    ASSERT_NE(f, nullptr) << sf_strerror(nullptr);
    std::vector<float> frames(static_cast<std::size_t>(kRate) * kSeconds * 2, 0.0f);
    const int period = kRate / 2;
    for (int start = kRate / 4; start < kRate * kSeconds; start += period)
        for (int i = 0; i < 2000 && start + i < kRate * kSeconds; ++i) {
            const float v = 0.8f * std::exp(-i / 300.0f) * std::sin(2.0f * 3.14159265f * 60.0f * i / kRate);
            frames[2 * static_cast<std::size_t>(start + i)] = v;
            frames[2 * static_cast<std::size_t>(start + i) + 1] = v;
        }
    sf_writef_float(f, frames.data(), kRate * kSeconds);
    sf_close(f);
}

}  // namespace

TEST(NothingLost, BeatsKilledAtRandomPointsLeavesOldOrNewOutput) {
    TempDir tmp;
    const fs::path song = tmp / "song.wav";
    write_click_track(song);
    const fs::path out = tmp / "beats.json";
    const std::vector<std::string> args{"beats", song.string(), "-o", out.string()};

    // One uninterrupted run: the new content, and how long a run takes.
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_EQ(choreoseg::test::wait_process(choreoseg::test::spawn_cli(args)), 0);
    const auto full_us =
        std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0).count();
    const std::string fresh = read_file(out);
    ASSERT_FALSE(nlohmann::json::parse(fresh)["beats"].empty());

    const std::string old = "{\"old\": true}\n";
    std::mt19937 rng(1234);
    std::uniform_int_distribution<long> delay_us(0, full_us + full_us / 4);
    int killed_mid_run = 0;
    for (int trial = 0; trial < 16; ++trial) {
        write_file(out, old);
        const int pid = choreoseg::test::spawn_cli(args);
        ASSERT_GT(pid, 0);
        std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));
        ::kill(pid, SIGKILL);
        if (choreoseg::test::wait_process(pid) == 128 + SIGKILL) ++killed_mid_run;
        const std::string now = read_file(out);
        EXPECT_TRUE(now == old || now == fresh) << "trial " << trial << ": torn output of "
                                                << now.size() << " bytes";
    }
    // The schedule must actually interrupt runs, or the test proves nothing.
    EXPECT_GE(killed_mid_run, 4);
}
