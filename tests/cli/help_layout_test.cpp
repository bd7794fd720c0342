// SPDX-License-Identifier: GPL-3.0-or-later
// `--help` of the long subcommands: options under headings, and worked examples.
#include <gtest/gtest.h>

#include "support/test_support.h"

using choreoseg::test::run_cli;

TEST(HelpLayout, LongSubcommandsGroupTheirOptionsAndShowExamples) {
    for (const char* sub : {"segment", "report", "plot", "batch"}) {
        const auto r = run_cli({sub, "--help"});
        ASSERT_EQ(r.exit_code, 0) << sub;
        for (const char* heading : {"Input:", "Grid:", "Method:", "Output:", "Advanced:", "Examples:"})
            EXPECT_NE(r.out.find(heading), std::string::npos) << sub << " lacks " << heading << "\n" << r.out;
        // The headings order the list: tunables come after what a first run needs.
        EXPECT_LT(r.out.find("Input:"), r.out.find("Advanced:")) << sub;
        EXPECT_LT(r.out.find("--method"), r.out.find("--min-segment-beats")) << sub;
        const auto examples = r.out.substr(r.out.find("Examples:"));
        std::size_t lines = 0;
        for (std::size_t p = examples.find(std::string("choreoseg ") + sub); p != std::string::npos;
             p = examples.find(std::string("choreoseg ") + sub, p + 1))
            ++lines;
        EXPECT_EQ(lines, 2u) << sub << ": " << examples;
    }
}
