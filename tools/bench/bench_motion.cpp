// SPDX-License-Identifier: GPL-3.0-or-later
// Motion-module speed (targets): BVH parsing >= 100 MB/s on a large generated file;
// parse + forward kinematics + features of perfume/aachan.bvh under 20 ms on one core.
// Run: build/tools/bench/choreoseg_bench_motion  (configure with -DCHOREOSEG_BUILD_BENCHMARKS=ON)
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "choreoseg/motion/body_map.h"
#include "choreoseg/motion/bvh_reader.h"
#include "choreoseg/motion/detectors.h"
#include "choreoseg/motion/dwm_json_reader.h"
#include "choreoseg/motion/features.h"
#include "choreoseg/motion/forward_kinematics.h"
#include "choreoseg/motion/motion_beat_grid.h"
#include "choreoseg/motion/repetition.h"

namespace mo = choreoseg::motion;

namespace {

// A Mixamo-like take: 60 joints with 6 channels each, values written as exporters do
// ("%.6f"), 4000 frames: about 17 MB.
constexpr int kGeneratedJoints = 60;
constexpr int kGeneratedFrames = 4000;

const std::string& generated_bvh() {
    static const std::string text = [] {
        std::string s = "HIERARCHY\nROOT j0\n{\n  OFFSET 0 0 0\n";
        const char* ch = "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
        s += std::string("  ") + ch;
        for (int j = 1; j < kGeneratedJoints; ++j) s += "JOINT j" + std::to_string(j) + "\n{\n  OFFSET 0 10 0\n  " + ch;
        s += "End Site\n{\n  OFFSET 0 5 0\n}\n";
        for (int j = 0; j < kGeneratedJoints; ++j) s += "}\n";
        s += "MOTION\nFrames: " + std::to_string(kGeneratedFrames) + "\nFrame Time: 0.0083333\n";
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> angle(-180.0, 180.0);
        char buf[32];
        for (int f = 0; f < kGeneratedFrames; ++f) {
            for (int c = 0; c < 6 * kGeneratedJoints; ++c) {
                std::snprintf(buf, sizeof buf, c ? " %.6f" : "%.6f", angle(rng));
                s += buf;
            }
            s += '\n';
        }
        return s;
    }();
    return text;
}

std::optional<std::string> shared_file(const char* sub) {
    const std::filesystem::path p = std::filesystem::path(CHOREOSEG_SOURCE_DIR).parent_path() / "shared" / "data" / sub;
    if (!std::filesystem::exists(p)) return std::nullopt;
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void BM_ParseGeneratedBvh(benchmark::State& state) {
    const std::string& text = generated_bvh();
    for (auto _ : state) {
        mo::BvhDocument d = mo::parse_bvh(text, "generated.bvh");
        benchmark::DoNotOptimize(d.frames.data());
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text.size()));
    state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
}
BENCHMARK(BM_ParseGeneratedBvh)->Unit(benchmark::kMillisecond);

void BM_AachanParse(benchmark::State& state) {
    const auto text = shared_file("perfume/aachan.bvh");
    if (!text) return state.SkipWithError("shared/data/perfume/aachan.bvh not found");
    for (auto _ : state) benchmark::DoNotOptimize(mo::parse_bvh(*text, "aachan.bvh").frames.data());
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text->size()));
}
BENCHMARK(BM_AachanParse)->Unit(benchmark::kMillisecond);

void BM_AachanForwardKinematics(benchmark::State& state) {
    const auto text = shared_file("perfume/aachan.bvh");
    if (!text) return state.SkipWithError("shared/data/perfume/aachan.bvh not found");
    const mo::BvhDocument d = mo::parse_bvh(*text, "aachan.bvh");
    for (auto _ : state) benchmark::DoNotOptimize(mo::forward_kinematics(d).positions.data());
}
BENCHMARK(BM_AachanForwardKinematics)->Unit(benchmark::kMillisecond);

void BM_AachanFeatures(benchmark::State& state) {
    const auto text = shared_file("perfume/aachan.bvh");
    if (!text) return state.SkipWithError("shared/data/perfume/aachan.bvh not found");
    const mo::Motion m = mo::forward_kinematics(mo::parse_bvh(*text, "aachan.bvh"));
    const mo::BodyMap map = mo::resolve_body_map(m);
    for (auto _ : state) benchmark::DoNotOptimize(mo::compute_features(m, map).weight_effort.data());
}
BENCHMARK(BM_AachanFeatures)->Unit(benchmark::kMillisecond);

// The target: text in memory -> parse -> FK -> body map -> features.
void BM_AachanParseFkFeatures(benchmark::State& state) {
    const auto text = shared_file("perfume/aachan.bvh");
    if (!text) return state.SkipWithError("shared/data/perfume/aachan.bvh not found");
    for (auto _ : state) {
        const mo::Motion m = mo::forward_kinematics(mo::parse_bvh(*text, "aachan.bvh"));
        const mo::BodyMap map = mo::resolve_body_map(m);
        benchmark::DoNotOptimize(mo::compute_features(m, map).weight_effort.data());
    }
}
BENCHMARK(BM_AachanParseFkFeatures)->Unit(benchmark::kMillisecond);

// ... and the detectors on top, everything `inspect` computes.
void BM_AachanEverything(benchmark::State& state) {
    const auto text = shared_file("perfume/aachan.bvh");
    if (!text) return state.SkipWithError("shared/data/perfume/aachan.bvh not found");
    for (auto _ : state) {
        const mo::Motion m = mo::forward_kinematics(mo::parse_bvh(*text, "aachan.bvh"));
        const mo::BodyMap map = mo::resolve_body_map(m);
        benchmark::DoNotOptimize(mo::detect_candidates(m, map).footsteps.data());
    }
}
BENCHMARK(BM_AachanEverything)->Unit(benchmark::kMillisecond);

// The beat grid seen in the dancer on a 70 s, 40 fps take (features already computed, as the
// segment pipeline has them): target under 50 ms.
void BM_AachanMotionBeatGrid(benchmark::State& state) {
    const auto text = shared_file("perfume/aachan.bvh");
    if (!text) return state.SkipWithError("shared/data/perfume/aachan.bvh not found");
    const mo::Motion m = mo::forward_kinematics(mo::parse_bvh(*text, "aachan.bvh"));
    const mo::BodyMap map = mo::resolve_body_map(m);
    const mo::MotionFeatures f = mo::compute_features(m, map);
    for (auto _ : state) benchmark::DoNotOptimize(mo::motion_beat_grid(m, map, f).grid.beats.data());
}
BENCHMARK(BM_AachanMotionBeatGrid)->Unit(benchmark::kMillisecond);

void BM_DanceWithMelodyCha(benchmark::State& state) {
    const auto text = shared_file("dance_with_melody/DANCE_C_2/skeletons.json");
    if (!text) return state.SkipWithError("shared/data/dance_with_melody/DANCE_C_2/skeletons.json not found");
    for (auto _ : state) benchmark::DoNotOptimize(mo::parse_dwm_json(*text, "skeletons.json").positions.data());
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text->size()));
}
BENCHMARK(BM_DanceWithMelodyCha)->Unit(benchmark::kMillisecond);

// The repetition cue on a take of N beats (17 body points, 50 frames a beat): it compares
// every beat with every other, so it is the one quadratic step of segmentation. 150 beats is
// aachan.bvh at 130 bpm; 1200 is a 10-minute take at 120 bpm; 4800 is 40 minutes.
void BM_RepetitionChange(benchmark::State& state) {
    const auto beats = static_cast<std::size_t>(state.range(0));
    constexpr int kFramesPerBeat = 50, kColumns = 51;
    mo::ShapeTrack shape;
    shape.fps = 100.0;
    shape.positions.resize(static_cast<Eigen::Index>(beats) * kFramesPerBeat + 1, kColumns);
    for (Eigen::Index f = 0; f < shape.positions.rows(); ++f)
        for (Eigen::Index c = 0; c < kColumns; ++c)
            shape.positions(f, c) = static_cast<float>(std::sin(0.013 * static_cast<double>(f * (c + 1)) + c));
    std::vector<double> frames;
    for (std::size_t b = 0; b < beats; ++b) frames.push_back(static_cast<double>(b * kFramesPerBeat));
    for (auto _ : state) benchmark::DoNotOptimize(mo::repetition_change(shape, frames));
}
BENCHMARK(BM_RepetitionChange)->Arg(150)->Arg(1200)->Arg(4800)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
