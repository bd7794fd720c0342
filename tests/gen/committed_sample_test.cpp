// SPDX-License-Identifier: GPL-3.0-or-later
// data/sample is exactly what the generator makes now: it cannot silently go stale.
#include <gtest/gtest.h>
#include <sndfile.h>

#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "bvh_fk.h"
#include "gen/gen_cli.h"
#include "support/test_support.h"

namespace fs = std::filesystem;
using choreoseg::test::read_file;

namespace {
std::vector<short> read_pcm(const fs::path& p, SF_INFO& info) {
    info = {};
    SNDFILE* f = sf_open(p.c_str(), SFM_READ, &info);
    if (!f) return {};
    std::vector<short> v(static_cast<std::size_t>(info.frames * info.channels));
    sf_readf_short(f, v.data(), info.frames);
    sf_close(f);
    return v;
}

int run(const std::vector<std::string>& args) {
    std::vector<const char*> argv{"choreoseg-gen"};
    for (const auto& a : args) argv.push_back(a.c_str());
    return choreoseg::gen::gen_main(static_cast<int>(argv.size()), argv.data());
}

const fs::path kCommitted = choreoseg::test::source_dir() / "data" / "sample";
}  // namespace

TEST(CommittedSample, MatchesWhatTheGeneratorMakesNow) {
    ASSERT_TRUE(fs::exists(kCommitted / "truth.json")) << kCommitted;
    choreoseg::test::TempDir dir;
    // The command data/sample/README.md gives.
    ASSERT_EQ(run({"sample", "--out", dir.path().string()}), 0);

    EXPECT_EQ(nlohmann::json::parse(read_file(kCommitted / "truth.json")),
              nlohmann::json::parse(read_file(dir / "truth.json")));
    EXPECT_EQ(read_file(kCommitted / "song.beats"), read_file(dir / "song.beats"));

    // BVH: same hierarchy, values equal to the file's last printed digit.
    const std::string a = read_file(kCommitted / "dance.bvh"), b = read_file(dir / "dance.bvh");
    if (a != b) {
        const auto ta = choreoseg::gen::test::parse_bvh(a), tb = choreoseg::gen::test::parse_bvh(b);
        ASSERT_EQ(ta.frames.size(), tb.frames.size());
        ASSERT_EQ(a.substr(0, a.find("MOTION")), b.substr(0, b.find("MOTION")));
        for (std::size_t f = 0; f < ta.frames.size(); ++f)
            for (std::size_t c = 0; c < ta.frames[f].size(); ++c)
                ASSERT_NEAR(ta.frames[f][c], tb.frames[f][c], 2e-4)
                    << "frame " << f << " channel " << c;
    }

    SF_INFO ia, ib;
    const auto wa = read_pcm(kCommitted / "song.wav", ia), wb = read_pcm(dir / "song.wav", ib);
    ASSERT_FALSE(wa.empty());
    ASSERT_EQ(wa.size(), wb.size());
    EXPECT_EQ(ia.samplerate, ib.samplerate);
    EXPECT_EQ(ia.channels, ib.channels);
    for (std::size_t i = 0; i < wa.size(); ++i)
        ASSERT_LE(std::abs(wa[i] - wb[i]), 1) << "sample " << i;
}

TEST(CommittedSample, IsSmallAndSaysHowItWasMade) {
    EXPECT_LT(fs::file_size(kCommitted / "dance.bvh"), 2u << 20);
    EXPECT_LT(fs::file_size(kCommitted / "song.wav"), 2u << 20);
    const auto truth = nlohmann::json::parse(read_file(kCommitted / "truth.json"));
    const std::string cmd = truth["generator"]["command"];
    EXPECT_NE(read_file(kCommitted / "README.md").find("choreoseg-gen sample --out data/sample"),
              std::string::npos);
    EXPECT_NE(cmd.find("--bpm 120 --fps 60 --seed 1"), std::string::npos) << cmd;
    const double dur = truth["audio"]["duration_s"];
    EXPECT_GE(dur, 30.0);
    EXPECT_LE(dur, 40.0);
}

TEST(GenCli, UsageErrorsExitTwoAndWriteNothing) {
    choreoseg::test::TempDir dir;
    EXPECT_EQ(run({"sample", "--out", (dir / "s").string(), "--bogus"}), 2);
    EXPECT_EQ(run({"sample", "--out", (dir / "s").string(), "--fps", "10"}), 2);
    EXPECT_EQ(run({"sample", "--out", (dir / "s").string(), "--offset", "5"}),
              2);  // after the first beat
    EXPECT_EQ(run({}), 2);
    EXPECT_FALSE(fs::exists(dir / "s" / "truth.json"));
}

TEST(GenCli, UnwritableOutputExitsOne) {
    EXPECT_EQ(run({"music", "--out", "/proc/no/such/dir", "--duration", "3"}), 1);
}

TEST(GenCli, MusicWritesOnePieceWithATempoStep) {
    choreoseg::test::TempDir dir;
    ASSERT_EQ(
        run({"music", "--out", dir.path().string(), "--name", "step", "--bpm", "120", "--step-to",
             "90", "--step-at", "5", "--duration", "10", "--sample-rate", "16000"}),
        0);
    const auto j = nlohmann::json::parse(read_file(dir / "step.json"));
    EXPECT_EQ(j["tempo_curve"]["kind"], "step");
    const auto beats = j["beats"].get<std::vector<double>>();
    EXPECT_NEAR(beats[1] - beats[0], 0.5, 1e-6);
    EXPECT_NEAR(beats.back() - beats[beats.size() - 2], 60.0 / 90.0, 1e-6);
    EXPECT_EQ(j["audio"]["sample_rate"], 16000);
    EXPECT_TRUE(fs::exists(dir / "step.wav"));
    EXPECT_TRUE(fs::exists(dir / "step.beats"));
}

TEST(GenCli, SampleSetVariesAndEachSampleCanBeRemadeFromItsCommand) {
    choreoseg::test::TempDir dir;
    ASSERT_EQ(run({"sample-set", "--out", dir.path().string(), "--count", "3", "--eight-counts",
                   "2", "--seed", "5"}),
              0);
    const auto index = nlohmann::json::parse(read_file(dir / "index.json"));
    ASSERT_EQ(index["samples"].size(), 3u);
    std::set<double> bpms;
    for (const auto& s : index["samples"]) bpms.insert(s["bpm"].get<double>());
    EXPECT_EQ(bpms.size(), 3u);
    // The recorded command (minus the program name) remakes the first sample exactly.
    std::istringstream words(index["samples"][0]["command"].get<std::string>());
    std::vector<std::string> args;
    std::string w;
    words >> w;  // choreoseg-gen
    while (words >> w) args.push_back(w);
    args.push_back("--out");
    args.push_back((dir / "again").string());
    ASSERT_EQ(run(args), 0);
    const std::string first = index["samples"][0]["dir"];
    EXPECT_EQ(nlohmann::json::parse(read_file(dir / first / "truth.json")),
              nlohmann::json::parse(read_file(dir / "again" / "truth.json")));
    EXPECT_EQ(read_file(dir / first / "dance.bvh"), read_file(dir / "again" / "dance.bvh"));
}
