// SPDX-License-Identifier: GPL-3.0-or-later
#include "tempo_level_model.h"

#include "linear_weights.h"
#include "tempo_level_model_defaults.h"

namespace choreoseg::audio {

TempoLevelModel TempoLevelModel::shipped() {
    TempoLevelModel m;
    m.name_ = defaults::kTempoLevelModelName;
    m.w_ = defaults::kTempoLevelWeights;
    return m;
}

TempoLevelModel TempoLevelModel::from_file(const std::string& path) {
    return from_text(read_weights_file(path, "tempo model"), path);
}

TempoLevelModel TempoLevelModel::from_text(const std::string& text, const std::string& name) {
    const auto w = parse_linear_weights(text, name, "choreoseg-tempo-level", "1", kTempoFeatureNames, "tempo model");
    TempoLevelModel m;
    m.name_ = w.name;
    for (std::size_t i = 0; i < kTempoFeatureCount; ++i) m.w_[i] = w.weights[i];
    return m;
}

double TempoLevelModel::score(const TempoFeatures& x) const {
    double s = 0;
    for (std::size_t i = 0; i < kTempoFeatureCount; ++i) s += w_[i] * x[i];
    return s;
}

}  // namespace choreoseg::audio
