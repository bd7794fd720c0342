// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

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

TEST(AtomicOutput, WritesThroughASymlinkAndKeepsTheLink) {
    choreoseg::test::TempDir tmp;
    fs::create_directory(tmp / "real");
    const fs::path target = tmp / "real" / "result.json";
    choreoseg::test::write_file(target, "old");
    const fs::path link = tmp / "link.json";
    fs::create_symlink(fs::path("real") / "result.json", link);
    write_output(link.string(), "new\n");
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_EQ(choreoseg::test::read_file(target), "new\n");
    // The temporary lives beside the target, not beside the link.
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(tmp / "real")) ++entries;
    EXPECT_EQ(entries, 1u);
}

TEST(AtomicOutput, DanglingSymlinkCreatesItsTarget) {
    choreoseg::test::TempDir tmp;
    const fs::path link = tmp / "link.json";
    fs::create_symlink(tmp / "made.json", link);
    write_output(link.string(), "x");
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_EQ(choreoseg::test::read_file(tmp / "made.json"), "x");
}

TEST(AtomicOutput, SymlinkLoopIsAnInputError) {
    choreoseg::test::TempDir tmp;
    fs::create_symlink(tmp / "b", tmp / "a");
    fs::create_symlink(tmp / "a", tmp / "b");
    EXPECT_THROW(write_output((tmp / "a").string(), "x"), InputError);
}

TEST(AtomicOutput, FifoIsWrittenNotReplaced) {
    choreoseg::test::TempDir tmp;
    const fs::path fifo = tmp / "pipe";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    // A non-blocking reader is open before the write, so neither side waits for the other.
    const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
    ASSERT_GE(reader, 0);
    write_output(fifo.string(), "through the pipe");
    EXPECT_EQ(fs::status(fifo).type(), fs::file_type::fifo);
    char buf[64] = {};
    const ssize_t n = ::read(reader, buf, sizeof buf);
    ::close(reader);
    EXPECT_EQ(std::string(buf, n > 0 ? static_cast<std::size_t>(n) : 0u), "through the pipe");
}

TEST(AtomicOutput, DeviceIsWrittenNotReplaced) {
    choreoseg::test::TempDir tmp;
    const fs::path dev = tmp / "null";
    // A private copy of /dev/null's node, so the test never risks the real one.
    if (::mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0)
        GTEST_SKIP() << "cannot create a device node here (needs CAP_MKNOD)";
    write_output(dev.string(), "discarded");
    EXPECT_EQ(fs::status(dev).type(), fs::file_type::character);
}

TEST(AtomicOutput, DirectoryIsAnInputError) {
    choreoseg::test::TempDir tmp;
    EXPECT_THROW(write_output(tmp.path().string(), "x"), InputError);
    EXPECT_TRUE(fs::is_directory(tmp.path()));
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
