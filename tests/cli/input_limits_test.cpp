// SPDX-License-Identifier: GPL-3.0-or-later
// Hostile sizes (docs/limits.md): each input is refused with exit 1 and one line naming the
// file, quickly and without allocating what it claims. The big files are sparse (holes
// read as zero bytes), so they cost no disk space and no time to write.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/test_support.h"

namespace fs = std::filesystem;
using choreoseg::test::read_file;
using choreoseg::test::TempDir;
using choreoseg::test::write_file;

namespace {

struct MeasuredRun {
    int exit_code = -1;
    std::string err;
    long max_rss_mb = 0;
};

// Runs the CLI and measures the child's peak resident memory.
MeasuredRun run_measured(const TempDir& tmp, const std::vector<std::string>& args) {
    const std::string err_path = (tmp / "stderr").string();
    const int pid = choreoseg::test::spawn_cli(args, "", err_path);
    int status = 0;
    rusage ru{};
    ::wait4(pid, &status, 0, &ru);
    MeasuredRun r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.err = read_file(err_path);
    r.max_rss_mb = ru.ru_maxrss / 1024;
    return r;
}

// `head`, then zero bytes up to `total_bytes` (a hole: no disk blocks are written).
void write_sparse(const fs::path& p, const std::string& head, std::uint64_t total_bytes) {
    write_file(p, head);
    fs::resize_file(p, total_bytes);
}

// Far below any of the claimed sizes; a run of the small sample under ASan stays under it.
constexpr long kMaxRssMb = 400;

void expect_refused(const MeasuredRun& r, const fs::path& file, const std::string& reason) {
    EXPECT_EQ(r.exit_code, 1) << r.err;
    // "choreoseg SUBCOMMAND: FILE...": the command, then the file.
    EXPECT_EQ(r.err.rfind("choreoseg ", 0), 0u) << r.err;
    EXPECT_EQ(r.err.find(": " + file.string()), r.err.find(": ")) << "must name the file: " << r.err;
    EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "expected one line: " << r.err;
    EXPECT_LT(r.max_rss_mb, kMaxRssMb);
}

const std::string kOneJointHierarchy =
    "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition Zposition\n"
    "  End Site\n  {\n    OFFSET 0 1 0\n  }\n}\nMOTION\n";

}  // namespace

TEST(InputLimits, BvhClaimingABillionFramesIsRefusedBeforeReadingThem) {
    TempDir tmp;
    const fs::path bvh = tmp / "billion.bvh";
    write_file(bvh, kOneJointHierarchy + "Frames: 1000000000\nFrame Time: 0.008333\n0 0 0\n1 1 1\n");
    const MeasuredRun r = run_measured(tmp, {"inspect", bvh.string()});
    expect_refused(r, bvh, "declares 1000000000 frames, but the 13 bytes after the header hold at most 3 frames");
}

TEST(InputLimits, HundredMegabyteLineIsRefusedAfterOneMegabyte) {
    TempDir tmp;
    const fs::path bvh = tmp / "long_line.bvh";
    write_sparse(bvh, "HIERARCHY\nROOT ", 100ull << 20);
    const MeasuredRun r = run_measured(tmp, {"inspect", bvh.string()});
    expect_refused(r, bvh, ":2: line longer than 1048576 bytes");
    // Had the reader kept the line, the process would hold its 100 MB on top of what reading
    // the sample's 0.5 MB BVH costs (the sanitizers' shadow memory makes that baseline large).
    const fs::path sample = choreoseg::test::source_dir() / "data/sample/dance.bvh";
    const MeasuredRun baseline = run_measured(tmp, {"inspect", sample.string()});
    ASSERT_EQ(baseline.exit_code, 0) << baseline.err;
    EXPECT_LT(r.max_rss_mb, baseline.max_rss_mb + 50);
}

TEST(InputLimits, DeeplyNestedJsonIsRefusedBeforeParsing) {
    TempDir tmp;
    const fs::path json = tmp / "nested.json";
    write_file(json, "{\"skeletons\": " + std::string(1'000'000, '[') + "\n");
    const MeasuredRun r = run_measured(tmp, {"inspect", json.string()});
    expect_refused(r, json, ":1: JSON nested deeper than 64 levels");
}

TEST(InputLimits, WavHeaderClaimingATerabyteIsRefusedBeforeDecoding) {
    TempDir tmp;
    const fs::path wav = tmp / "terabyte.wav";
    // RF64 (WAV with 64-bit sizes): 48 kHz stereo 16-bit, 1 TiB of data (1590 hours).
    const std::uint64_t data_bytes = std::uint64_t{1} << 40;
    std::string h;
    auto u16 = [&](std::uint16_t v) { h.append(reinterpret_cast<const char*>(&v), 2); };
    auto u32 = [&](std::uint32_t v) { h.append(reinterpret_cast<const char*>(&v), 4); };
    auto u64 = [&](std::uint64_t v) { h.append(reinterpret_cast<const char*>(&v), 8); };
    h += "RF64";
    u32(0xffffffff);
    h += "WAVEds64";
    u32(28);
    u64(data_bytes + 72);  // RIFF size
    u64(data_bytes);       // data size
    u64(data_bytes / 4);   // sample count
    u32(0);                // no table
    h += "fmt ";
    u32(16);
    u16(1);  // PCM
    u16(2);
    u32(48000);
    u32(48000 * 4);
    u16(4);
    u16(16);
    h += "data";
    u32(0xffffffff);
    write_sparse(wav, h, h.size() + data_bytes);
    const MeasuredRun r = run_measured(tmp, {"beats", wav.string()});
    expect_refused(r, wav, "h of audio), over the 24 h limit");
}

TEST(InputLimits, MocapFileOverTheSizeLimitIsRefusedBeforeReading) {
    TempDir tmp;
    const fs::path bvh = tmp / "huge.bvh";
    write_sparse(bvh, kOneJointHierarchy + "Frames: 1\nFrame Time: 0.01\n0 0 0\n", 1100ull << 20);
    const MeasuredRun r = run_measured(tmp, {"inspect", bvh.string()});
    expect_refused(r, bvh, "file is 1100.0 MiB, over the 1024.0 MiB limit for mocap files");
}

TEST(InputLimits, MaxMocapMbMovesTheSizeLimit) {
    TempDir tmp;
    // The sample's BVH is 0.52 MiB.
    const fs::path bvh = choreoseg::test::source_dir() / "data/sample/dance.bvh";
    const MeasuredRun low = run_measured(tmp, {"inspect", bvh.string(), "--max-mocap-mb", "0.25"});
    expect_refused(low, bvh, "file is 0.5 MiB, over the 0.2 MiB limit for mocap files (raise it with --max-mocap-mb)");
    EXPECT_EQ(run_measured(tmp, {"inspect", bvh.string(), "--max-mocap-mb", "1"}).exit_code, 0);
    EXPECT_EQ(run_measured(tmp, {"--max-mocap-mb", "0", "inspect", bvh.string()}).exit_code, 2);
}

// The JSON documents the commands read (a --grid beats file, report --segments, synth
// library entries) share one bounded reader: too big, too deep or not JSON, each is one line
// naming the file (and the line).
TEST(InputLimits, JsonDocumentsAreBoundedAndNamedWithTheirLine) {
    TempDir tmp;
    const std::string sample = (choreoseg::test::source_dir() / "data/sample/dance.bvh").string();
    const fs::path huge = tmp / "huge.json";
    write_sparse(huge, "{\"beats\": [", 65ull << 20);
    expect_refused(run_measured(tmp, {"segment", sample, "--grid", huge.string()}), huge,
                   "file is 65.0 MiB, over the 64.0 MiB limit for JSON documents");
    const fs::path deep = tmp / "deep.json";
    write_file(deep, "{\n\"beats\": " + std::string(1'000'000, '[') + "\n");
    expect_refused(run_measured(tmp, {"segment", sample, "--grid", deep.string()}), deep,
                   ":2: JSON nested deeper than 64 levels");
    const fs::path broken = tmp / "broken.json";
    write_file(broken, "{\n\"beats\": [0.5, 1.0,\n oops]}\n");
    expect_refused(run_measured(tmp, {"segment", sample, "--grid", broken.string()}), broken, ":3: invalid JSON: ");
    expect_refused(run_measured(tmp, {"report", sample, "--segments", broken.string(), "-o", (tmp / "r.html").string()}),
                   broken, ":3: invalid JSON: ");
    EXPECT_FALSE(fs::exists(tmp / "r.html"));
}

TEST(InputLimits, DeeplyNestedBodyProfileIsRefusedBeforeParsing) {
    TempDir tmp;
    const std::string sample = (choreoseg::test::source_dir() / "data/sample/dance.bvh").string();
    const fs::path deep = tmp / "profile.json";
    write_file(deep, "{\"left_elbow\": " + std::string(1'000'000, '[') + "\n");
    expect_refused(run_measured(tmp, {"inspect", sample, "--profile", deep.string()}), deep,
                   ":1: JSON nested deeper than 64 levels");
}
