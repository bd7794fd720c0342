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
