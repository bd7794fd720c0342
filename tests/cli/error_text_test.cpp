// SPDX-License-Identifier: GPL-3.0-or-later
// What a user reads when a command line or an input is wrong: one line, prefixed
// "choreoseg SUBCOMMAND:", readable numbers, suggestions for slips, valid UTF-8.
#include <gtest/gtest.h>

#include <string>

#include "choreoseg/core/quote_input.h"
#include "support/test_support.h"

using choreoseg::test::run_cli;

namespace {


bool valid_utf8(const std::string& s) {
    for (std::size_t i = 0; i < s.size();) {
        const std::size_t n = choreoseg::detail::utf8_sequence_length(s, i);
        if (n == 0) return false;
        i += n;
    }
    return true;
}

}  // namespace

TEST(ErrorText, BadNumbersReadLikeSentences) {
    const struct {
        const char* value;
        const char* says;
    } cases[] = {{"-130", "--bpm: must be greater than 0, got -130"},
                 {"0", "--bpm: must be greater than 0, got 0"},
                 {"abc", "--bpm: expects a number, got 'abc'"}};
    for (const auto& c : cases) {
        const auto r = run_cli({"segment", "no.bvh", "--bpm", c.value});
        EXPECT_EQ(r.exit_code, 2) << r.err;
        EXPECT_EQ(r.err.rfind("choreoseg segment: ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
        EXPECT_LT(r.err.size(), 120u) << r.err;
        EXPECT_TRUE(choreoseg::test::is_one_line(r.err)) << r.err;
    }
    const auto range = run_cli({"segment", "no.bvh", "--bpm", "120", "--snap-window-beats", "0.7"});
    EXPECT_EQ(range.exit_code, 2);
    EXPECT_NE(range.err.find("must be 0 to 0.5, got 0.7"), std::string::npos) << range.err;
}

TEST(ErrorText, MisspeltFlagSuggestsTheRealOne) {
    const auto r = run_cli({"segment", "no.bvh", "--bmp", "130"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("did you mean --bpm?"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.rfind("choreoseg segment: ", 0), 0u) << r.err;
    EXPECT_TRUE(choreoseg::test::is_one_line(r.err)) << r.err;
    const auto far = run_cli({"segment", "no.bvh", "--zzzzzz"});
    EXPECT_EQ(far.exit_code, 2);
    EXPECT_EQ(far.err.find("did you mean"), std::string::npos) << far.err;
    EXPECT_NE(far.err.find("--zzzzzz"), std::string::npos) << far.err;
}

TEST(ErrorText, MisspeltSubcommandSuggestsTheRealOne) {
    const auto r = run_cli({"segmnet", "dance.bvh"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("did you mean 'segment'?"), std::string::npos) << r.err;
    EXPECT_TRUE(choreoseg::test::is_one_line(r.err)) << r.err;
    const auto none = run_cli({});
    EXPECT_EQ(none.exit_code, 2);
    EXPECT_NE(none.err.find("segment"), std::string::npos) << none.err;
}

TEST(ErrorText, InputErrorsArePrefixedWithTheSubcommand) {
    for (const char* sub : {"beats", "inspect", "segment"}) {
        const auto r = run_cli({sub, "/no/such/input.file"});
        EXPECT_EQ(r.err.rfind(std::string("choreoseg ") + sub + ": /no/such/input.file", 0), 0u) << r.err;
    }
}

TEST(ErrorText, BvhErrorQuotingBrokenBytesIsValidUtf8) {
    choreoseg::test::TempDir tmp;
    const auto bvh = tmp / "mutated.bvh";
    choreoseg::test::write_file(bvh,
                                "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition Zposition\n"
                                "  End Site\n  {\n    OFFSET 0 1 0\n  }\n}\nMOTION\nFrames: 2\nFrame Time: 0.01\n"
                                "0 0 0\n1 -3.8350\xb1-14.2032 0\n");
    const auto r = run_cli({"inspect", bvh.string()});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("\\xb1"), std::string::npos) << r.err;
    EXPECT_TRUE(valid_utf8(r.err)) << r.err;
    EXPECT_TRUE(choreoseg::test::is_one_line(r.err));
}
