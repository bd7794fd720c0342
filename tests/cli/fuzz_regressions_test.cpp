// SPDX-License-Identifier: GPL-3.0-or-later
// Inputs the fuzzers found (tests/fuzz/regressions/), replayed through the real commands:
// each must be refused with exit 1 and one line naming the file, never a crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <utility>

#include "support/test_support.h"

namespace fs = std::filesystem;
using choreoseg::test::run_cli;
using choreoseg::test::source_dir;

namespace {
void expect_clean_refusal(const std::string& sub, const fs::path& input) {
    const auto r = run_cli({sub, input.string()});
    EXPECT_EQ(r.exit_code, 1) << input << ": " << r.err;
    EXPECT_NE(r.err.find(input.string()), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "expected one line: " << r.err;
    EXPECT_TRUE(r.out.empty());
}
}  // namespace

TEST(FuzzRegressions, WavHeadersWithExtremeSampleRatesAreRefused) {
    const fs::path dir = source_dir() / "tests/fuzz/regressions/audio_decode";
    expect_clean_refusal("beats", dir / "huge_sample_rate.wav");
    expect_clean_refusal("beats", dir / "tiny_sample_rate.wav");
}

TEST(FuzzRegressions, DanceWithMelodyNumberOverflowIsRefused) {
    choreoseg::test::TempDir tmp;
    // The reader picks its format by extension, so give the fuzz input a .json name.
    const fs::path input = tmp / "skeletons.json";
    fs::copy_file(source_dir() / "tests/fuzz/regressions/dwm_json/number_overflow", input);
    expect_clean_refusal("inspect", input);
}

TEST(FuzzRegressions, ManifestCellsWithLineBreaksGiveOneLineErrors) {
    // Quoted CSV fields may hold line breaks; an error quoting one must stay one line.
    const fs::path dir = source_dir() / "tests/fuzz/regressions/batch_manifest";
    const std::pair<const char*, const char*> cases[] = {
        {"header_line_break.csv", ":1: unknown column \"\\x0a\""},
        {"number_line_break.csv", ":2: bpm \"1\\x0a2\" is not a number"},
        {"id_line_break.csv", ":2: id \"a/\\x0ab\" contains a path separator"},
    };
    for (const auto& [name, problem] : cases) {
        choreoseg::test::TempDir out;
        const fs::path input = dir / name;
        const auto r = run_cli({"batch", input.string(), "--out", (out / "results").string()});
        EXPECT_EQ(r.exit_code, 1) << name << ": " << r.err;
        EXPECT_EQ(r.err.rfind("choreoseg batch: " + input.string() + problem, 0), 0u) << r.err;
        EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "expected one line: " << r.err;
    }
}
