// SPDX-License-Identifier: GPL-3.0-or-later
// SIGKILL at random points while a subcommand writes its result: the output file must be
// either the previous complete file or the new complete one, never a torn mixture. For
// `segment --clips DIR`, every clip present after a kill is complete (byte-identical to an
// uninterrupted run's) and the clips present are the first k of the full run's. A kill can
// leave a hidden temporary file (".NAME.tmp.XXXXXX", never a result name) behind: a killed
// process cannot remove it, and no reader mistakes it for output.
#include <fcntl.h>
#include <sndfile.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>
#include <vector>

#include "choreoseg/motion/bvh_reader.h"

#include "support/test_support.h"

namespace fs = std::filesystem;
using choreoseg::test::read_file;
using choreoseg::test::source_dir;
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

// Runs `args` once to the end and returns its wall time in microseconds.
long timed_run(const std::vector<std::string>& args) {
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_EQ(choreoseg::test::wait_process(choreoseg::test::spawn_cli(args)), 0);
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0)
        .count();
}

// Starts `args`, kills it with SIGKILL after `delay_us`; true when the kill interrupted it.
bool kill_after(const std::vector<std::string>& args, long delay_us) {
    const int pid = choreoseg::test::spawn_cli(args);
    EXPECT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us));
    ::kill(pid, SIGKILL);
    return choreoseg::test::wait_process(pid) == 128 + SIGKILL;
}

// Clip files of a clips directory (hidden temporaries left by a kill are not results).
std::map<std::string, std::string> visible_files(const fs::path& dir) {
    std::map<std::string, std::string> out;
    if (!fs::exists(dir)) return out;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        // The index (clips.csv) is written after the clips; this test is about the clips.
        if (name.front() != '.' && name != "clips.csv") out[name] = read_file(e.path());
    }
    return out;
}

const fs::path kSampleDir = source_dir() / "data/sample";

std::vector<std::string> segment_args(const std::vector<std::string>& extra) {
    std::vector<std::string> args{"segment", (kSampleDir / "dance.bvh").string(), "--audio",
                                  (kSampleDir / "song.wav").string(), "--offset", "0.25"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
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

TEST(NothingLost, SegmentKilledAtRandomPointsLeavesOldOrNewOutput) {
    TempDir tmp;
    const fs::path out = tmp / "seg.json";
    const auto args = segment_args({"-o", out.string()});
    const long full_us = timed_run(args);
    const std::string fresh = read_file(out);
    ASSERT_FALSE(nlohmann::json::parse(fresh)["segments"].empty());

    const std::string old = "{\"old\": true}\n";
    std::mt19937 rng(4321);
    std::uniform_int_distribution<long> delay_us(0, full_us + full_us / 4);
    int killed_mid_run = 0;
    for (int trial = 0; trial < 12; ++trial) {
        write_file(out, old);
        if (kill_after(args, delay_us(rng))) ++killed_mid_run;
        const std::string now = read_file(out);
        EXPECT_TRUE(now == old || now == fresh) << "trial " << trial << ": torn output of "
                                                << now.size() << " bytes";
    }
    EXPECT_GE(killed_mid_run, 4);
}

TEST(NothingLost, SegmentClipsKilledAtRandomPointsLeavesOnlyCompleteClips) {
    TempDir tmp;
    const fs::path full_dir = tmp / "full";
    const long full_us = timed_run(segment_args({"--clips", full_dir.string()}));
    const auto full = visible_files(full_dir);
    ASSERT_GE(full.size(), 4u) << "the sample should cut into several clips";
    for (const auto& [name, text] : full)
        ASSERT_NO_THROW((void)choreoseg::motion::parse_bvh(text, name)) << name;

    std::mt19937 rng(99);
    std::uniform_int_distribution<long> delay_us(0, full_us + full_us / 4);
    int killed_mid_run = 0, partial_sets = 0;
    std::uniform_int_distribution<long> after_first_clip_us(0, 20000);
    for (int trial = 0; trial < 12; ++trial) {
        const fs::path dir = tmp / ("trial" + std::to_string(trial));
        const auto args = segment_args({"--clips", dir.string()});
        if (trial < 8) {
            if (kill_after(args, delay_us(rng))) ++killed_mid_run;
        } else {
            // Writing the clips is a small part of a run: aim some kills at it by waiting
            // for the first clip to appear.
            const int pid = choreoseg::test::spawn_cli(args);
            ASSERT_GT(pid, 0);
            const auto deadline = std::chrono::steady_clock::now() + std::chrono::microseconds(4 * full_us);
            while (visible_files(dir).empty() && std::chrono::steady_clock::now() < deadline)
                std::this_thread::sleep_for(std::chrono::microseconds(200));
            std::this_thread::sleep_for(std::chrono::microseconds(after_first_clip_us(rng)));
            ::kill(pid, SIGKILL);
            if (choreoseg::test::wait_process(pid) == 128 + SIGKILL) ++killed_mid_run;
        }
        const auto present = visible_files(dir);
        // Clips are written in order, so the ones present are the first k of the full run.
        std::size_t k = 0;
        for (const auto& [name, text] : full) {
            const auto it = present.find(name);
            if (it == present.end()) break;
            EXPECT_EQ(it->second, text) << "trial " << trial << ": " << name << " is torn ("
                                        << it->second.size() << " of " << text.size() << " bytes)";
            ++k;
        }
        EXPECT_EQ(k, present.size()) << "trial " << trial << ": clips present are not a prefix";
        if (k > 0 && k < full.size()) ++partial_sets;
    }
    EXPECT_GE(killed_mid_run, 4);
    // Kills must land while clips are being written too, or the prefix check proves little.
    EXPECT_GE(partial_sets, 1);
}
