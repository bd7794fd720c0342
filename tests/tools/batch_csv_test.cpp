// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include "choreoseg/batch_csv.h"
#include "choreoseg/cli_common.h"

using choreoseg::cli::InputError;
using namespace choreoseg::cli::batch;

namespace {
std::string csv_error(const std::string& text) {
    try {
        parse_csv(text, "m.csv");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(BatchCsv, SplitsFieldsAndTrimsUnquotedSpaces) {
    const auto recs = parse_csv("id, mocap ,audio\na,b.bvh,c.wav\n", "m.csv");
    ASSERT_EQ(recs.size(), 2u);
    EXPECT_EQ(recs[0].fields, (std::vector<std::string>{"id", "mocap", "audio"}));
    EXPECT_EQ(recs[1].fields, (std::vector<std::string>{"a", "b.bvh", "c.wav"}));
    EXPECT_EQ(recs[1].line, 2u);
}

TEST(BatchCsv, QuotedFieldsKeepCommasQuotesSpacesAndLineBreaks) {
    const auto recs = parse_csv("a,b\n\"x, y\",\"say \"\"hi\"\"\"\n\" lead\",\"two\nlines\"\nlast,row\n", "m.csv");
    ASSERT_EQ(recs.size(), 4u);
    EXPECT_EQ(recs[1].fields, (std::vector<std::string>{"x, y", "say \"hi\""}));
    EXPECT_EQ(recs[2].fields, (std::vector<std::string>{" lead", "two\nlines"}));
    EXPECT_EQ(recs[2].line, 3u);
    EXPECT_EQ(recs[3].line, 5u) << "a line break inside quotes still counts as a line";
}

TEST(BatchCsv, AcceptsCrlfBomBlankLinesAndMissingFinalNewline) {
    const auto recs = parse_csv("\xEF\xBB\xBFid,audio\r\n\r\na,b.wav\r\n\nc,d.wav", "m.csv");
    ASSERT_EQ(recs.size(), 3u);
    EXPECT_EQ(recs[0].fields[0], "id");
    EXPECT_EQ(recs[1].fields, (std::vector<std::string>{"a", "b.wav"}));
    EXPECT_EQ(recs[1].line, 3u);
    EXPECT_EQ(recs[2].fields, (std::vector<std::string>{"c", "d.wav"}));
    EXPECT_EQ(recs[2].line, 5u);
}

TEST(BatchCsv, EmptyFieldsAreKept) {
    const auto recs = parse_csv("a,,c\n,,\n\"\"\n", "m.csv");
    ASSERT_EQ(recs.size(), 3u);
    EXPECT_EQ(recs[0].fields, (std::vector<std::string>{"a", "", "c"}));
    EXPECT_EQ(recs[1].fields.size(), 3u);
    EXPECT_EQ(recs[2].fields, (std::vector<std::string>{""})) << "a quoted empty field is not a blank line";
}

TEST(BatchCsv, UnterminatedQuoteNamesFileAndOpeningLine) {
    EXPECT_EQ(csv_error("a,b\nx,\"never\nclosed\n"), "m.csv:2: unterminated quoted field");
}

TEST(BatchCsv, TextAfterClosingQuoteIsAnError) {
    EXPECT_EQ(csv_error("a,b\n\"x\"y,z\n"), "m.csv:2: text after a closing quote");
}

TEST(BatchCsv, StrayQuoteInUnquotedFieldIsAnError) {
    const std::string e = csv_error("a,b\nx\"y,z\n");
    EXPECT_EQ(e.rfind("m.csv:2: stray quote", 0), 0u) << e;
}

TEST(BatchCsv, WriterQuotesOnlyWhatNeedsIt) {
    EXPECT_EQ(csv_field("plain"), "plain");
    EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
    EXPECT_EQ(csv_field("say \"x\""), "\"say \"\"x\"\"\"");
    EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
    EXPECT_EQ(csv_field(" edge"), "\" edge\"");
    EXPECT_EQ(csv_line({"a", "b,c", ""}), "a,\"b,c\",\n");
}

TEST(BatchCsv, WriterOutputParsesBackToTheSameFields) {
    const std::vector<std::string> fields{"x.wav: bad header, truncated", "\"quoted\"", " sp ", "line\nbreak", ""};
    const auto recs = parse_csv(csv_line(fields), "round.csv");
    ASSERT_EQ(recs.size(), 1u);
    EXPECT_EQ(recs[0].fields, fields);
}
