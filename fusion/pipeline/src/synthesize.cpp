// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/pipeline/synthesize.h"

#include <cstdio>
#include <sstream>

#include "choreoseg/core/median.h"
#include "choreoseg/motion/motion_quality.h"
#include "choreoseg/pipeline/pipeline_error.h"

namespace choreoseg::pipeline {

namespace {

// A silent grid reaches half a beat past its last beat, so that beat is inside it.
constexpr double kSilentGridTailBeats = 0.5;

class Synthesis {
  public:
    explicit Synthesis(const SynthRequest& r) : r_(r) {}
    SynthResult go(std::vector<fusion::LibraryDance> dances);

  private:
    void warn(const std::string& w) {
        out_.warnings.push_back(w);
        if (r_.on_warning) r_.on_warning(w);
    }
    void hear();
    void plan();

    const SynthRequest& r_;
    SynthResult out_;
};

void Synthesis::hear() {
    if (!r_.audio.empty()) {
        out_.target = grid_for(GridFromAudio{r_.audio, {}});
        if (out_.target.grid.beats.size() < 2)  // the error says it all; the tracker's own warning would repeat it
            throw InputError(r_.audio + ": no beats found in the music; nothing to fit a dance to (give --bpm N --beats K)");
        for (const auto& w : out_.target.warnings) warn(w);
        out_.target_name = r_.audio;
        return;
    }
    GridByHand spec;
    spec.bpm = r_.bpm;
    spec.meter = r_.meter;
    spec.first_beat_s = r_.first_beat_s;
    spec.from_s = r_.first_beat_s;
    spec.to_s = r_.first_beat_s + (static_cast<double>(r_.beats) + kSilentGridTailBeats) * (60.0 / r_.bpm);
    out_.target = grid_for(spec);
    char bpm[32];
    std::snprintf(bpm, sizeof bpm, "%g", r_.bpm);
    out_.target_name = std::string("--bpm ") + bpm + " --beats " + std::to_string(r_.beats);
}

void Synthesis::plan() {
    const auto& grid = out_.target.grid;
    out_.slots = fusion::slots_from_grid(grid, r_.offset_s);
    if (out_.slots.empty())
        throw InputError(out_.target_name + ": no beats after --offset " + std::to_string(r_.offset_s) + " s");
    std::vector<double> periods;
    for (std::size_t b = 1; b < grid.beats.size(); ++b) periods.push_back(grid.beats[b] - grid.beats[b - 1]);
    fusion::rate_beat_alignment(out_.library, median(periods));
    try {
        out_.plan = r_.order == SynthOrder::Random
                        ? fusion::plan_random(out_.library.primitives, out_.slots, r_.seed, r_.planner)
                        : fusion::plan_match(out_.library.primitives, out_.slots, r_.planner);
    } catch (const fusion::PlanError& e) {
        throw InputError(r_.library + ": primitives too long for " + out_.target_name + ": " + e.what());
    }
    for (std::size_t h : out_.plan.held_slots) {
        std::ostringstream w;
        w << out_.target_name << ": no combination of primitive lengths fills the " << out_.slots[h].beats
          << "-beat slot at " << out_.slots[h].start_s << " s; the dancer holds still there";
        warn(w.str());
    }
}

SynthResult Synthesis::go(std::vector<fusion::LibraryDance> dances) {
    check_synth_target(r_);
    out_.library = fusion::build_library(std::move(dances), r_.library, r_.library_params);
    hear();
    plan();
    fusion::RenderParams render = r_.render;
    render.hold_until_s = out_.slots.back().end_s;  // a held slot at the end is danced too (standing)
    out_.dance = fusion::render_plan(out_.library, out_.plan, out_.target.grid, r_.offset_s, render);
    out_.quality = fusion::measure_synth(out_.library, out_.plan, out_.dance, out_.target.grid);
    return std::move(out_);
}

}  // namespace

void check_synth_target(const SynthRequest& r) {
    if (r.audio.empty() == !(r.bpm > 0.0))
        throw UsageError("synth", "give the new song (--audio SONG) or a silent grid (--bpm N --beats K), one of them");
    if (r.bpm > 0.0 && r.beats == 0) throw UsageError("--beats", "--bpm needs --beats K (K >= 1)");
}

SynthResult synthesize(const SynthRequest& request, std::vector<fusion::LibraryDance> dances) {
    return Synthesis(request).go(std::move(dances));
}

}  // namespace choreoseg::pipeline
