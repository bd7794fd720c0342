// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/report_page_json.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "choreoseg/report_encoding.h"
#include "choreoseg/report_style.h"

namespace choreoseg::report {

namespace {
using nlohmann::json;

// Times are shown, not computed with: 0.1 ms is far below a video frame and keeps JSON short.
constexpr double kTimeSteps_per_s = 1e4;

// Dividing last makes the result the double nearest to the decimal (6.1, not 6.1000000000000005).
double rounded(double t) { return std::round(t * kTimeSteps_per_s) / kTimeSteps_per_s; }

json span_json(const TimeSpan& s) { return json::array({rounded(s.start_s), rounded(s.end_s)}); }

json series_json(const SampledSeries& s) {
    if (s.empty()) return nullptr;
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (double v : s.values) {
        if (!std::isfinite(v)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    if (!(lo <= hi)) lo = hi = 0.0;
    return {{"start_s", rounded(s.start_s)}, {"step_s", s.step_s}, {"count", s.values.size()},
            {"lo", lo}, {"hi", hi}, {"u16", uint16_base64(quantise_uint16(s.values, lo, hi))}};
}

json skeleton_json(const Skeleton& sk) {
    json j = {{"joints", sk.joint_names}, {"parents", sk.parents}, {"fps", sk.fps},
              {"frames", sk.frame_count}, {"units", sk.units}};
    // Bounds per axis, for the page's camera; the origin of the quantisation is their middle.
    std::array<double, 3> lo{}, hi{};
    lo.fill(std::numeric_limits<double>::infinity());
    hi.fill(-std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < sk.positions.size(); ++i) {
        const double v = sk.positions[i];
        lo[i % 3] = std::min(lo[i % 3], v);
        hi[i % 3] = std::max(hi[i % 3], v);
    }
    if (sk.positions.empty()) lo.fill(0.0), hi.fill(0.0);
    const double mid = (std::min({lo[0], lo[1], lo[2]}) + std::max({hi[0], hi[1], hi[2]})) / 2.0;
    const QuantisedInt16 q = quantise_int16(sk.positions, mid);
    j["min"] = lo;
    j["max"] = hi;
    j["origin"] = q.origin;
    j["scale"] = q.scale;
    j["i16"] = int16_base64(q.q);
    j["view"] = {{"front", sk.view.front}, {"side", sk.view.side}, {"from_body", sk.view.from_body}};
    j["sides"] = sk.sides;
    return j;
}

json truth_json(const TruthLane& t) {
    json times = json::array();
    for (double v : t.times_s) times.push_back(rounded(v));
    json tol = json::array();
    for (double v : t.tolerance_s) tol.push_back(rounded(v));
    return {{"times", times}, {"matched", t.matched}, {"predicted_matched", t.predicted_matched},
            {"tolerance_s", tol}, {"precision", t.precision}, {"recall", t.recall}, {"f1", t.f1},
            {"tolerance_label", t.tolerance_label}};
}
}  // namespace

json page_json(const ReportData& d) {
    json j;
    j["version"] = kPageDataVersion;
    j["title"] = d.title;
    j["method"] = d.method;
    j["audio"] = d.audio_src;
    j["duration_s"] = rounded(d.duration_s);
    j["offset_s"] = d.offset_s;
    j["bpm"] = d.bpm ? json(*d.bpm) : json(nullptr);
    j["meter"] = d.meter;
    j["envelope"] = series_json(d.envelope);
    j["novelty"] = series_json(d.novelty);

    json beats = json::array();
    for (double b : d.beats) beats.push_back(rounded(b));
    j["beats"] = beats;
    j["counts"] = d.counts;
    j["downbeats"] = d.downbeats;
    j["eight_counts"] = d.eight_counts;

    j["theta_dif"] = series_json(d.theta_dif_deg);
    j["symmetry_threshold_deg"] = d.symmetry_threshold_deg;
    json runs = json::array();
    for (const auto& r : d.symmetric_runs) runs.push_back(span_json(r));
    j["symmetric_runs"] = runs;

    json feet = json::array();
    for (const auto& f : d.feet) {
        json contacts = json::array();
        for (const auto& c : f.contacts) contacts.push_back(span_json(c));
        json touch = json::array();
        for (double t : f.touchdowns_s) touch.push_back(rounded(t));
        feet.push_back({{"foot", f.foot}, {"contacts", contacts}, {"touchdowns", touch}});
    }
    j["feet"] = feet;

    json boundaries = json::array();
    for (const auto& b : d.boundaries)
        boundaries.push_back({{"t", rounded(b.time_s)}, {"frame", b.frame},
                              {"beat", b.beat ? json(*b.beat) : json(nullptr)}, {"sources", b.sources}});
    j["boundaries"] = boundaries;
    json segments = json::array();
    for (const auto& s : d.segments)
        segments.push_back({{"start_s", rounded(s.start_s)}, {"end_s", rounded(s.end_s)},
                            {"start_frame", s.start_frame}, {"end_frame", s.end_frame},
                            {"beats", std::round(s.beats * 100.0) / 100.0}, {"label", s.label}});
    j["segments"] = segments;
    j["skeleton"] = skeleton_json(d.skeleton);
    j["truth"] = d.truth ? truth_json(*d.truth) : json(nullptr);

    json sources = json::object();
    for (const auto& s : source_styles()) sources[std::string(s.name)] = {{"label", s.label}, {"colour", s.colour}};
    j["sources"] = sources;
    j["colours"] = {{"envelope", kEnvelopeColour}, {"novelty", kNoveltyColour}, {"theta", kThetaColour},
                    {"symmetric", kSymmetricRunColour}, {"left", kLeftFootColour}, {"right", kRightFootColour},
                    {"match", kMatchColour}, {"miss", kMissColour}};
    return j;
}

}  // namespace choreoseg::report
