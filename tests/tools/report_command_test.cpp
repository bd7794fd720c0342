// SPDX-License-Identifier: GPL-3.0-or-later
// `report` and `plot` run in-process on a small generated BVH with a hand-built beat grid:
// the page shows the boundaries `segment` gives for the same flags, and bad input fails cleanly.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "choreoseg/commands.h"
#include "choreoseg/report_builder.h"
#include "support/test_support.h"

namespace choreoseg::report {
namespace {
using test::TempDir;

// A CMU-named skeleton stepping on every beat at 120 BPM and swinging its arms, 12 s at 30 fps.
std::string stepping_bvh() {
    struct J { const char* name; int parent; double x, y, z; };
    const J joints[] = {
        {"Hips", -1, 0, 95, 0},        {"Spine", 0, 0, 15, 0},         {"Neck", 1, 0, 35, 0},
        {"Head", 2, 0, 12, 0},         {"LeftArm", 1, 18, 30, 0},      {"LeftForeArm", 4, 28, 0, 0},
        {"LeftHand", 5, 25, 0, 0},     {"RightArm", 1, -18, 30, 0},    {"RightForeArm", 7, -28, 0, 0},
        {"RightHand", 8, -25, 0, 0},   {"LeftUpLeg", 0, 10, -5, 0},    {"LeftLeg", 10, 0, -42, 0},
        {"LeftFoot", 11, 0, -42, 0},   {"LeftToeBase", 12, 0, -6, 12}, {"RightUpLeg", 0, -10, -5, 0},
        {"RightLeg", 14, 0, -42, 0},   {"RightFoot", 15, 0, -42, 0},   {"RightToeBase", 16, 0, -6, 12},
    };
    const int n = sizeof(joints) / sizeof(joints[0]);
    std::ostringstream s;
    s << "HIERARCHY\n";
    std::vector<int> depth(n, 0);
    std::function<void(int)> emit = [&](int j) {
        const std::string ind(2 * static_cast<std::size_t>(depth[j]), ' ');
        s << ind << (joints[j].parent < 0 ? "ROOT " : "JOINT ") << joints[j].name << "\n" << ind << "{\n";
        s << ind << "  OFFSET " << joints[j].x << " " << joints[j].y << " " << joints[j].z << "\n";
        s << ind << "  CHANNELS " << (joints[j].parent < 0 ? "6 Xposition Yposition Zposition " : "3 ")
          << "Zrotation Xrotation Yrotation\n";
        bool child = false;
        for (int k = 0; k < n; ++k)
            if (joints[k].parent == j) depth[k] = depth[j] + 1, emit(k), child = true;
        if (!child) s << ind << "  End Site\n" << ind << "  {\n" << ind << "    OFFSET 0 -3 0\n" << ind << "  }\n";
        s << ind << "}\n";
    };
    emit(0);
    constexpr double kFps = 30.0, kBeat_s = 0.5;
    const int frames = 360;
    s << "MOTION\nFrames: " << frames << "\nFrame Time: " << 1.0 / kFps << "\n";
    for (int f = 0; f < frames; ++f) {
        const double t = f / kFps;
        const double phase = std::numbers::pi * t / kBeat_s;  // one step per beat, alternating legs
        s << 2.0 * std::sin(phase / 4) << " " << 0.0 << " " << 10.0 * t << " 0 0 0";
        for (int j = 1; j < n; ++j) {
            double z = 0, x = 0;
            const std::string name = joints[j].name;
            if (name == "LeftArm") z = 60 * std::sin(phase / 2);
            if (name == "RightArm") z = t < 6 ? -60 * std::sin(phase / 2) : 60 * std::sin(phase / 2);
            if (name == "LeftForeArm") z = 40 + 30 * std::sin(phase);
            if (name == "RightForeArm") z = t < 6 ? -(40 + 30 * std::sin(phase)) : -(10 + 60 * std::cos(phase));
            if (name == "LeftUpLeg") x = -std::max(0.0, 35 * std::sin(phase));
            if (name == "RightUpLeg") x = -std::max(0.0, -35 * std::sin(phase));
            if (name == "LeftLeg") x = std::max(0.0, 50 * std::sin(phase));
            if (name == "RightLeg") x = std::max(0.0, -50 * std::sin(phase));
            s << " " << z << " " << x << " 0";
        }
        s << "\n";
    }
    return s.str();
}

int run_command(const std::vector<std::string>& args) {
    CLI::App app{"choreoseg"};
    cli::CommandRunner selected;
    cli::add_segment_command(app, selected);
    cli::add_report_command(app, selected);
    cli::add_plot_command(app, selected);
    std::vector<std::string> argv = {"choreoseg"};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> ptrs;
    for (auto& a : argv) ptrs.push_back(a.data());
    app.parse(static_cast<int>(ptrs.size()), ptrs.data());
    return selected();
}

nlohmann::json page_data(const std::filesystem::path& html_path) {
    const std::string html = test::read_file(html_path);
    const std::string open = "<script type=\"application/json\" id=\"report-data\">";
    const auto a = html.find(open);
    const auto b = html.find("</script>", a);
    return nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
}

class ReportCommand : public ::testing::Test {
protected:
    void SetUp() override { test::write_file(dir / "dance.bvh", stepping_bvh()); }
    TempDir dir;
    std::string bvh() const { return (dir / "dance.bvh").string(); }
};

TEST_F(ReportCommand, ThePageShowsTheBoundariesSegmentGivesForTheSameFlags) {
    // beats4 cuts this short take several times, so the comparison has boundaries to compare.
    const std::vector<std::string> grid = {"--bpm", "120", "--first-beat", "0.5", "--method", "beats4"};
    std::vector<std::string> seg = {"segment", bvh(), "-o", (dir / "seg.json").string()};
    seg.insert(seg.end(), grid.begin(), grid.end());
    ASSERT_EQ(run_command(seg), 0);
    std::vector<std::string> rep = {"report", bvh(), "-o", (dir / "page.html").string()};
    rep.insert(rep.end(), grid.begin(), grid.end());
    ASSERT_EQ(run_command(rep), 0);

    const auto want = nlohmann::json::parse(test::read_file(dir / "seg.json"));
    const auto got = page_data(dir / "page.html");
    ASSERT_GE(want["boundaries"].size(), 2u);
    ASSERT_EQ(got["boundaries"].size(), want["boundaries"].size());
    for (std::size_t i = 0; i < got["boundaries"].size(); ++i) {
        EXPECT_NEAR(got["boundaries"][i]["t"].get<double>(), want["boundaries"][i]["audio_time_s"].get<double>(), 1e-4);
        EXPECT_EQ(got["boundaries"][i]["sources"], want["boundaries"][i]["sources"]);
    }
    EXPECT_EQ(got["segments"].size(), want["segments"].size());
    EXPECT_EQ(got["skeleton"]["joints"].size(), 18u);
    // The bones' colours come from the body map: one side letter per joint, both sides present.
    const auto sides = got["skeleton"]["sides"].get<std::string>();
    EXPECT_EQ(sides.size(), 18u);
    EXPECT_NE(sides.find('L'), std::string::npos) << sides;
    EXPECT_NE(sides.find('R'), std::string::npos) << sides;
    EXPECT_EQ(got["skeleton"]["frames"].get<int>(), 360);
    EXPECT_EQ(got["feet"].size(), 2u);
    EXPECT_FALSE(got["feet"][0]["contacts"].empty()) << "the stepping feet touch the ground";
    EXPECT_EQ(got["audio"], "");  // no soundtrack given
}

// report registers segment's own options, so every tunable reaches it (these three were
// once missing from the list report passed on).
TEST_F(ReportCommand, EveryTunableOfSegmentIsHonoured) {
    const std::vector<std::string> flags = {"--bpm", "120", "--first-beat", "0.5", "--min-segment-beats", "0",
                                            "--downbeat-window-beats", "0", "--no-drop-unsnapped-footsteps"};
    std::vector<std::string> seg = {"segment", bvh(), "-o", (dir / "seg.json").string()};
    seg.insert(seg.end(), flags.begin(), flags.end());
    ASSERT_EQ(run_command(seg), 0);
    std::vector<std::string> rep = {"report", bvh(), "-o", (dir / "page.html").string()};
    rep.insert(rep.end(), flags.begin(), flags.end());
    ASSERT_EQ(run_command(rep), 0);
    const auto want = nlohmann::json::parse(test::read_file(dir / "seg.json"));
    EXPECT_EQ(want["parameters"]["downbeat_window_beats"], 0.0);
    const auto got = page_data(dir / "page.html");
    ASSERT_EQ(got["boundaries"].size(), want["boundaries"].size());
    for (std::size_t i = 0; i < got["boundaries"].size(); ++i)
        EXPECT_NEAR(got["boundaries"][i]["t"].get<double>(), want["boundaries"][i]["audio_time_s"].get<double>(), 1e-4);
}

TEST_F(ReportCommand, AnOffsetMovesEverythingOnTheAudioClock) {
    ASSERT_EQ(run_command({"report", bvh(), "--bpm", "120", "--first-beat", "2.5", "--offset", "2", "-o",
                           (dir / "page.html").string()}), 0);
    const auto got = page_data(dir / "page.html");
    EXPECT_DOUBLE_EQ(got["offset_s"].get<double>(), 2.0);
    EXPECT_GE(got["boundaries"][0]["t"].get<double>(), 2.0 - 1e-9);
    EXPECT_NEAR(got["theta_dif"]["start_s"].get<double>(), 2.0, 1e-9);
}

TEST_F(ReportCommand, TruthIsScoredAndMarked) {
    // Truth: every 8-count of the hand grid (4 s apart from 0.5 s), plus one nobody predicts.
    test::write_file(dir / "truth.txt", "0.5\n4.5\n8.5\n6.1\n");
    ASSERT_EQ(run_command({"report", bvh(), "--bpm", "120", "--first-beat", "0.5", "--method", "beats8", "--truth",
                           (dir / "truth.txt").string(), "-o", (dir / "page.html").string()}), 0);
    const auto t = page_data(dir / "page.html")["truth"];
    ASSERT_TRUE(t.is_object());
    EXPECT_EQ(t["times"], nlohmann::json({0.5, 4.5, 6.1, 8.5}));
    EXPECT_EQ(t["matched"], nlohmann::json({true, true, false, true}));
    EXPECT_DOUBLE_EQ(t["recall"].get<double>(), 0.75);
}

TEST_F(ReportCommand, PlotWritesAnSvgWithOneMarkPerBoundary) {
    ASSERT_EQ(run_command({"segment", bvh(), "--bpm", "120", "--first-beat", "0.5", "-o", (dir / "seg.json").string()}), 0);
    ASSERT_EQ(run_command({"plot", bvh(), "--segments", (dir / "seg.json").string(), "-o", (dir / "t.svg").string()}), 0);
    const std::string svg = test::read_file(dir / "t.svg");
    const auto want = nlohmann::json::parse(test::read_file(dir / "seg.json"));
    std::size_t marks = 0;
    for (auto p = svg.find("class=\"boundary\""); p != std::string::npos; p = svg.find("class=\"boundary\"", p + 1)) ++marks;
    EXPECT_EQ(marks, want["boundaries"].size());
}

TEST_F(ReportCommand, BadTruthFailsNamingTheFileAndWritesNothing) {
    test::write_file(dir / "truth.txt", "0.5\nnot a time\n");
    const auto out = dir / "page.html";
    try {
        run_command({"report", bvh(), "--bpm", "120", "--truth", (dir / "truth.txt").string(), "-o", out.string()});
        FAIL() << "expected an InputError";
    } catch (const cli::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("truth.txt"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(ReportCommand, AMissingMocapFailsNamingIt) {
    try {
        run_command({"report", (dir / "none.bvh").string(), "--bpm", "120", "-o", (dir / "p.html").string()});
        FAIL() << "expected an InputError";
    } catch (const cli::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("none.bvh"), std::string::npos);
    }
}

TEST_F(ReportCommand, ASegmentJsonThatIsNotOneIsRefused) {
    test::write_file(dir / "seg.json", "{\"boundaries\": 3}");
    EXPECT_THROW(run_command({"report", bvh(), "--segments", (dir / "seg.json").string(), "-o", (dir / "p.html").string()}),
                 cli::InputError);
}

// The generated sample (data/sample, made by this project's generator) with its soundtrack.
class ReportOnTheSample : public ::testing::Test {
protected:
    void SetUp() override {
        sample = test::source_dir() / "data" / "sample";
        if (!std::filesystem::exists(sample / "dance.bvh") || !std::filesystem::exists(sample / "song.wav"))
            GTEST_SKIP() << "data/sample not generated";
    }
    std::filesystem::path sample;
    TempDir dir;
};

TEST_F(ReportOnTheSample, LinksTheSongRelativeToThePageAndDrawsItsEnvelope) {
    std::filesystem::create_directories(dir / "pages");
    std::filesystem::copy_file(sample / "song.wav", dir / "song.wav");
    ASSERT_EQ(run_command({"report", (sample / "dance.bvh").string(), "--audio", (dir / "song.wav").string(), "--offset",
                           "0.25", "-o", (dir / "pages" / "p.html").string()}), 0);
    const auto j = page_data(dir / "pages" / "p.html");
    EXPECT_EQ(j["audio"], "../song.wav");
    ASSERT_TRUE(j["envelope"].is_object());
    // The envelope spans the 34.5 s song to within one of its ~10 ms steps.
    const double step = j["envelope"]["step_s"];
    EXPECT_NEAR(step, 0.01, 0.0005);
    EXPECT_NEAR(j["envelope"]["count"].get<double>() * step, 34.5, step);
    EXPECT_TRUE(j["novelty"].is_object());
    EXPECT_NEAR(j["duration_s"].get<double>(), 34.5, 0.05);
}

// The run heard the song once; the page draws that hearing. aubio's tracker has no onset
// novelty, so an aubio run draws the envelope alone (no other tracker is run to fill the lane).
TEST_F(ReportOnTheSample, DrawsTheNoveltyOfTheTrackerThatHeardTheSong) {
    ASSERT_EQ(run_command({"report", (sample / "dance.bvh").string(), "--audio", (sample / "song.wav").string(),
                           "--offset", "0.25", "--tracker", "aubio", "-o", (dir / "p.html").string()}), 0);
    const auto j = page_data(dir / "p.html");
    ASSERT_TRUE(j["envelope"].is_object());
    EXPECT_NEAR(j["envelope"]["count"].get<double>() * j["envelope"]["step_s"].get<double>(), 34.5, 0.011);
    EXPECT_TRUE(j["novelty"].is_null());
}

// --grid-from motion segments on the dancer's grid; the song it heard is still drawn.
TEST_F(ReportOnTheSample, DrawsTheSongWhenSegmentingOnTheMotionGrid) {
    ASSERT_EQ(run_command({"report", (sample / "dance.bvh").string(), "--audio", (sample / "song.wav").string(),
                           "--offset", "0.25", "--grid-from", "motion", "-o", (dir / "p.html").string()}), 0);
    const auto j = page_data(dir / "p.html");
    EXPECT_TRUE(j["envelope"].is_object());
    EXPECT_TRUE(j["novelty"].is_object());
    EXPECT_NEAR(j["duration_s"].get<double>(), 34.5, 0.05);
}

TEST_F(ReportOnTheSample, EmbedsTheSongWhenAsked) {
    ASSERT_EQ(run_command({"report", (sample / "dance.bvh").string(), "--audio", (sample / "song.wav").string(),
                           "--offset", "0.25", "--embed-audio", "-o", (dir / "p.html").string()}), 0);
    const std::string src = page_data(dir / "p.html")["audio"];
    const std::string head = "data:audio/wav;base64,";
    ASSERT_EQ(src.rfind(head, 0), 0u);
    EXPECT_EQ(src.size() - head.size(), (std::filesystem::file_size(sample / "song.wav") + 2) / 3 * 4);
}

TEST(ReportOnPerfume, A70SecondTakeGivesAPageUnderFiveMegabytes) {
    CHOREOSEG_REQUIRE_SHARED_DATA(perfume, "perfume");
    TempDir dir;
    // No soundtrack ships with Perfume: a hand grid at the 130 BPM its SOURCES.md measured.
    ASSERT_EQ(run_command({"report", (perfume / "aachan.bvh").string(), "--bpm", "130", "--first-beat", "0", "-o",
                           (dir / "p.html").string()}), 0);
    const auto bytes = std::filesystem::file_size(dir / "p.html");
    EXPECT_LT(bytes, 5u * 1000 * 1000);
    const auto j = page_data(dir / "p.html");
    EXPECT_EQ(j["skeleton"]["frames"].get<int>(), 2820);
    std::cerr << "aachan.bvh report: " << bytes << " bytes\n";
}

// Without a run of its own, --segments reads and searches the take the way segment does:
// the detector settings given reach the lanes.
TEST_F(ReportCommand, ASegmentJsonPageDetectsWithTheDetectorFlagsGiven) {
    ASSERT_EQ(run_command({"segment", bvh(), "--bpm", "120", "--first-beat", "0.5", "-o", (dir / "seg.json").string()}), 0);
    const auto runs_with = [&](const std::vector<std::string>& extra) {
        std::vector<std::string> args = {"report", bvh(), "--segments", (dir / "seg.json").string(), "-o",
                                         (dir / "p.html").string()};
        args.insert(args.end(), extra.begin(), extra.end());
        EXPECT_EQ(run_command(args), 0);
        return page_data(dir / "p.html");
    };
    const auto plain = runs_with({});
    ASSERT_FALSE(plain["symmetric_runs"].empty()) << "the arms mirror each other for the first 6 s";
    const auto strict = runs_with({"--symmetry-threshold-deg", "0"});
    EXPECT_DOUBLE_EQ(strict["symmetry_threshold_deg"].get<double>(), 0.0);
    EXPECT_TRUE(strict["symmetric_runs"].empty()) << "no two elbows agree to within 0 degrees";
}

TEST_F(ReportCommand, ASegmentJsonWithANegativeFrameIsRefused) {
    test::write_file(dir / "seg.json",
                     R"({"offset_s": 0, "boundaries": [{"audio_time_s": 1.0, "frame": -3, "beat": null, "sources": []}],
                         "segments": []})");
    EXPECT_THROW(run_command({"report", bvh(), "--segments", (dir / "seg.json").string(), "-o", (dir / "p.html").string()}),
                 cli::InputError);
}

TEST(ReportYUp, TurnsAZUpTakeSoHeightIsTheSecondCoordinate) {
    motion::Motion m;
    m.joint_names = {"a"};
    m.parents = {-1};
    m.positions.resize(1, 3);
    m.positions << 1.0, 2.0, 3.0;  // x, y, z with z up
    motion::BodyMap map;
    map.up_axis = motion::Axis::Z;
    const auto p = y_up_positions(m, map);
    ASSERT_EQ(p.size(), 3u);
    EXPECT_FLOAT_EQ(p[1], 3.0f);  // height
    // Right-handed: (y, z, x) keeps the handedness of (x, y, z).
    EXPECT_FLOAT_EQ(p[0], 2.0f);
    EXPECT_FLOAT_EQ(p[2], 1.0f);
}

}  // namespace
}  // namespace choreoseg::report
