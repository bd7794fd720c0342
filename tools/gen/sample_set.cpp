// SPDX-License-Identifier: GPL-3.0-or-later
#include "gen/sample_set.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "gen/rng.h"
#include "gen/wav_io.h"

namespace choreoseg::gen {

namespace {
// Frame rates seen in real mocap (Perfume 30/120, ChoreoNet 25->50, consumer 60, 100 Hz optical).
constexpr std::array<double, 5> kFps = {30.0, 50.0, 60.0, 100.0, 120.0};
// The set draws from the middle of dance tempi, well inside the range one sample accepts.
constexpr double kSetMinBpm = 80.0;
constexpr double kSetMaxBpm = 160.0;
}  // namespace

std::vector<SampleOptions> sample_set_options(const SampleSetOptions& opt) {
    if (opt.count < 1 || opt.count > 1000)
        throw std::invalid_argument("count must be within 1..1000");
    Rng rng(opt.seed);
    std::vector<SampleOptions> out;
    for (int i = 0; i < opt.count; ++i) {
        SampleOptions o;
        o.bpm = std::round(rng.uniform(kSetMinBpm, kSetMaxBpm) * 10.0) / 10.0;
        o.fps = kFps[static_cast<std::size_t>(rng.integer(0, static_cast<int>(kFps.size()) - 1))];
        o.offset_s = std::round(rng.uniform(0.0, 0.9) * 1000.0) / 1000.0;
        o.first_beat_s = o.offset_s + std::round(rng.uniform(0.5, 1.0) * 1000.0) / 1000.0;
        o.first_beat_s = std::round(o.first_beat_s * 1000.0) / 1000.0;
        o.eight_counts = opt.eight_counts.value_or(rng.integer(4, 8));
        o.seed = static_cast<std::uint64_t>(rng.integer(1, 1 << 30));
        out.push_back(o);
    }
    return out;
}

void write_sample_set(const std::string& dir, const SampleSetOptions& opt) {
    const auto all = sample_set_options(opt);
    std::filesystem::create_directories(dir);
    nlohmann::json index{{"seed", opt.seed}, {"samples", nlohmann::json::array()}};
    for (std::size_t i = 0; i < all.size(); ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "%03zu", i);
        write_sample((std::filesystem::path(dir) / name).string(), make_sample(all[i]));
        index["samples"].push_back({{"dir", name},
                                    {"command", sample_command(all[i])},
                                    {"bpm", all[i].bpm},
                                    {"fps", all[i].fps},
                                    {"offset_s", all[i].offset_s}});
    }
    write_text_file((std::filesystem::path(dir) / "index.json").string(), index.dump(2) + "\n");
}

}  // namespace choreoseg::gen
