// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <filesystem>

#include "choreoseg/cli_common.h"
#include "support/test_support.h"

using choreoseg::cli::InputError;
using choreoseg::cli::require_readable_file;
using choreoseg::cli::write_output;
namespace fs = std::filesystem;

TEST(AtomicOutput, ReplacesTargetAndLeavesNoTemporary) {
    choreoseg::test::TempDir tmp;
    const fs::path target = tmp / "result.json";
    choreoseg::test::write_file(target, "old");
    write_output(target.string(), "{\"new\": true}\n");
    EXPECT_EQ(choreoseg::test::read_file(target), "{\"new\": true}\n");
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(tmp.path())) ++entries;
    EXPECT_EQ(entries, 1u);
    EXPECT_EQ(fs::status(target).permissions() & fs::perms::others_read, fs::perms::others_read);
}

TEST(AtomicOutput, UnwritableDirectoryIsAnInputErrorNamingThePath) {
    const std::string target = "/nonexistent-dir-for-choreoseg/out.json";
    try {
        write_output(target, "x");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(target), std::string::npos);
    }
}

TEST(RequireReadableFile, NamesTheMissingFile) {
    try {
        require_readable_file("/no/such/song.wav");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("/no/such/song.wav: ", 0), 0u);
    }
    choreoseg::test::TempDir tmp;
    EXPECT_THROW(require_readable_file(tmp.path().string()), InputError);
}
