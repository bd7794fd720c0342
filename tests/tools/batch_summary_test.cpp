// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include "choreoseg/batch_csv.h"
#include "choreoseg/batch_summary.h"
#include "choreoseg/cli_common.h"
#include "choreoseg/json_rounding.h"

using namespace choreoseg::cli::batch;
using choreoseg::cli::InputError;

namespace {
SummaryRow row(std::size_t index, const std::string& id, ItemStatus status) {
    SummaryRow r;
    r.index = index;
    r.id = id;
    r.result.status = status;
    return r;
}

Summary sample() {
    Summary s;
    s.kind = "segments";
    s.input_items = 4;
    SummaryRow a = row(0, "a", ItemStatus::Ok);
    a.result_file = "a.segments.json";
    a.result.tempo_bpm = 120.5;
    a.result.segments = 12;
    a.result.precision = 1.0;
    a.result.recall = 0.5;
    a.result.f1 = 2.0 / 3.0;
    a.result.seconds = 0.25;
    SummaryRow b = row(1, "b", ItemStatus::Failed);
    b.result.error = "b.wav: bad header, \"RIFF\" missing";
    b.result.seconds = 0.01;
    SummaryRow c = row(2, "c", ItemStatus::BpmMismatch);
    c.result_file = "c.segments.json";
    c.result.tempo_bpm = 180.0;
    c.result.manual_bpm = 120.0;
    c.result.bpm_relation = "three_halves";
    c.result.precision = 0.0;
    c.result.recall = 0.0;
    c.result.f1 = 0.0;
    SummaryRow d = row(3, "d", ItemStatus::Ok);
    d.result.warnings = {"d.wav: the audio ends early", "d.bvh: 3 frames repeat"};
    d.note = "rerun: parameters changed";
    d.result.manual_bpm = 90.0;
    d.result.bpm_relation = "same";
    s.rows = {a, b, c, d};
    return s;
}
}  // namespace

TEST(BatchSummary, AggregatesCountStatusesAndAverageScoresOverScoredItems) {
    const Aggregate a = aggregate(sample().rows);
    EXPECT_EQ(a.items, 4u);
    EXPECT_EQ(a.ok, 2u);
    EXPECT_EQ(a.failed, 1u);
    EXPECT_EQ(a.skipped, 0u);
    EXPECT_EQ(a.bpm_mismatch, 1u);
    EXPECT_EQ(a.with_truth, 2u);
    EXPECT_DOUBLE_EQ(*a.mean_precision, 0.5);
    EXPECT_DOUBLE_EQ(*a.mean_recall, 0.25);
    EXPECT_DOUBLE_EQ(*a.mean_f1, 1.0 / 3.0);
    EXPECT_EQ(a.bpm_checked, 2u);
    EXPECT_EQ(a.bpm_agreed, 1u);
    EXPECT_DOUBLE_EQ(a.item_seconds, 0.26);
    EXPECT_FALSE(aggregate({}).mean_f1.has_value()) << "no truth, no mean";
}

TEST(BatchSummary, ExitCodeFollowsTheWorstStatus) {
    Summary s;
    s.rows = {row(0, "a", ItemStatus::Ok)};
    EXPECT_EQ(exit_code(s), 0);
    s.rows.push_back(row(1, "b", ItemStatus::BpmMismatch));
    EXPECT_EQ(exit_code(s), 3);
    s.rows.push_back(row(2, "c", ItemStatus::Failed));
    EXPECT_EQ(exit_code(s), 1);
    Summary skipped;
    skipped.rows = {row(0, "a", ItemStatus::Ok), row(1, "b", ItemStatus::Skipped)};
    EXPECT_EQ(exit_code(skipped), 1) << "an incomplete batch is not a success";
    skipped.stopped = StopReason::Interrupted;
    skipped.stop_signal = 15;
    EXPECT_EQ(exit_code(skipped), 143);
    Summary empty;
    EXPECT_EQ(exit_code(empty), 0);
}

TEST(BatchSummary, CsvStartsWithIdStatusAndQuotesErrors) {
    const std::string csv = summary_to_csv(sample());
    const auto recs = parse_csv(csv, "summary.csv");
    ASSERT_EQ(recs.size(), 5u);
    EXPECT_EQ(recs[0].fields, (std::vector<std::string>{"id", "status", "error", "tempo_bpm", "manual_bpm",
                                                        "bpm_relation", "segments", "precision", "recall", "f1",
                                                        "seconds", "warnings", "note"}));
    EXPECT_EQ(recs[1].fields, (std::vector<std::string>{"a", "ok", "", "120.50", "", "", "12", "1.0000", "0.5000",
                                                        "0.6667", "0.250", "", ""}));
    EXPECT_EQ(recs[2].fields[1], "failed");
    EXPECT_EQ(recs[2].fields[2], "b.wav: bad header, \"RIFF\" missing");
    EXPECT_EQ(recs[3].fields[1], "bpm_mismatch");
    EXPECT_EQ(recs[3].fields[5], "three_halves");
    EXPECT_EQ(recs[4].fields[10], "") << "an untimed item has no seconds";
    EXPECT_EQ(recs[4].fields[11], "d.wav: the audio ends early | d.bvh: 3 frames repeat");
    EXPECT_EQ(recs[4].fields[12], "rerun: parameters changed");
}

TEST(BatchSummary, JsonRoundTripsEveryRowField) {
    const Summary s = sample();
    const auto j = summary_to_json(s);
    EXPECT_EQ(j["aggregate"]["failed"], 1);
    EXPECT_EQ(j["run"]["exit_code"], 1);
    EXPECT_TRUE(j["items"][1]["result"].is_null());
    EXPECT_TRUE(j["items"][0]["manual_bpm"].is_null());
    const Summary back = summary_from_json(nlohmann::json::parse(j.dump()), "s.json");
    EXPECT_EQ(back.kind, "segments");
    EXPECT_EQ(back.input_items, 4u);
    ASSERT_EQ(back.rows.size(), s.rows.size());
    for (std::size_t i = 0; i < s.rows.size(); ++i)
        EXPECT_EQ(row_to_json(back.rows[i]), choreoseg::cli::rounded_for_output(row_to_json(s.rows[i]))) << i;
}

TEST(BatchSummary, StreamedTextIsTheSameJson) {
    Summary s = sample();
    s.stopped = StopReason::Interrupted;
    s.stop_signal = 2;
    EXPECT_EQ(nlohmann::json::parse(summary_json_text(s)), summary_to_json(s));
    Summary empty;
    empty.kind = "beats";
    EXPECT_EQ(nlohmann::json::parse(summary_json_text(empty)), summary_to_json(empty));
}

TEST(BatchSummary, ForeignJsonIsAnInputErrorNamingTheFile) {
    try {
        summary_from_json(nlohmann::json{{"audio", 1}}, "x/summary.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("x/summary.json: not a batch summary", 0), 0u) << e.what();
    }
    auto j = summary_to_json(sample());
    j["items"][0]["status"] = "great";
    EXPECT_THROW(summary_from_json(j, "s.json"), InputError);
}

TEST(BatchSummary, HumanLineCountsStatuses) {
    EXPECT_EQ(summary_line(sample()), "4 items: 2 ok, 1 failed, 0 skipped, 1 bpm_mismatch; mean F1 0.333 over 2");
}
