// SPDX-License-Identifier: GPL-3.0-or-later
// In-process cost of the beat pipeline per stage size: decode + analysis of a 60 s stereo
// 44.1 kHz file, and analysis of in-memory samples at several lengths.
// Build: cmake -S . -B build -DCHOREOSEG_BUILD_BENCHMARKS=ON && cmake --build build --target
// choreoseg_bench_audio
#include <benchmark/benchmark.h>
#include <sndfile.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "choreoseg/audio/analyze.h"

namespace {
// A 124 BPM kick + hat + bass pattern: enough onsets to exercise every stage.
std::vector<float> drums(double seconds, int rate) {
    std::vector<float> x(static_cast<std::size_t>(seconds * rate), 0.0f);
    std::mt19937 rng(1);
    std::normal_distribution<float> noise(0, 0.1f);
    const double period = 60.0 / 124;
    for (double t = 0.3; t < seconds; t += period / 2) {
        const bool on_beat = std::fmod(t - 0.3 + 1e-9, period) < 1e-6;
        const auto start = static_cast<std::size_t>(t * rate);
        for (std::size_t i = 0; i < static_cast<std::size_t>(0.12 * rate) && start + i < x.size();
             ++i) {
            const double s = static_cast<double>(i) / rate;
            if (on_beat)
                x[start + i] +=
                    0.6f * static_cast<float>(
                               std::exp(-s * 25) *
                               std::sin(2 * std::numbers::pi * (50 + 90 * std::exp(-s * 40)) * s));
            x[start + i] += noise(rng) * static_cast<float>(std::exp(-s * 90));
        }
    }
    return x;
}

const std::string& wav60() {
    static const std::string path = [] {
        const std::string p = "/tmp/choreoseg_bench_audio_60s.wav";
        const auto x = drums(60, 44100);
        std::vector<float> st(x.size() * 2);
        for (std::size_t i = 0; i < x.size(); ++i) st[2 * i] = st[2 * i + 1] = x[i];
        SF_INFO info{};
        info.samplerate = 44100;
        info.channels = 2;
        info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
        SNDFILE* f = sf_open(p.c_str(), SFM_WRITE, &info);
        sf_writef_float(f, st.data(), static_cast<sf_count_t>(x.size()));
        sf_close(f);
        return p;
    }();
    return path;
}

void BM_AnalyzeFile60sStereo44k(benchmark::State& state) {
    const auto& path = wav60();
    for (auto _ : state) benchmark::DoNotOptimize(choreoseg::audio::analyze_file(path));
    state.counters["x_realtime"] =
        benchmark::Counter(60.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_AnalyzeFile60sStereo44k)->Unit(benchmark::kMillisecond);

void BM_AnalyzeFile60sAubio(benchmark::State& state) {
    const auto& path = wav60();
    choreoseg::audio::AnalysisOptions o;
    o.tracker = choreoseg::audio::Tracker::Aubio;
    for (auto _ : state) benchmark::DoNotOptimize(choreoseg::audio::analyze_file(path, o));
}
BENCHMARK(BM_AnalyzeFile60sAubio)->Unit(benchmark::kMillisecond);

void BM_AnalyzeSamples16k(benchmark::State& state) {
    const auto x = drums(static_cast<double>(state.range(0)), 16000);
    for (auto _ : state)
        benchmark::DoNotOptimize(choreoseg::audio::analyze_samples(x.data(), x.size(), 16000));
    state.counters["x_realtime"] = benchmark::Counter(
        static_cast<double>(state.range(0)), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_AnalyzeSamples16k)->Arg(30)->Arg(120)->Arg(600)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
