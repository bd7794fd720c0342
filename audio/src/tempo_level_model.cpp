// SPDX-License-Identifier: GPL-3.0-or-later
#include "tempo_level_model.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "choreoseg/audio/analyze.h"
#include "tempo_level_model_defaults.h"

namespace choreoseg::audio {

TempoLevelModel TempoLevelModel::shipped() {
    TempoLevelModel m;
    m.name_ = defaults::kTempoLevelModelName;
    m.w_ = defaults::kTempoLevelWeights;
    return m;
}

TempoLevelModel TempoLevelModel::from_file(const std::string& path) {
    std::ifstream f(path);
    if (!f) throw DecodeError(path + ": cannot read the tempo model");
    std::stringstream ss;
    ss << f.rdbuf();
    return from_text(ss.str(), path);
}

TempoLevelModel TempoLevelModel::from_text(const std::string& text, const std::string& name) {
    TempoLevelModel m;
    std::istringstream in(text);
    std::string line;
    int lineno = 0;
    bool header = false;
    std::array<bool, kTempoFeatureCount> seen{};
    auto fail = [&](const std::string& why) {
        throw DecodeError(name + ":" + std::to_string(lineno) + ": " + why);
    };
    while (std::getline(in, line)) {
        ++lineno;
        if (const auto h = line.find('#'); h != std::string::npos) line.erase(h);
        std::istringstream ls(line);
        std::string key, value, extra;
        if (!(ls >> key)) continue;
        if (!(ls >> value) || (ls >> extra)) fail("expected two fields");
        if (!header) {
            if (key != "choreoseg-tempo-level" || value != "1")
                fail("not a tempo model (expected \"choreoseg-tempo-level 1\")");
            header = true;
            continue;
        }
        if (key == "name") {
            m.name_ = value;
            continue;
        }
        std::size_t i = 0;
        while (i < kTempoFeatureCount && kTempoFeatureNames[i] != key) ++i;
        if (i == kTempoFeatureCount) fail("unknown feature '" + key + "'");
        if (seen[i]) fail("feature '" + key + "' given twice");
        std::size_t used = 0;
        double w = 0;
        try {
            w = std::stod(value, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != value.size() || !std::isfinite(w)) fail("weight '" + value + "' is not a number");
        m.w_[i] = w;
        seen[i] = true;
    }
    if (!header) throw DecodeError(name + ": empty tempo model");
    for (std::size_t i = 0; i < kTempoFeatureCount; ++i)
        if (!seen[i])
            throw DecodeError(name + ": feature '" + std::string(kTempoFeatureNames[i]) +
                              "' missing");
    if (m.name_.empty()) m.name_ = name;
    return m;
}

double TempoLevelModel::score(const TempoFeatures& x) const {
    double s = 0;
    for (std::size_t i = 0; i < kTempoFeatureCount; ++i) s += w_[i] * x[i];
    return s;
}

}  // namespace choreoseg::audio
