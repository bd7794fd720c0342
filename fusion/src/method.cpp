// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/fusion/method.h"

#include <stdexcept>

#include "method_runs.h"

namespace choreoseg::fusion {

const std::vector<MethodInfo>& method_table() {
    // okada-paper is okada's implementation on the paper's values, so it reads none of our
    // additions' tunables.
    static const std::vector<MethodInfo> table{
        // method, name, run, paper_values, okada_additions, footstep_rule, snaps
        {Method::Okada, "okada", run_okada, false, true, true, true},
        {Method::OkadaPaper, "okada-paper", run_okada, true, false, true, true},
        {Method::Beats8, "beats8", run_beats8, false, false, false, false},
        {Method::Beats4, "beats4", run_beats4, false, false, false, false},
        {Method::Symmetry, "symmetry", run_symmetry, false, false, false, true},
        {Method::Footsteps, "footsteps", run_footsteps, false, false, true, true},
        {Method::Shiratori, "shiratori", run_shiratori, false, false, false, true},
    };
    return table;
}

const MethodInfo& method_info(Method m) {
    for (const auto& i : method_table())
        if (i.method == m) return i;
    throw std::logic_error("a method missing from the method table");
}

const char* method_name(Method m) { return method_info(m).name; }

const std::vector<Method>& all_methods() {
    static const std::vector<Method> methods = [] {
        std::vector<Method> out;
        for (const auto& i : method_table()) out.push_back(i.method);
        return out;
    }();
    return methods;
}

std::optional<Method> parse_method(std::string_view name) {
    for (const auto& i : method_table())
        if (name == i.name) return i.method;
    return std::nullopt;
}

}  // namespace choreoseg::fusion
