// SPDX-License-Identifier: GPL-3.0-or-later
// The segmentation methods: the paper's (with and without our additions) and the baselines.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace choreoseg::fusion {

enum class Method {
    Okada,       // the paper's rules plus min_segment_beats (the default)
    OkadaPaper,  // sections 4.1-4.4 exactly
    Beats8,      // every 8-count start
    Beats4,      // every 4 beats (Kim et al. 2007, Fan et al. 2012)
    Symmetry,    // symmetry candidates alone, snapped (unsnappable ones dropped)
    Footsteps,   // footstep candidates alone, snapped, with the footstep-interval rule
    Shiratori,   // weight-effort minima snapped to beats (Shiratori et al. 2004)
};

// The table of methods: one entry each, in help order. Names, the --method values and the
// rules that refuse a tunable a method would ignore all read it.
struct MethodInfo {
    Method method;
    const char* name;        // the command-line spelling: "okada", "okada-paper", ...
    bool okada_additions;    // reads our additions' tunables (min_segment_beats, repetition, ...)
    bool footstep_rule;      // reads the footstep-interval rule's tunables
    bool snaps;              // snaps candidates to beats (snap_window_beats)
};
const std::vector<MethodInfo>& method_table();
const MethodInfo& method_info(Method m);

// The command-line spelling: "okada", "okada-paper", "beats8", ...
const char* method_name(Method m);
std::optional<Method> parse_method(std::string_view name);
const std::vector<Method>& all_methods();

}  // namespace choreoseg::fusion
