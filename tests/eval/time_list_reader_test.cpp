// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/eval/time_list_reader.h"

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace fu = choreoseg::fusion;
using Times = std::vector<double>;

namespace {

fu::TimeList parse(const std::string& text, const fu::TimeListOptions& options = {}) {
    return fu::parse_time_list(text, "t.txt", options);
}

// The message of the TimeListError that parsing `text` throws ("" when it does not throw).
std::string error_of(const std::string& text, const fu::TimeListOptions& options = {}) {
    try {
        parse(text, options);
    } catch (const fu::TimeListError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(TimeListReader, OneTimePerLineWithCommentsBlanksAndCrlf) {
    const auto l = parse("# beats of a test\r\n0.5\r\n\r\n  1.0  # on the bar\n1.5\n");
    EXPECT_EQ(l.format, fu::TimeListFormat::Lines);
    EXPECT_EQ(l.times, (Times{0.5, 1.0, 1.5}));
    EXPECT_FALSE(l.downbeats.has_value());
    EXPECT_FALSE(l.bpm.has_value());
}

TEST(TimeListReader, PositionsMarkDownbeats) {
    // GTZAN uses a tab, Ballroom a space.
    const auto l = parse("0.126\t2\n0.626\t3\n1.125\t4\n1.618\t1\n2.112 2\n");
    EXPECT_EQ(l.format, fu::TimeListFormat::Positions);
    EXPECT_EQ(l.times, (Times{0.126, 0.626, 1.125, 1.618, 2.112}));
    ASSERT_TRUE(l.downbeats.has_value());
    EXPECT_EQ(*l.downbeats, (Times{1.618}));
    EXPECT_EQ(*parse("1 1.0\n2 2\n").downbeats, (Times{1.0}));  // "1.0" is position 1
}

TEST(TimeListReader, AudacityLabelsUseTheStart) {
    const auto l = parse("1.5\t1.5\tintro\n4.25\t6.0\tverse one\n");
    EXPECT_EQ(l.format, fu::TimeListFormat::Labels);
    EXPECT_EQ(l.times, (Times{1.5, 4.25}));
}

TEST(TimeListReader, CsvWithTimeAndPositionColumns) {
    const auto l = parse("index,time_s,position\n0,0.5,1\n1,1.0,2\n2,\"1.5\",1\n");
    EXPECT_EQ(l.format, fu::TimeListFormat::Csv);
    EXPECT_EQ(l.times, (Times{0.5, 1.0, 1.5}));
    ASSERT_TRUE(l.downbeats.has_value());
    EXPECT_EQ(*l.downbeats, (Times{0.5, 1.5}));
    EXPECT_FALSE(parse("time_s,label\n2.0,x\n").downbeats.has_value());
}

TEST(TimeListReader, BeatsJsonWithDownbeatsAndTempo) {
    const auto l = parse(R"({"tempo": {"bpm": 120.5, "confidence": 0.8}, "meter": 4,
                             "beats": [0.5, 1.0, 1.5, 2.0, 2.5], "downbeats": [0.5, 2.5]})");
    EXPECT_EQ(l.format, fu::TimeListFormat::Json);
    EXPECT_EQ(l.times, (Times{0.5, 1.0, 1.5, 2.0, 2.5}));
    EXPECT_EQ(*l.downbeats, (Times{0.5, 2.5}));
    ASSERT_TRUE(l.bpm.has_value());
    EXPECT_DOUBLE_EQ(*l.bpm, 120.5);
    // A beatless file: null tempo, no beats.
    const auto silent = parse(R"({"tempo": null, "beats": [], "downbeats": []})");
    EXPECT_TRUE(silent.times.empty());
    EXPECT_FALSE(silent.bpm.has_value());
}

TEST(TimeListReader, JsonArraysOfNumbersOrObjectsAndAnotherKey) {
    EXPECT_EQ(parse("[1, 2.5, 3e0]").times, (Times{1.0, 2.5, 3.0}));
    fu::TimeListOptions boundaries;
    boundaries.json_key = "boundaries";
    const auto l = parse(R"({"boundaries": [{"time_s": 1.25, "frame": 150}, {"time_s": 2.5}]})", boundaries);
    EXPECT_EQ(l.times, (Times{1.25, 2.5}));
}

// A segment JSON holds both clocks; which one is read is the caller's choice.
TEST(TimeListReader, ObjectsMayHoldTheirTimeUnderAnotherField) {
    fu::TimeListOptions audio;
    audio.json_key = "boundaries";
    audio.json_time_field = "audio_time_s";
    audio.min_time_s = -10.0;
    const std::string seg = R"({"boundaries": [{"time_s": 0.5, "audio_time_s": -0.25}, {"time_s": 2, "audio_time_s": 1.25}]})";
    EXPECT_EQ(parse(seg, audio).times, (Times{-0.25, 1.25}));
    EXPECT_EQ(error_of(R"({"boundaries": [{"time_s": 1}]})", audio), "t.txt: boundaries[0]: object has no \"audio_time_s\"");
    audio.min_time_s = 0.0;
    EXPECT_EQ(error_of(seg, audio), "t.txt: boundaries[0]: negative time -0.25");
}

TEST(TimeListReader, SortedOnRequestWithRepeatsDropped) {
    fu::TimeListOptions sorted;
    sorted.sort_times = true;
    EXPECT_EQ(parse("2\n1\n2\n0.5\n", sorted).times, (Times{0.5, 1, 2}));
    EXPECT_EQ(error_of("2\n-1\n", sorted), "t.txt:2: negative time -1");
}

// The Dance-with-Melody truth tables list segments: their starts and the last one's end.
TEST(TimeListReader, CsvOfSegmentsGivesTheStartsAndTheLastEnd) {
    const auto l = parse("# derived\nindex,start_time_s,end_time_s\n0,6.24,11.94\n1,11.94,13.84\n");
    EXPECT_EQ(l.times, (Times{6.24, 11.94, 13.84}));
    // time_s wins when both are there: it is the event list itself.
    EXPECT_EQ(parse("time_s,start_time_s,end_time_s\n1,0,5\n").times, (Times{1}));
    EXPECT_EQ(error_of("start_time_s,end_time_s\n1,x\n"), "t.txt:2: end_time_s 'x' is not a number");
}

TEST(TimeListReader, EmptyOrCommentOnlyFilesHoldNoTimes) {
    EXPECT_TRUE(parse("").times.empty());
    EXPECT_TRUE(parse("# nothing here\n\n").times.empty());
}

TEST(TimeListReader, ErrorsNameTheFileAndLine) {
    EXPECT_EQ(error_of("0.5\n1.0\nabc\n"), "t.txt:3: time 'abc' is not a number");
    EXPECT_EQ(error_of("0.5\nnan\n"), "t.txt:2: NaN is not a time");
    EXPECT_EQ(error_of("0.5\ninf\n"), "t.txt:2: infinite time");
    EXPECT_EQ(error_of("0.5\n-1\n"), "t.txt:2: negative time -1");
    EXPECT_EQ(error_of("# header\n0.5\n1.0\n1.0\n"),
              "t.txt:4: time 1 is not after the previous time 1 (times must increase)");
    EXPECT_EQ(error_of("2\n1\n"), "t.txt:2: time 1 is not after the previous time 2 (times must increase)");
    EXPECT_EQ(error_of("0.5\n1.0 1\n"), "t.txt:2: expected one time per line, as on line 1");
    EXPECT_EQ(error_of("0.5 1\n1.0\n"), "t.txt:2: expected 'time position', as on line 1");
    EXPECT_EQ(error_of("0.5 0\n"), "t.txt:1: position '0' is not a whole number from 1 (1 = downbeat)");
    EXPECT_EQ(error_of("0.5 1.5\n"), "t.txt:1: position '1.5' is not a whole number from 1 (1 = downbeat)");
    EXPECT_EQ(error_of("1e9\n"), "t.txt:1: time 1e+09 s is beyond the limit of 604800 s "
                                 "(milliseconds given as seconds?)");
    EXPECT_EQ(error_of("0.5\n1.0,2\n").substr(0, 8), "t.txt:2:");
}

TEST(TimeListReader, CsvErrors) {
    EXPECT_EQ(error_of("# made by hand\ntime,label\n1,a\n"), "t.txt:2: CSV header has no 'time_s' (or 'start_time_s') column");
    EXPECT_EQ(error_of("time_s,label\n1,a\n2\n"), "t.txt:3: 1 cells, the header has 2");
    EXPECT_EQ(error_of("time_s,label\n1,a\nx,b\n"), "t.txt:3: time_s 'x' is not a number");
}

TEST(TimeListReader, JsonErrors) {
    EXPECT_EQ(error_of("{\n\"beats\": [1,\n 2,\n oops]}"), "t.txt:4: invalid JSON: syntax error while "
                                                            "parsing value - invalid literal");
    EXPECT_EQ(error_of(R"({"beats": [1, "2"]})"), "t.txt: beats[1]: expected a number or an object with \"time_s\"");
    EXPECT_EQ(error_of(R"({"beats": [2, 1]})"),
              "t.txt: beats[1]: time 1 is not after the previous time 2 (times must increase)");
    EXPECT_EQ(error_of(R"({"onsets": [1]})"), "t.txt: JSON object has no \"beats\" array");
    EXPECT_EQ(error_of(R"({"beats": 3})"), "t.txt: beats: expected an array of times");
    EXPECT_EQ(error_of(R"({"beats": [], "tempo": {"bpm": -5}})"), "t.txt: tempo.bpm must be a positive number or null");
    EXPECT_EQ(error_of(R"([{"t": 1}])"), "t.txt: top-level array[0]: object has no \"time_s\"");
    // Found by fuzzing: nlohmann reports a number beyond double's range as out_of_range, not
    // as a parse error; it must still be our one-line error naming the file.
    EXPECT_EQ(error_of("[1e365"), "t.txt: invalid JSON: number overflow parsing '1e365'");
    EXPECT_EQ(error_of("[1" + std::string(500, '0') + "e999]").size(), std::string("t.txt: invalid JSON: ").size() + 123);
}

TEST(TimeListReader, ResourceLimitsAreRefusedBeforeTheWork) {
    EXPECT_EQ(error_of(std::string(100, '[') + std::string(100, ']')),
              "t.txt:1: JSON nested deeper than 32 levels");
    // Brackets inside strings do not count.
    EXPECT_EQ(parse(R"({"note": "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[", "beats": [1]})").times, (Times{1.0}));
    fu::TimeListOptions small;
    small.max_line_bytes = 16;
    EXPECT_EQ(error_of("1\n" + std::string(17, '2') + "\n", small), "t.txt:2: line longer than 16 bytes");
    EXPECT_EQ(error_of(std::string("1\n\0\n", 4)), "t.txt:2: binary data (NUL byte); expected a text file of times");
}

TEST(TimeListReader, FilesAreReadWithinASizeLimit) {
    const choreoseg::test::TempDir tmp;
    const auto path = (tmp / "beats.txt").string();
    choreoseg::test::write_file(path, "1\n2\n3\n");
    EXPECT_EQ(fu::read_time_list(path).times, (Times{1, 2, 3}));
    fu::TimeListOptions tiny;
    tiny.max_file_bytes = 4;
    try {
        fu::read_time_list(path, tiny);
        FAIL() << "expected a size error";
    } catch (const fu::TimeListError& e) {
        EXPECT_EQ(std::string(e.what()), path + ": larger than 4 bytes; not an annotation file");
    }
    EXPECT_THROW(fu::read_time_list((tmp / "missing.txt").string()), fu::TimeListError);
}

TEST(TimeListReader, BpmFiles) {
    EXPECT_DOUBLE_EQ(fu::parse_bpm_text("1.209399999999999977e+02\n", "x.bpm"), 120.94);
    EXPECT_DOUBLE_EQ(fu::parse_bpm_text("# tempo\n96\n", "x.bpm"), 96.0);
    EXPECT_THROW(fu::parse_bpm_text("", "x.bpm"), fu::TimeListError);
    EXPECT_THROW(fu::parse_bpm_text("0\n", "x.bpm"), fu::TimeListError);
    EXPECT_THROW(fu::parse_bpm_text("120\n121\n", "x.bpm"), fu::TimeListError);
}

TEST(TimeListReader, ReadsTheSharedAnnotations) {
    CHOREOSEG_REQUIRE_SHARED_DATA(gtzan, "gtzan_beats/audio16k");
    const auto l = fu::read_time_list((gtzan / "disco.00004.beats").string());
    EXPECT_EQ(l.times.size(), 61u);  // SOURCES.md's table
    ASSERT_TRUE(l.downbeats.has_value());
    EXPECT_NEAR(static_cast<double>(l.downbeats->size()), 61.0 / 4.0, 1.0);
    EXPECT_NEAR(fu::read_bpm_file((gtzan / "disco.00004.bpm").string()), 120.94, 1e-9);
}

// Every seed and every input the fuzzer ever crashed on (tests/fuzz/) is either read or
// refused with a one-line error naming the file; nothing else escapes.
TEST(TimeListReader, FuzzSeedsAndRegressionsAreReadOrRefusedCleanly) {
    namespace fs = std::filesystem;
    std::size_t files = 0;
    for (const char* dir : {"tests/fuzz/corpus/time_list", "tests/fuzz/regressions/time_list"}) {
        const fs::path root = choreoseg::test::source_dir() / dir;
        ASSERT_TRUE(fs::is_directory(root)) << root;
        for (const auto& entry : fs::directory_iterator(root)) {
            SCOPED_TRACE(entry.path().string());
            ++files;
            const std::string name = entry.path().string();
            try {
                const auto l = fu::parse_time_list(choreoseg::test::read_file(entry.path()), name);
                for (std::size_t i = 1; i < l.times.size(); ++i) EXPECT_GT(l.times[i], l.times[i - 1]);
            } catch (const fu::TimeListError& e) {
                const std::string what = e.what();
                EXPECT_EQ(what.rfind(name, 0), 0u) << what;
                EXPECT_EQ(what.find('\n'), std::string::npos) << what;
            }
        }
    }
    EXPECT_GE(files, 10u);
}
