// SPDX-License-Identifier: GPL-3.0-or-later
#include "detector_params_cli.h"

namespace choreoseg::cli {

namespace {

using DP = motion::DetectorParams;

// Help and echo order. Each reason is the short form of the member's comment in
// motion/detectors.h and motion/features.h. Upper ends keep a value physically meaningful
// (a window longer than a phrase, a foot height above the knee).
const ParamRow<DP> kDetectorParamRows[] = {
    {"symmetry-threshold-deg", "theta_dif_threshold_deg", "deg",
     [](DP& p) -> ParamField { return &p.symmetry.theta_dif_threshold_deg; }, {0.0, 180.0},
     "Arms count as symmetric while their elbow angles differ by less than this (about the spread of a held pose)"},
    {"symmetry-min-run-s", "min_run_s", "s", [](DP& p) -> ParamField { return &p.symmetry.min_run_s; },
     {0.0, 10.0}, "Shorter symmetric or asymmetric runs are absorbed (the paper's 7 frames at 40 fps)"},
    {"symmetry-agreement-half-window-s", "agreement_half_window_s", "s",
     [](DP& p) -> ParamField { return &p.symmetry.agreement_half_window_s; }, {0.0, 2.0},
     "A frame is symmetric only if the arms agree this far either side (alternating arms cross briefly)"},
    {"symmetry-backtrack-max-s", "backtrack_max_s", "s",
     [](DP& p) -> ParamField { return &p.symmetry.backtrack_max_s; }, {0.0, 5.0},
     "A switch moves back at most this far to where the change begins"},
    {"symmetry-min-run-beats", "min_run_beats", "beats",
     [](DP& p) -> ParamField { return &p.symmetry.min_run_beats; }, {0.0, 32.0},
     "With a beat grid, runs must also last this many beats (0 = off)"},
    {"contact-speed-hps", "contact_speed_hps", "body heights/s",
     [](DP& p) -> ParamField { return &p.footsteps.contact_speed_hps; }, {0.0, 10.0},
     "A foot slower than this is planted (0.15 h/s is about 0.25 m/s, above mocap jitter)"},
    {"release-speed-factor", "release_speed_factor", "times",
     [](DP& p) -> ParamField { return &p.footsteps.release_speed_factor; }, {1.0, 20.0},
     "Hysteresis: a planted foot stays planted until this many times the contact speed"},
    {"liftoff-accel-hps2", "liftoff_accel_hps2", "body heights/s^2",
     [](DP& p) -> ParamField { return &p.footsteps.liftoff_accel_hps2; }, {0.0, 1000.0},
     "A foot speeding up faster than this leaves the ground before the release speed (paper 4.3)"},
    {"floor-contact-height-h", "floor_contact_height_h", "body heights",
     [](DP& p) -> ParamField { return &p.footsteps.floor_contact_height_h; }, {0.0, 1.0},
     "Below this height over the floor a foot is in contact whatever its speed (about 3.5 cm)"},
    {"max-contact-height-h", "max_contact_height_h", "body heights",
     [](DP& p) -> ParamField { return &p.footsteps.max_contact_height_h; }, {0.0, 1.0},
     "Above this height over the floor a foot is not in contact however slow (about 8 cm)"},
    {"min-contact-s", "min_contact_s", "s", [](DP& p) -> ParamField { return &p.footsteps.min_contact_s; },
     {0.0, 5.0}, "Shorter contacts are jitter, not steps"},
    {"min-swing-s", "min_swing_s", "s", [](DP& p) -> ParamField { return &p.footsteps.min_swing_s; }, {0.0, 5.0},
     "Shorter swings are jitter inside one contact, not two steps"},
    {"motion-beat-smoothing-s", "motion_beat_smoothing_s", "s",
     [](DP& p) -> ParamField { return &p.motion_beats.smoothing_s; }, {0.0, 5.0},
     "Weight effort is smoothed over this window before its minima are found"},
    {"motion-beat-half-window-s", "motion_beat_half_window_s", "s",
     [](DP& p) -> ParamField { return &p.motion_beats.half_window_s; }, {0.0, 5.0},
     "A motion beat is the lowest weight effort this far either side (stops closer than 240 BPM are one)"},
    {"motion-beat-min-prominence-rad-s", "motion_beat_min_prominence_rad_s", "rad/s",
     [](DP& p) -> ParamField { return &p.motion_beats.min_prominence_rad_s; }, kZeroOrMore,
     "Weight effort must rise this much on both sides: a still body has minima everywhere in its noise"},
    {"feature-smoothing-s", "feature_smoothing_s", "s", [](DP& p) -> ParamField { return &p.features.smoothing_s; },
     {0.0, 1.0}, "Positions are averaged over this window before differentiating (markers jitter by millimetres)"},
    {"floor-quantile", "floor_quantile", "fraction", [](DP& p) -> ParamField { return &p.features.floor_quantile; },
     {0.0, 1.0}, "The floor is this quantile of the lowest foot point nearby, so a few glitched frames cannot sink it"},
    {"floor-window-s", "floor_window_s", "s", [](DP& p) -> ParamField { return &p.features.floor_window_s; },
     {0.0, 600.0}, "The floor is estimated over this distance either side, since capture floors are not level"},
};

const ParamTable<DP> kDetectorParamTable{
    "Motion detectors (`segment`, `report`, `plot`, `batch segments`, `inspect`)",
    "The symmetry, footstep and motion-beat detectors and the features they read "
    "(motion/include/choreoseg/motion/detectors.h, features.h). The `segment` JSON echoes them under "
    "`parameters.detectors`, `inspect` under `detectors.params`.",
    kDetectorParamRows};

}  // namespace

const ParamTable<motion::DetectorParams>& detector_param_table() { return kDetectorParamTable; }

void add_detector_param_options(CLI::App* cmd, motion::DetectorParams& p) {
    add_param_options(cmd, kDetectorParamTable, p);
}

nlohmann::json detector_params_json(const motion::DetectorParams& p) {
    return param_json(kDetectorParamTable, p);
}

}  // namespace choreoseg::cli
