// SPDX-License-Identifier: GPL-3.0-or-later
#include "bar_phase_model.h"

#include "linear_weights.h"

namespace choreoseg::audio {

extern const char kShippedBarPhaseModel[];  // bar_phase_model_embedded.cpp (audio/CMakeLists.txt)

BarPhaseModel BarPhaseModel::shipped() { return from_text(kShippedBarPhaseModel, "<shipped bar-phase model>"); }

BarPhaseModel BarPhaseModel::from_file(const std::string& path) {
    return from_text(read_weights_file(path, "bar-phase model"), path);
}

BarPhaseModel BarPhaseModel::from_text(const std::string& text, const std::string& name) {
    const auto w = parse_linear_weights(text, name, "choreoseg-bar-phase", "1", kBarFeatureNames, "bar-phase model");
    BarPhaseModel m;
    m.name_ = w.name;
    for (std::size_t i = 0; i < kBarFeatureCount; ++i) m.w_[i] = w.weights[i];
    return m;
}

double BarPhaseModel::score(const BarFeatures& x) const {
    double s = 0;
    for (std::size_t i = 0; i < kBarFeatureCount; ++i) s += w_[i] * x[i];
    return s;
}

}  // namespace choreoseg::audio
