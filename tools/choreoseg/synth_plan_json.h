// SPDX-License-Identifier: GPL-3.0-or-later
// The plan `choreoseg synth --plan` writes: which primitive fills which beats, what each
// join costs, and the measured quality of the result.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "choreoseg/core/beat_grid.h"
#include "choreoseg/synth/primitive_library.h"
#include "choreoseg/synth/synth_planner.h"
#include "choreoseg/synth/synth_quality.h"
#include "choreoseg/synth/synth_render.h"
#include "choreoseg/synth/synth_slots.h"

namespace choreoseg::cli {

struct SynthReport {
    std::string library;
    nlohmann::json target;  // {"audio": path | null, "bpm", "beats", "grid"}
    std::string order;
    std::uint64_t seed = 0;
    nlohmann::json parameters;
    const fusion::PrimitiveLibrary* lib = nullptr;
    const std::vector<fusion::Slot>* slots = nullptr;
    const fusion::SynthPlan* plan = nullptr;
    const fusion::RenderedDance* dance = nullptr;
    const fusion::SynthQuality* quality = nullptr;
    const audio::BeatGrid* grid = nullptr;
};

nlohmann::json quality_to_json(const fusion::SynthQuality& q);
nlohmann::json synth_report_to_json(const SynthReport& r);
// The lines the command prints: one quality figure a line.
std::string quality_summary(const fusion::SynthQuality& q, const fusion::SynthPlan& plan, std::size_t slots);

}  // namespace choreoseg::cli
