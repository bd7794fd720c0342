// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/fusion/method.h"

namespace choreoseg::fusion {

const char* method_name(Method m) {
    switch (m) {
        case Method::Okada:
            return "okada";
        case Method::OkadaPaper:
            return "okada-paper";
        case Method::Beats8:
            return "beats8";
        case Method::Beats4:
            return "beats4";
        case Method::Symmetry:
            return "symmetry";
        case Method::Footsteps:
            return "footsteps";
        case Method::Shiratori:
            return "shiratori";
    }
    return "unknown";
}

const std::vector<Method>& all_methods() {
    static const std::vector<Method> methods{
        Method::Okada,    Method::OkadaPaper, Method::Beats8,   Method::Beats4,
        Method::Symmetry, Method::Footsteps,  Method::Shiratori};
    return methods;
}

std::optional<Method> parse_method(std::string_view name) {
    for (Method m : all_methods())
        if (name == method_name(m)) return m;
    return std::nullopt;
}

}  // namespace choreoseg::fusion
