// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg beats` end to end: the JSON contract, the text formats, --check-bpm and exit 3.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <algorithm>
#include <cstdio>
#include <sstream>

#include "choreoseg/audio/bpm_check.h"
#include "audio/test_signals.h"
#include "support/test_support.h"

using namespace choreoseg::test;

namespace {
// A 16 s, 120 BPM kick track at 44.1 kHz stereo, written once per test binary.
const std::string& song() {
    static TempDir dir;
    static const std::string path = [] {
        DrumSpec s;
        s.beats = steady_beats(120, 0.5, 15.5);
        s.duration_s = 16;
        const auto p = (dir / "song120.wav").string();
        write_sound(p, render_drums(s), 44100, SF_FORMAT_WAV | SF_FORMAT_PCM_16, 2);
        return p;
    }();
    return path;
}

bool subset(const nlohmann::json& small, const nlohmann::json& big) {
    for (const auto& t : small) {
        bool found = false;
        for (const auto& u : big)
            found = found || std::abs(t.get<double>() - u.get<double>()) < 1e-9;
        if (!found) return false;
    }
    return true;
}
}  // namespace

TEST(BeatsCli, JsonFollowsTheContract) {
    const auto r = run_cli({"beats", song()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["audio"]["path"], song());
    EXPECT_EQ(j["audio"]["sample_rate"], 44100);
    EXPECT_EQ(j["audio"]["channels"], 2);
    EXPECT_NEAR(j["audio"]["duration_s"].get<double>(), 16.0, 1e-3);
    EXPECT_NEAR(j["tempo"]["bpm"].get<double>(), 120.0, 2.4);
    EXPECT_GE(j["tempo"]["confidence"].get<double>(), 0.0);
    EXPECT_LE(j["tempo"]["confidence"].get<double>(), 1.0);
    EXPECT_EQ(j["meter"], 4);
    EXPECT_EQ(j["tracker"], "choreoseg");
    EXPECT_GE(j["beats"].size(), 29u);
    EXPECT_LE(j["beats"].size(), 32u);
    EXPECT_TRUE(subset(j["downbeats"], j["beats"]));
    EXPECT_TRUE(subset(j["eight_counts"], j["downbeats"]));
    EXPECT_FALSE(j.contains("check_bpm"));
}

TEST(BeatsCli, BeatsAndLabelsFormats) {
    const auto b = run_cli({"beats", song(), "--format", "beats"});
    ASSERT_EQ(b.exit_code, 0) << b.err;
    std::istringstream in(b.out);
    std::string line;
    int lines = 0, downbeats = 0;
    while (std::getline(in, line)) {
        ++lines;
        const auto tab = line.find('\t');
        ASSERT_NE(tab, std::string::npos) << line;
        const int pos = std::stoi(line.substr(tab + 1));
        EXPECT_GE(pos, 1);
        EXPECT_LE(pos, 4);
        downbeats += pos == 1;
    }
    EXPECT_GE(lines, 29);
    EXPECT_NEAR(downbeats, lines / 4, 1);

    const auto l = run_cli({"beats", song(), "--format", "labels"});
    ASSERT_EQ(l.exit_code, 0) << l.err;
    std::istringstream li(l.out);
    std::vector<int> counts;
    while (std::getline(li, line)) {
        std::istringstream f(line);
        double start = 0, end = 0;
        int count = 0;
        f >> start >> end >> count;
        EXPECT_DOUBLE_EQ(start, end) << "point labels";
        counts.push_back(count);
    }
    ASSERT_GE(counts.size(), 16u);
    for (std::size_t i = 1; i < counts.size(); ++i)
        EXPECT_EQ(counts[i], counts[i - 1] % 8 + 1) << i;
}

TEST(BeatsCli, OutputFileIsWrittenAndStdoutStaysEmpty) {
    TempDir dir;
    const auto out = (dir / "grid.json").string();
    const auto r = run_cli({"beats", song(), "-o", out});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.out.empty());
    const auto j = nlohmann::json::parse(read_file(out));
    EXPECT_FALSE(j["beats"].empty());
}

TEST(BeatsCli, CheckBpmAgreesOrExitsThreeWithTheRelation) {
    struct Case {
        const char* manual;
        const char* relation;
        int exit;
    };
    for (const Case c :
         {Case{"120", "same", 0}, Case{"60", "double", 3}, Case{"240", "half", 3},
          Case{"80", "three_halves", 3}, Case{"180", "two_thirds", 3}, Case{"100", "other", 3}}) {
        const auto r = run_cli({"beats", song(), "--check-bpm", c.manual});
        ASSERT_EQ(r.exit_code, c.exit) << c.manual << ": " << r.err;
        const auto j = nlohmann::json::parse(r.out);
        EXPECT_EQ(j["check_bpm"]["relation"], c.relation) << c.manual;
        EXPECT_EQ(j["check_bpm"]["agrees"], c.exit == 0);
        EXPECT_DOUBLE_EQ(j["check_bpm"]["manual_bpm"].get<double>(), std::stod(c.manual));
        EXPECT_NEAR(j["check_bpm"]["ratio"].get<double>(),
                    j["tempo"]["bpm"].get<double>() / std::stod(c.manual), 1e-3);
        if (c.exit == 3) {
            EXPECT_NE(r.err.find(song()), std::string::npos) << r.err;
        }
    }
    // 123 is 2.5% off: disagrees at the default 2%, agrees at 3%.
    EXPECT_EQ(run_cli({"beats", song(), "--check-bpm", "123"}).exit_code, 3);
    EXPECT_EQ(run_cli({"beats", song(), "--check-bpm", "123", "--bpm-tolerance", "3"}).exit_code,
              0);
}

TEST(BeatsCli, AubioTrackerUsesTheSameContract) {
    const auto r = run_cli({"beats", song(), "--tracker", "aubio"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["tracker"], "aubio");
    EXPECT_GE(j["beats"].size(), 20u);
    EXPECT_TRUE(subset(j["downbeats"], j["beats"]));
    EXPECT_TRUE(subset(j["eight_counts"], j["downbeats"]));
}

TEST(BeatsCli, OverridesAndTheirValidation) {
    const auto r =
        run_cli({"beats", song(), "--meter", "3", "--bpm", "120", "--first-downbeat", "1.0"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["meter"], 3);
    bool has = false;
    for (const auto& t : j["eight_counts"]) has = has || std::abs(t.get<double>() - 1.0) < 0.03;
    EXPECT_TRUE(has) << j["eight_counts"];
    EXPECT_EQ(run_cli({"beats", song(), "--min-bpm", "150", "--max-bpm", "100"}).exit_code, 2);
    EXPECT_EQ(run_cli({"beats", song(), "--meter", "0"}).exit_code, 2);
    EXPECT_EQ(run_cli({"beats", song(), "--format", "xml"}).exit_code, 2);
    EXPECT_EQ(run_cli({"beats", song(), "--tracker", "madmom"}).exit_code, 2);
}

TEST(BeatsCli, GtzanClipsGetTheirAnnotatedTempo) {
    CHOREOSEG_REQUIRE_SHARED_DATA(dir, "gtzan_beats/audio16k");
    int right = 0, total = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        if (e.path().extension() != ".wav") continue;
        auto bpm_path = e.path();
        bpm_path.replace_extension(".bpm");
        const double truth = std::stod(read_file(bpm_path));
        const auto r = run_cli({"beats", e.path().string()});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const auto j = nlohmann::json::parse(r.out);
        ++total;
        right +=
            !j["tempo"].is_null() && std::abs(j["tempo"]["bpm"].get<double>() / truth - 1) <= 0.04;
    }
    ASSERT_EQ(total, 11);
    EXPECT_GE(right, 10) << "tempo Acc1 on the shared GTZAN clips";
}

TEST(BeatsCli, CheckBpmComparesWithTheFreelyHeardTempoEvenWithBpm) {
    // --bpm 60 holds the tracker at half the music's tempo; the check still hears 120.
    const auto r = run_cli({"beats", song(), "--bpm", "60", "--check-bpm", "60"});
    EXPECT_EQ(r.exit_code, 3) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["check_bpm"]["relation"], "double");
    EXPECT_NEAR(j["tempo"]["bpm"].get<double>(), 60, 2.4);
}

TEST(BeatsCli, GtzanClipsGetTheirAnnotatedBeats) {
    CHOREOSEG_REQUIRE_SHARED_DATA(dir, "gtzan_beats/audio16k");
    double sum = 0;
    int total = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        if (e.path().extension() != ".beats") continue;
        std::vector<double> truth;
        std::istringstream in(read_file(e.path()));
        std::string line;
        while (std::getline(in, line))
            if (!line.empty()) truth.push_back(std::stod(line));
        auto wav = e.path();
        wav.replace_extension(".wav");
        const auto r = run_cli({"beats", wav.string()});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        std::vector<double> est;
        const auto j = nlohmann::json::parse(r.out);
        for (const auto& t : j["beats"]) est.push_back(t.get<double>());
        sum += hit_rate(truth, est, 0.07);
        ++total;
    }
    ASSERT_EQ(total, 11);
    EXPECT_GE(sum / total, 0.9) << "share of annotated beats found within 70 ms";
}

TEST(BeatsCli, CheckBpmSaysTheRelationInRoundedWords) {
    const auto r = run_cli({"beats", song(), "--check-bpm", "60"});
    ASSERT_EQ(r.exit_code, 3) << r.err;
    const auto heard = nlohmann::json::parse(r.out)["tempo"]["bpm"].get<double>();
    char want[64];
    std::snprintf(want, sizeof want, "given 60 BPM is half the heard %.2f", heard);
    std::string expected = want;
    while (expected.back() == '0') expected.pop_back();  // 120.10 reads 120.1
    if (expected.back() == '.') expected.pop_back();
    EXPECT_NE(r.err.find(expected + " BPM"), std::string::npos) << r.err;
    const auto other = run_cli({"beats", song(), "--check-bpm", "100"});
    EXPECT_NE(other.err.find("given 100 BPM does not match the heard"), std::string::npos)
        << other.err;
}

TEST(BeatsCli, GivenBpmIsObeyedAndEchoedWithTheTunables) {
    // 126 against a 120 BPM song: 5% off, so the beats follow the given value, not the music.
    for (const char* bpm : {"120", "126"}) {
        const auto r = run_cli({"beats", song(), "--bpm", bpm});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const auto j = nlohmann::json::parse(r.out);
        const auto& b = j["beats"];
        ASSERT_GE(b.size(), 20u) << bpm;
        std::vector<double> d;
        for (std::size_t i = 1; i < b.size(); ++i)
            d.push_back(b[i].get<double>() - b[i - 1].get<double>());
        std::sort(d.begin(), d.end());
        EXPECT_NEAR(60.0 / d[d.size() / 2], std::stod(bpm), std::stod(bpm) * 0.02) << bpm;
        EXPECT_DOUBLE_EQ(j["parameters"]["bpm"].get<double>(), std::stod(bpm));
    }
    const auto r = run_cli({"beats", song(), "--tempo-prior-center-bpm", "100",
                            "--min-flux-peakiness", "1.3", "--novelty-smooth-s", "0.01"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto p = nlohmann::json::parse(r.out)["parameters"];
    EXPECT_DOUBLE_EQ(p["tempo_prior_center_bpm"].get<double>(), 100);
    EXPECT_DOUBLE_EQ(p["min_flux_peakiness"].get<double>(), 1.3);
    EXPECT_DOUBLE_EQ(p["novelty_smooth_s"].get<double>(), 0.01);
    EXPECT_EQ(run_cli({"beats", song(), "--tempo-prior-width-octaves", "0"}).exit_code, 2);
}

// The learned activations' weights are tracker tunables: every subcommand that hears a song
// takes them, `beats` echoes them, weight 0 is the onset tracker itself, a weight out of range
// is a usage error and a missing weights file an input error naming it.
TEST(BeatsCli, NetWeightsAreTrackerTunables) {
    const auto plain = run_cli({"beats", song()});
    ASSERT_EQ(plain.exit_code, 0) << plain.err;
    const auto zero = run_cli({"beats", song(), "--beat-net-weight", "0", "--downbeat-net-weight", "0"});
    ASSERT_EQ(zero.exit_code, 0) << zero.err;
    EXPECT_EQ(zero.out, plain.out);
    const auto mixed = run_cli({"beats", song(), "--beat-net-weight", "0.5", "--downbeat-net-weight", "1"});
    ASSERT_EQ(mixed.exit_code, 0) << mixed.err;
    const auto p = nlohmann::json::parse(mixed.out)["parameters"];
    EXPECT_DOUBLE_EQ(p["beat_net_weight"].get<double>(), 0.5);
    EXPECT_DOUBLE_EQ(p["downbeat_net_weight"].get<double>(), 1.0);
    EXPECT_DOUBLE_EQ(nlohmann::json::parse(plain.out)["parameters"]["beat_net_weight"].get<double>(), 0.0);
    EXPECT_EQ(run_cli({"beats", song(), "--beat-net-weight", "1.5"}).exit_code, 2);
    EXPECT_EQ(run_cli({"beats", song(), "--downbeat-net-weight", "-1"}).exit_code, 2);
    const auto missing =
        run_cli({"beats", song(), "--beat-net-weight", "0.5", "--beat-model", "/nonexistent/dir/fold9.bin"});
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_NE(missing.err.find("fold9.bin"), std::string::npos) << missing.err;
    EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1) << missing.err;
    EXPECT_TRUE(missing.out.empty());
    for (const char* cmd : {"segment", "report", "plot", "batch"}) {
        const auto h = run_cli({cmd, "--help"});
        EXPECT_NE(h.out.find("--beat-net-weight"), std::string::npos) << cmd;
        EXPECT_NE(h.out.find("--downbeat-net-weight"), std::string::npos) << cmd;
    }
}

// The learned bar-phase choice: its weights file is named when it cannot be read, and a file
// without the learned choice asked for is a usage error, not silently ignored.
TEST(BeatsCli, BarPhaseOptionsAndTheirErrors) {
    const auto learned = run_cli({"beats", song(), "--bar-phase", "learned"});
    ASSERT_EQ(learned.exit_code, 0) << learned.err;
    EXPECT_EQ(nlohmann::json::parse(learned.out)["meter"], 4);
    EXPECT_EQ(run_cli({"beats", song(), "--bar-phase", "guess"}).exit_code, 2);
    EXPECT_EQ(run_cli({"beats", song(), "--bar-model", "/nonexistent/bar7.txt"}).exit_code, 2);
    const auto missing = run_cli({"beats", song(), "--bar-phase", "learned", "--bar-model", "/nonexistent/bar7.txt"});
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_NE(missing.err.find("/nonexistent/bar7.txt"), std::string::npos) << missing.err;
    EXPECT_TRUE(missing.out.empty());
}

TEST(BeatsCli, CheckBpmAgreesWithEveryProbableLevelAndOnlyThose) {
    // The JSON lists the tempo levels the model weighed; a given BPM at a level of at least
    // kMinLevelProbability agrees (the music supports that count), one at a less probable
    // level is judged against the heard tempo alone.
    const auto r = run_cli({"beats", song()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto tempo = nlohmann::json::parse(r.out)["tempo"];
    ASSERT_TRUE(tempo.contains("levels")) << tempo.dump();
    ASSERT_GE(tempo["levels"].size(), 3u);
    EXPECT_NEAR(tempo["levels"][0]["bpm"].get<double>(), 120, 2.4) << "most probable first";
    for (const auto& l : tempo["levels"]) {
        const double bpm = l["bpm"].get<double>();
        if (std::abs(bpm / tempo["bpm"].get<double>() - 1) <= 0.02) continue;  // the heard one
        const auto c = run_cli({"beats", song(), "--check-bpm", std::to_string(bpm)});
        const bool probable = l["probability"].get<double>() >= choreoseg::audio::kMinLevelProbability;
        EXPECT_EQ(c.exit_code, probable ? 0 : 3) << bpm << " p " << l["probability"];
    }
}
