// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end checks of the conventions every subcommand keeps.
#include <gtest/gtest.h>

#include "support/test_support.h"

using choreoseg::test::run_cli;

TEST(CliConventions, VersionPrintsTheProjectVersion) {
    const auto r = run_cli({"--version"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.out.find(std::string("choreoseg ") + CHOREOSEG_VERSION), std::string::npos) << r.out;
}

TEST(CliConventions, HelpListsEverySubcommand) {
    const auto r = run_cli({"--help"});
    EXPECT_EQ(r.exit_code, 0);
    for (const char* sub : {"beats", "inspect", "segment", "eval", "batch"})
        EXPECT_NE(r.out.find(sub), std::string::npos) << sub;
}

TEST(CliConventions, SubcommandHelpWorks) {
    const auto r = run_cli({"beats", "--help"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.out.find("--format"), std::string::npos);
}

TEST(CliConventions, UnknownFlagIsAUsageError) {
    EXPECT_EQ(run_cli({"beats", "--no-such-flag", "x.wav"}).exit_code, 2);
    EXPECT_EQ(run_cli({"--no-such-flag"}).exit_code, 2);
    EXPECT_EQ(run_cli({}).exit_code, 2);
    EXPECT_EQ(run_cli({"no-such-subcommand"}).exit_code, 2);
}

TEST(CliConventions, MissingInputFileExitsOneWithOneLineNamingIt) {
    for (const char* sub : {"beats", "inspect", "segment"}) {
        const auto r = run_cli({sub, "/no/such/input.file"});
        EXPECT_EQ(r.exit_code, 1) << sub;
        EXPECT_NE(r.err.find("/no/such/input.file"), std::string::npos) << sub << ": " << r.err;
        EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "expected exactly one line: " << r.err;
        EXPECT_TRUE(r.out.empty()) << sub;
    }
}
