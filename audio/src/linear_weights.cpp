// SPDX-License-Identifier: GPL-3.0-or-later
#include "linear_weights.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "choreoseg/audio/analyze.h"

namespace choreoseg::audio {

std::string read_weights_file(const std::string& path, const std::string& what) {
    std::ifstream f(path);
    if (!f) throw DecodeError(path + ": cannot read the " + what);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

LinearWeights parse_linear_weights(const std::string& text, const std::string& source,
                                   std::string_view magic, std::string_view version,
                                   std::span<const std::string_view> feature_names, const std::string& what) {
    LinearWeights m;
    m.weights.assign(feature_names.size(), 0.0);
    std::vector<bool> seen(feature_names.size(), false);
    std::istringstream in(text);
    std::string line;
    int lineno = 0;
    bool header = false;
    auto fail = [&](const std::string& why) {
        throw DecodeError(source + ":" + std::to_string(lineno) + ": " + why);
    };
    while (std::getline(in, line)) {
        ++lineno;
        if (const auto h = line.find('#'); h != std::string::npos) line.erase(h);
        std::istringstream ls(line);
        std::string key, value, extra;
        if (!(ls >> key)) continue;
        if (!(ls >> value) || (ls >> extra)) fail("expected two fields");
        if (!header) {
            if (key != magic || value != version)
                fail("not a " + what + " (expected \"" + std::string(magic) + " " + std::string(version) + "\")");
            header = true;
            continue;
        }
        if (key == "name") {
            m.name = value;
            continue;
        }
        std::size_t i = 0;
        while (i < feature_names.size() && feature_names[i] != key) ++i;
        if (i == feature_names.size()) fail("unknown feature '" + key + "'");
        if (seen[i]) fail("feature '" + key + "' given twice");
        std::size_t used = 0;
        double w = 0;
        try {
            w = std::stod(value, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != value.size() || !std::isfinite(w)) fail("weight '" + value + "' is not a number");
        m.weights[i] = w;
        seen[i] = true;
    }
    if (!header) throw DecodeError(source + ": empty " + what);
    for (std::size_t i = 0; i < feature_names.size(); ++i)
        if (!seen[i]) throw DecodeError(source + ": feature '" + std::string(feature_names[i]) + "' missing");
    if (m.name.empty()) m.name = source;
    return m;
}

}  // namespace choreoseg::audio
