// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace choreoseg::test {

// ../shared/data beside the checkout, or $CHOREOSEG_SHARED_DATA; nullopt when absent
// (a fresh clone has no third-party data).
std::optional<std::filesystem::path> shared_data_dir();

// The project's source tree (for data/ and the generated sample).
std::filesystem::path source_dir();
// The committed sample (data/sample: a generated take, its song and its truth).
std::filesystem::path sample_dir();
// The built `choreoseg` binary.
std::string choreoseg_binary();

// A fresh temporary directory, removed by the destructor.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
    std::filesystem::path path_;
};

struct CliResult {
    int exit_code = -1;
    std::string out;
    std::string err;
};

// Runs the built `choreoseg` binary with the given arguments (no shell involved),
// capturing stdout and stderr; stdin is /dev/null.
CliResult run_cli(const std::vector<std::string>& args);

// Starts argv[0] (looked up on PATH) with stdin /dev/null and stdout/stderr to the given
// files (or /dev/null when empty); returns its pid. wait_process() returns its exit code,
// or 128 + signal when it was killed, as a shell reports it.
int spawn_process(const std::vector<std::string>& argv, const std::string& out_path = "",
                  const std::string& err_path = "");
int wait_process(int pid);
// spawn_process for the built `choreoseg` binary with these arguments.
int spawn_cli(const std::vector<std::string>& args, const std::string& out_path = "",
              const std::string& err_path = "");

// A 16-bit PCM WAV of mono samples in [-1, 1] (clipped), for tests that need audio on disk.
void write_wav_pcm16(const std::filesystem::path& p, const std::vector<float>& samples, int rate);

// True when the text is exactly one newline-terminated line (how every error is printed).
bool is_one_line(const std::string& s);

std::string read_file(const std::filesystem::path& p);
void write_file(const std::filesystem::path& p, const std::string& content);

}  // namespace choreoseg::test

// Skips the current test with a clear message when ../shared/data/<sub> is absent.
#define CHOREOSEG_REQUIRE_SHARED_DATA(var, sub)                                              \
    auto var##_root = ::choreoseg::test::shared_data_dir();                                  \
    if (!var##_root || !std::filesystem::exists(*var##_root / (sub)))                        \
        GTEST_SKIP() << "shared data not found (" << (sub)                                   \
                     << "): set CHOREOSEG_SHARED_DATA or place shared/ beside the checkout"; \
    const std::filesystem::path var = *var##_root / (sub)
