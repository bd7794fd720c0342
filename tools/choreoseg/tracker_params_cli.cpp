// SPDX-License-Identifier: GPL-3.0-or-later
#include "tracker_params_cli.h"

namespace choreoseg::cli {

namespace {

using AO = audio::AnalysisOptions;

// Help order. Each reason is the short form of the member's comment in audio/analyze.h
// (AnalysisOptions, TrackerTunables); the ranges keep a value meaningful (a tempo a person
// can dance to, a smoothing shorter than a second).
const ParamRow<AO> kTrackerParamRows[] = {
    {"min-bpm", "min_bpm", "BPM", [](AO& o) -> ParamField { return &o.min_bpm; }, {10.0, 1000.0},
     "Slowest tempo considered (low enough for the ballads of the GTZAN dev set)"},
    {"max-bpm", "max_bpm", "BPM", [](AO& o) -> ParamField { return &o.max_bpm; }, {10.0, 1000.0},
     "Fastest tempo considered (high enough for the fast swing of the GTZAN dev set)"},
    {"novelty-smooth-s", "novelty_smooth_s", "s", [](AO& o) -> ParamField { return &o.tunables.novelty_smooth_s; },
     {0.0, 1.0}, "Smoothing (standard deviation) of the onset curve, so soft onsets spread out (0 none)"},
    {"tempo-prior-center-bpm", "tempo_prior_center_bpm", "BPM",
     [](AO& o) -> ParamField { return &o.tunables.tempo_prior_center_bpm; }, {10.0, 1000.0},
     "Centre of the log-normal tempo prior (the tempo-level model was fitted at 130)"},
    {"tempo-prior-width-octaves", "tempo_prior_width_octaves", "octaves",
     [](AO& o) -> ParamField { return &o.tunables.tempo_prior_width_octaves; }, {0.05, 10.0},
     "Width (standard deviation) of the tempo prior (the tempo-level model was fitted at 0.9)"},
    {"min-periodicity", "min_periodicity", "correlation", [](AO& o) -> ParamField { return &o.tunables.min_periodicity; },
     {-1.0, 0.99}, "No beat below this autocorrelation of the onset curve at the beat period (-1: never)"},
    {"min-onset-flux", "min_onset_flux", "nepers", [](AO& o) -> ParamField { return &o.tunables.min_onset_flux; },
     {0.0, 1000.0}, "No beat below this onset spectral flux: a held chord or tone, however loud (0: never)"},
    {"min-flux-peakiness", "min_flux_peakiness", "times",
     [](AO& o) -> ParamField { return &o.tunables.min_flux_peakiness; }, {0.0, 1000.0},
     "No beat when the flux peaks are under this many times its median: stationary noise (0: never)"},
    {"beat-net-weight", "beat_net_weight", "share", [](AO& o) -> ParamField { return &o.tunables.beat_net_weight; },
     {0.0, 1.0}, "Share of the learned beat activation in the curve the beat chain follows (0: onset curve "
     "alone, no network run; tempo and no-beat decisions stay the onset curve's)"},
    {"downbeat-net-weight", "downbeat_net_weight", "weight",
     [](AO& o) -> ParamField { return &o.tunables.downbeat_net_weight; }, {0.0, 100.0},
     "Weight of the learned downbeat activation among the bar-phase cues (kick 2, harmony 1, accent 0.5; "
     "0: not used)"},
};

const ParamTable<AO> kTrackerParamTable{
    "Beat tracker (`beats`, `segment --audio`, `report`, `plot`, `batch`)",
    "The tempo range and the no-beat and tempo decisions of the beat tracker that hears a song "
    "(audio/include/choreoseg/audio/analyze.h: AnalysisOptions, TrackerTunables); the defaults are the "
    "cross-validated choice of docs/beat-accuracy.md. `beats` echoes them under `parameters`, `segment` "
    "under `parameters.tracker` when it hears a song (`report` and `plot` hear it the same way), `batch` "
    "records them with each item's settings (`tracker_params`).",
    kTrackerParamRows};

}  // namespace

const ParamTable<audio::AnalysisOptions>& tracker_param_table() { return kTrackerParamTable; }

void add_tracker_param_options(CLI::App* cmd, audio::AnalysisOptions& options) {
    add_param_options(cmd, kTrackerParamTable, options);
}

nlohmann::json tracker_params_json(const audio::AnalysisOptions& options) {
    return param_json(kTrackerParamTable, options);
}

}  // namespace choreoseg::cli
