// SPDX-License-Identifier: GPL-3.0-or-later
// What a person sees at a terminal: a short table from beats/segment/inspect (JSON when
// piped), and report/plot refusing to pour HTML or SVG onto the screen.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace fs = std::filesystem;
using namespace choreoseg::test;

namespace {

struct TerminalRun {
    int exit_code = -1;
    std::string screen;  // what reached the terminal (stdout)
    std::string err;
};

// Runs the CLI with stdout on a pseudo-terminal, as a person at a shell would.
TerminalRun run_on_terminal(const std::vector<std::string>& args) {
    TerminalRun r;
    const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) return r;
    const std::string slave = ::ptsname(master);
    // Held open here too, so what the child wrote stays readable after it exits.
    const int keep = ::open(slave.c_str(), O_RDWR | O_NOCTTY);
    TempDir tmp;
    const int pid = spawn_cli(args, slave, (tmp / "err").string());
    r.exit_code = wait_process(pid);
    ::fcntl(master, F_SETFL, O_NONBLOCK);
    char buf[4096];
    for (ssize_t n; (n = ::read(master, buf, sizeof buf)) > 0;) r.screen.append(buf, static_cast<std::size_t>(n));
    ::close(keep);
    ::close(master);
    r.err = read_file(tmp / "err");
    return r;
}

std::vector<std::string> sample_segment_args() {
    const fs::path sample = source_dir() / "data" / "sample";
    const auto truth = nlohmann::json::parse(read_file(sample / "truth.json"));
    return {"segment", (sample / "dance.bvh").string(), "--bpm", "120", "--first-beat",
            std::to_string(truth["offset_s"].get<double>())};
}

}  // namespace

TEST(TerminalOutput, SegmentPrintsATableOnATerminalAndJsonThroughAPipe) {
    const auto args = sample_segment_args();
    const auto tty = run_on_terminal(args);
    ASSERT_EQ(tty.exit_code, 0) << tty.err;
    EXPECT_NE(tty.screen.find("segments"), std::string::npos) << tty.screen;
    EXPECT_NE(tty.screen.find("start"), std::string::npos) << tty.screen;
    EXPECT_NE(tty.screen.find("120.00 BPM"), std::string::npos) << tty.screen;
    EXPECT_EQ(tty.screen.find('{'), std::string::npos) << "no JSON on a terminal: " << tty.screen;

    const auto piped = run_cli(args);
    ASSERT_EQ(piped.exit_code, 0) << piped.err;
    const auto j = nlohmann::json::parse(piped.out);
    // One row per segment in the table.
    const std::string rows_line = std::to_string(j["segments"].size()) + " segments";
    EXPECT_NE(tty.screen.find(rows_line), std::string::npos) << tty.screen;

    auto as_json = args;
    as_json.insert(as_json.end(), {"--format", "json"});
    const auto forced = run_on_terminal(as_json);
    EXPECT_EQ(forced.exit_code, 0);
    EXPECT_NE(forced.screen.find("\"segments\""), std::string::npos);
}

TEST(TerminalOutput, InspectHasATextFormat) {
    const auto r = run_cli({"inspect", (source_dir() / "data" / "sample" / "dance.bvh").string(), "--format", "text"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("frames"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("fps"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find('{'), std::string::npos) << r.out;
}

TEST(TerminalOutput, ReportAndPlotRefuseToWriteToATerminal) {
    const auto args = sample_segment_args();
    for (const char* sub : {"report", "plot"}) {
        auto a = args;
        a[0] = sub;
        const auto r = run_on_terminal(a);
        EXPECT_EQ(r.exit_code, 2) << sub << ": " << r.err;
        EXPECT_NE(r.err.find("-o"), std::string::npos) << r.err;
        EXPECT_TRUE(r.screen.empty()) << r.screen.substr(0, 200);
    }
}

TEST(TerminalOutput, JsonTimesAreRoundedToATenthOfAMillisecond) {
    const auto r = run_cli(sample_segment_args());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    for (const auto& s : j["segments"]) {
        const std::string start = s["start_s"].dump();
        const auto dot = start.find('.');
        if (dot == std::string::npos) continue;
        EXPECT_LE(start.size() - dot - 1, 4u) << start;
    }
    const std::string fps = j["mocap"]["fps"].dump();
    EXPECT_LE(fps.size(), 8u) << fps;
}
