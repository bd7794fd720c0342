// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/fusion/boundary_model.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "boundary_model_defaults.h"

namespace choreoseg::fusion {

namespace {
// A model file is a few hundred bytes; anything much larger is not one.
constexpr std::size_t kMaxModelFileBytes = 1 << 20;
// Bisection steps for --boundaries: the probabilities need no finer threshold than 2^-40.
constexpr int kThresholdBisectionSteps = 40;
// Snapped candidates are whole beats apart; this keeps "exactly min_segment_beats" legal.
constexpr double kBeatEpsilon = 1e-6;

double number(const nlohmann::json& j, const char* key, const std::string& path) {
    if (!j.contains(key) || !j[key].is_number())
        throw std::invalid_argument(path + ": boundary model needs a number \"" + std::string(key) + "\"");
    return j[key].get<double>();
}

// The whole-take decoder's settings of a model file (boundary_model.h, read_boundary_model).
void read_sequence_prior(const nlohmann::json& j, const std::string& path, BoundaryModel& m) {
    if (!j["decoder"].is_string() || (j["decoder"] != "whole_take" && j["decoder"] != "left_to_right"))
        throw std::invalid_argument(path + ": boundary model \"decoder\" must be \"whole_take\" or \"left_to_right\"");
    m.whole_take = j["decoder"] == "whole_take";
    if (!m.whole_take) return;
    m.sequence.weight = number(j, "length_prior_weight", path);
    if (!j.contains("length_log_prior") || !j["length_log_prior"].is_object())
        throw std::invalid_argument(path + ": a whole_take boundary model needs an object \"length_log_prior\"");
    for (const auto& [key, rows] : j["length_log_prior"].items()) {
        const int meter = key == "3" ? 3 : key == "4" ? 4 : 0;
        if (!meter) throw std::invalid_argument(path + ": length_log_prior is given per meter, \"3\" or \"4\"");
        if (!rows.is_array() || rows.size() != kEightCountHalfBars)
            throw std::invalid_argument(path + ": length_log_prior \"" + key + "\" needs " +
                                        std::to_string(kEightCountHalfBars) + " rows");
        UnitLengthLogPrior& lp = m.sequence.by_meter[meter];
        for (std::size_t r = 0; r < kEightCountHalfBars; ++r) {
            if (!rows[r].is_array() || rows[r].size() != kMaxUnitHalfBars + 1)
                throw std::invalid_argument(path + ": length_log_prior \"" + key + "\" rows need " +
                                            std::to_string(kMaxUnitHalfBars + 1) + " numbers");
            for (std::size_t k = 0; k <= kMaxUnitHalfBars; ++k) {
                if (!rows[r][k].is_number())
                    throw std::invalid_argument(path + ": length_log_prior holds a non-number");
                lp[r][k] = rows[r][k].get<double>();
            }
        }
    }
}

// Decides with a fixed threshold; returns how many were accepted.
std::size_t decide_at(std::vector<BoundaryCandidate>& c, const BoundaryModel& m, double threshold,
                      const DecisionOptions& o) {
    if (m.whole_take) {
        decide_whole_take(c, m, m.sequence, {threshold, o.min_segment_beats, o.meter, o.eight_count_origin});
        return static_cast<std::size_t>(std::count_if(c.begin(), c.end(), [](const BoundaryCandidate& x) { return x.accepted; }));
    }
    const double meter = static_cast<double>(std::max(1, o.meter));
    std::size_t accepted = 0;
    double last = -kNoPreviousBoundaryBeats;
    bool any = false;
    for (BoundaryCandidate& x : c) {
        const double gap = any ? static_cast<double>(x.beat) - last : kNoPreviousBoundaryBeats;
        x.beats_since_boundary = gap;
        x.probability = boundary_probability(m, x.features, gap / meter);
        x.accepted = x.probability >= threshold && gap >= o.min_segment_beats - kBeatEpsilon;
        if (x.accepted) {
            last = static_cast<double>(x.beat);
            any = true;
            ++accepted;
        }
    }
    return accepted;
}
}  // namespace

const BoundaryModel& default_boundary_model() {
    static const BoundaryModel m = [] {
        BoundaryModel d;
        d.name = defaults::kBoundaryModelName;
        d.bias = defaults::kBias;
        for (std::size_t i = 0; i < kBoundaryFeatureCount; ++i) d.weights[i] = defaults::kWeights[i];
        d.long_gap_weight = defaults::kLongGapWeight;
        d.short_gap_weight = defaults::kShortGapWeight;
        d.threshold = defaults::kThreshold;
        return d;
    }();
    return m;
}

BoundaryModel read_boundary_model(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::invalid_argument(path + ": cannot read the boundary model");
    std::string text;
    text.resize(kMaxModelFileBytes + 1);
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxModelFileBytes) throw std::invalid_argument(path + ": too large for a boundary model");
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (!j.is_object()) throw std::invalid_argument(path + ": not a JSON object (boundary model)");
    BoundaryModel m;
    m.name = j.contains("name") && j["name"].is_string() ? j["name"].get<std::string>() : path;
    m.bias = number(j, "bias", path);
    m.long_gap_weight = number(j, "long_gap", path);
    m.short_gap_weight = number(j, "short_gap", path);
    m.threshold = number(j, "threshold", path);
    if (!j.contains("weights") || !j["weights"].is_object())
        throw std::invalid_argument(path + ": boundary model needs an object \"weights\"");
    const auto& names = boundary_feature_names();
    for (std::size_t i = 0; i < kBoundaryFeatureCount; ++i)
        m.weights[i] = number(j["weights"], std::string(names[i]).c_str(), path);
    if (j["weights"].size() != kBoundaryFeatureCount)
        throw std::invalid_argument(path + ": boundary model names a feature this program does not compute");
    if (j.contains("decoder")) read_sequence_prior(j, path, m);
    return m;
}

double boundary_probability(const BoundaryModel& m, const BoundaryFeatures& x, double gap) {
    double z = m.bias;
    for (std::size_t i = 0; i < kBoundaryFeatureCount; ++i) z += m.weights[i] * x[i];
    if (gap >= kLongGapBars) z += m.long_gap_weight;
    if (gap < kShortGapBars) z += m.short_gap_weight;
    return 1.0 / (1.0 + std::exp(-z));
}

void decide_boundaries(std::vector<BoundaryCandidate>& c, const BoundaryModel& m, const DecisionOptions& o) {
    if (o.boundaries <= 0) {
        decide_at(c, m, o.min_confidence >= 0.0 ? o.min_confidence : m.threshold, o);
        return;
    }
    // More boundaries for a lower threshold (not strictly: the gaps change the probabilities),
    // so bisect for the highest threshold that yields at least N, or the closest count.
    const auto want = static_cast<std::size_t>(o.boundaries);
    double lo = 0.0, hi = 1.0;
    for (int k = 0; k < kThresholdBisectionSteps; ++k) {
        const double mid = 0.5 * (lo + hi);
        if (decide_at(c, m, mid, o) >= want) lo = mid;
        else hi = mid;
    }
    decide_at(c, m, lo, o);
}

}  // namespace choreoseg::fusion
