// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/report_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "choreoseg/report_html.h"
#include "choreoseg/report_style.h"

namespace choreoseg::report {

namespace {
// Layout, in pixels: a gutter for the lane names, then the lanes top to bottom.
constexpr double kGutter_px = 118.0;
constexpr double kRight_px = 14.0;
constexpr double kTitle_px = 44.0;
constexpr double kAxis_px = 20.0;
constexpr double kSegments_px = 28.0;
constexpr double kBeats_px = 32.0;
constexpr double kAudio_px = 50.0;
constexpr double kArms_px = 50.0;
constexpr double kFoot_px = 16.0;
constexpr double kTruth_px = 26.0;
constexpr double kBottom_px = 8.0;
// Count numbers need this much room per beat to stay readable.
constexpr double kMinCountSpacing_px = 12.0;

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
}

std::string str(std::string_view s) { return std::string(s); }

struct Frame {
    double t0, t1, x0, w;
    double x(double t) const { return x0 + (t - t0) / (t1 - t0) * w; }
    double t(double x_px) const { return t0 + (x_px - x0) / w * (t1 - t0); }
    bool visible(double t, double pad = 0.0) const { return t >= t0 - pad && t <= t1 + pad; }
};

struct LaneBox {
    double y, h;
};

// Per-pixel maximum and minimum of a series inside the window, as polyline points.
std::string curve(const SampledSeries& s, const Frame& f, LaneBox box, double lo, double hi) {
    std::string pts;
    const double span = hi > lo ? hi - lo : 1.0;
    auto y_of = [&](double v) { return box.y + box.h - (std::clamp(v, lo, hi) - lo) / span * box.h; };
    const auto n = s.values.size();
    auto index_at = [&](double t) {
        return static_cast<long>(std::floor((t - s.start_s) / s.step_s));
    };
    const long i_begin = std::max(0L, index_at(f.t0) - 1);
    const long i_end = std::min(static_cast<long>(n) - 1, index_at(f.t1) + 1);
    if (i_end < i_begin) return pts;
    if (static_cast<double>(i_end - i_begin) <= 2.0 * f.w) {
        for (long i = i_begin; i <= i_end; ++i)
            pts += num(f.x(s.start_s + static_cast<double>(i) * s.step_s)) + "," + num(y_of(s.values[static_cast<std::size_t>(i)])) + " ";
        return pts;
    }
    long i = i_begin;
    for (int px = 0; px < static_cast<int>(f.w) && i <= i_end; ++px) {
        const double t_end = f.t(f.x0 + px + 1);
        double mn = INFINITY, mx = -INFINITY;
        while (i <= i_end && s.start_s + static_cast<double>(i) * s.step_s < t_end) {
            mn = std::min(mn, s.values[static_cast<std::size_t>(i)]);
            mx = std::max(mx, s.values[static_cast<std::size_t>(i)]);
            ++i;
        }
        if (!std::isfinite(mn)) continue;
        const double x = f.x0 + px + 0.5;
        pts += num(x) + "," + num(y_of(mx)) + " " + num(x) + "," + num(y_of(mn)) + " ";
    }
    return pts;
}

// The waveform envelope mirrored about the lane's middle, as one filled path.
std::string envelope_path(const SampledSeries& s, const Frame& f, LaneBox box) {
    const double mid = box.y + box.h / 2.0, half = box.h / 2.0 - 2.0;
    std::vector<double> peak(static_cast<std::size_t>(f.w) + 1, 0.0);
    for (std::size_t i = 0; i < s.values.size(); ++i) {
        const double t = s.start_s + static_cast<double>(i) * s.step_s;
        if (!f.visible(t)) continue;
        const auto px = static_cast<std::size_t>(std::clamp(f.x(t) - f.x0, 0.0, f.w));
        peak[px] = std::max(peak[px], s.values[i]);
    }
    std::string top = "M", bottom;
    for (std::size_t px = 0; px < peak.size(); ++px) {
        const double x = f.x0 + static_cast<double>(px);
        top += (px ? " L" : "") + num(x) + "," + num(mid - peak[px] * half);
    }
    for (std::size_t k = peak.size(); k-- > 0;) {
        const double x = f.x0 + static_cast<double>(k);
        bottom += " L" + num(x) + "," + num(mid + peak[k] * half);
    }
    return top + bottom + "Z";
}

std::string fmt_time(double t) {
    char buf[32];
    const int m = static_cast<int>(t / 60.0);
    const double s = t - 60.0 * m;
    if (m > 0) std::snprintf(buf, sizeof buf, "%d:%04.1f", m, s);
    else std::snprintf(buf, sizeof buf, "%.1f s", s);
    return buf;
}

double nice_step(double span_s, double width_px) {
    const double target = span_s / std::max(1.0, width_px / 90.0);
    for (double s : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 15.0, 30.0, 60.0, 120.0, 300.0})
        if (s >= target) return s;
    return 600.0;
}
}  // namespace

std::string render_timeline_svg(const ReportData& d, const SvgOptions& o) {
    const double width = o.width_px;
    Frame f{o.from_s.value_or(0.0), o.to_s.value_or(std::max(d.duration_s, 0.001)), kGutter_px,
            width - kGutter_px - kRight_px};
    if (f.t1 <= f.t0) f.t1 = f.t0 + 1.0;

    double y = kTitle_px;
    auto take = [&](double h) { LaneBox b{y, h}; y += h; return b; };
    const LaneBox axis = take(kAxis_px), segs = take(kSegments_px), beats = take(kBeats_px);
    const bool has_audio = !d.envelope.empty() || !d.novelty.empty();
    const LaneBox aud = has_audio ? take(kAudio_px) : LaneBox{y, 0};
    const bool has_arms = !d.theta_dif_deg.empty();
    const LaneBox arms = has_arms ? take(kArms_px) : LaneBox{y, 0};
    std::vector<LaneBox> feet;
    for (std::size_t i = 0; i < d.feet.size(); ++i) feet.push_back(take(kFoot_px));
    const LaneBox truth = d.truth ? take(kTruth_px) : LaneBox{y, 0};
    const double height = y + kBottom_px;

    std::string s;
    s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width) + "\" height=\"" + num(height) +
         "\" viewBox=\"0 0 " + num(width) + " " + num(height) +
         "\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"11\">\n";
    s += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
    s += "<defs><clipPath id=\"plot\"><rect x=\"" + num(f.x0) + "\" y=\"0\" width=\"" + num(f.w) + "\" height=\"" +
         num(height) + "\"/></clipPath></defs>\n";

    // Title, summary, legend.
    std::string summary = d.method.empty() ? "" : "method " + d.method;
    if (d.bpm) summary += (summary.empty() ? "" : " · ") + num(*d.bpm) + " BPM";
    summary += " · " + std::to_string(d.boundaries.size()) + " boundaries";
    if (d.truth) {
        char buf[96];
        std::snprintf(buf, sizeof buf, " · P %.2f R %.2f F1 %.2f (%s)", d.truth->precision, d.truth->recall, d.truth->f1,
                      d.truth->tolerance_label.c_str());
        summary += buf;
    }
    s += "<text x=\"10\" y=\"18\" font-size=\"15\" font-weight=\"bold\" fill=\"#1d232b\">" + html_escape(d.title) + "</text>\n";
    s += "<text x=\"10\" y=\"35\" fill=\"#66707c\">" + html_escape(summary) + "</text>\n";
    std::set<std::string> used;
    for (const auto& b : d.boundaries) used.insert(b.sources.begin(), b.sources.end());
    double lx = width - kRight_px;
    std::vector<SourceStyle> legend;
    for (const auto& st : source_styles())
        if (used.count(std::string(st.name))) legend.push_back(st);
    for (const auto& name : used)
        if (std::none_of(legend.begin(), legend.end(), [&](const SourceStyle& st) { return st.name == name; }))
            legend.push_back(source_style(name));
    for (auto it = legend.rbegin(); it != legend.rend(); ++it) {
        lx -= 7.0 * static_cast<double>(it->label.size()) + 22.0;
        s += "<rect x=\"" + num(lx) + "\" y=\"10\" width=\"10\" height=\"10\" rx=\"2\" fill=\"" + str(it->colour) + "\"/>";
        s += "<text x=\"" + num(lx + 14) + "\" y=\"19\" fill=\"#66707c\">" + html_escape(std::string(it->label)) + "</text>\n";
    }

    // Lane backgrounds and names.
    auto lane_bg = [&](LaneBox b, const std::string& name, bool alt) {
        if (b.h <= 0) return;
        s += "<rect x=\"" + num(f.x0) + "\" y=\"" + num(b.y) + "\" width=\"" + num(f.w) + "\" height=\"" + num(b.h) +
             "\" fill=\"" + (alt ? "#fbfbfc" : "#f3f5f7") + "\"/>";
        s += "<text x=\"8\" y=\"" + num(b.y + b.h / 2 + 4) + "\" fill=\"#66707c\">" + html_escape(name) + "</text>\n";
    };
    lane_bg(segs, "segments", false);
    lane_bg(beats, "beats · counts", true);
    if (has_audio) lane_bg(aud, "audio · onsets", false);
    if (has_arms) lane_bg(arms, "elbow Δθ (°)", true);
    for (std::size_t i = 0; i < feet.size(); ++i) lane_bg(feet[i], d.feet[i].foot + " foot", i % 2 == 0);
    if (d.truth) lane_bg(truth, "truth", true);

    s += "<g clip-path=\"url(#plot)\">\n";
    // Axis.
    const double step = nice_step(f.t1 - f.t0, f.w);
    for (double t = std::ceil(f.t0 / step) * step; t <= f.t1 + 1e-9; t += step) {
        const double x = f.x(t);
        s += "<line x1=\"" + num(x) + "\" x2=\"" + num(x) + "\" y1=\"" + num(axis.y + 14) + "\" y2=\"" + num(axis.y + 20) +
             "\" stroke=\"#9aa3ad\"/><text x=\"" + num(x + 3) + "\" y=\"" + num(axis.y + 12) +
             "\" font-size=\"10\" fill=\"#66707c\">" + fmt_time(t) + "</text>\n";
    }
    // Symmetric runs.
    if (has_arms)
        for (const auto& r : d.symmetric_runs) {
            if (r.end_s < f.t0 || r.start_s > f.t1) continue;
            s += "<rect x=\"" + num(f.x(r.start_s)) + "\" y=\"" + num(arms.y) + "\" width=\"" +
                 num(std::max(1.0, f.x(r.end_s) - f.x(r.start_s))) + "\" height=\"" + num(arms.h) + "\" fill=\"" +
                 str(kSymmetricRunColour) + "\"/>\n";
        }
    // Segments.
    for (std::size_t i = 0; i < d.segments.size(); ++i) {
        const auto& g = d.segments[i];
        if (g.end_s < f.t0 || g.start_s > f.t1) continue;
        const double x0 = f.x(g.start_s), x1 = f.x(g.end_s);
        s += "<rect class=\"segment\" x=\"" + num(x0) + "\" y=\"" + num(segs.y + 3) + "\" width=\"" +
             num(std::max(1.0, x1 - x0)) + "\" height=\"" + num(segs.h - 6) + "\" rx=\"3\" fill=\"" +
             (i % 2 ? "#dbe7f3" : "#c7daee") + "\" stroke=\"#ffffff\"/>";
        if (x1 - x0 > 24)
            s += "<text x=\"" + num(x0 + 4) + "\" y=\"" + num(segs.y + segs.h / 2 + 4) + "\" fill=\"#25303b\">" +
                 std::to_string(i + 1) + "</text>";
        s += "\n";
    }
    // Audio.
    if (!d.envelope.empty())
        s += "<path d=\"" + envelope_path(d.envelope, f, aud) + "\" fill=\"" + str(kEnvelopeColour) + "\" opacity=\"0.55\"/>\n";
    if (!d.novelty.empty()) {
        double hi = 0.0;
        for (double v : d.novelty.values) hi = std::max(hi, v);
        s += "<polyline points=\"" + curve(d.novelty, f, {aud.y + 2, aud.h - 4}, 0.0, hi) + "\" fill=\"none\" stroke=\"" +
             str(kNoveltyColour) + "\" stroke-width=\"0.8\"/>\n";
    }
    // Arms.
    if (has_arms) {
        double hi = std::max(1.0, 2.0 * d.symmetry_threshold_deg);
        for (double v : d.theta_dif_deg.values)
            if (std::isfinite(v)) hi = std::max(hi, v);
        const LaneBox inner{arms.y + 3, arms.h - 6};
        s += "<polyline points=\"" + curve(d.theta_dif_deg, f, inner, 0.0, hi) + "\" fill=\"none\" stroke=\"" +
             str(kThetaColour) + "\" stroke-width=\"1\"/>\n";
        const double ty = inner.y + inner.h * (1.0 - d.symmetry_threshold_deg / hi);
        s += "<line x1=\"" + num(f.x0) + "\" x2=\"" + num(f.x0 + f.w) + "\" y1=\"" + num(ty) + "\" y2=\"" + num(ty) +
             "\" stroke=\"" + str(kThetaColour) + "\" stroke-dasharray=\"4 3\"/>\n";
    }
    // Feet.
    for (std::size_t i = 0; i < d.feet.size(); ++i) {
        const auto& lane = d.feet[i];
        const LaneBox b = feet[i];
        const std::string colour = str(lane.foot == "left" ? kLeftFootColour : kRightFootColour);
        for (const auto& c : lane.contacts) {
            if (c.end_s < f.t0 || c.start_s > f.t1) continue;
            s += "<rect x=\"" + num(f.x(c.start_s)) + "\" y=\"" + num(b.y + 4) + "\" width=\"" +
                 num(std::max(1.0, f.x(c.end_s) - f.x(c.start_s))) + "\" height=\"" + num(b.h - 8) + "\" fill=\"" +
                 colour + "\" opacity=\"0.45\"/>";
        }
        for (double t : lane.touchdowns_s) {
            if (!f.visible(t)) continue;
            const double x = f.x(t);
            s += "<path d=\"M" + num(x - 3.5) + "," + num(b.y + 2) + " L" + num(x + 3.5) + "," + num(b.y + 2) + " L" +
                 num(x) + "," + num(b.y + b.h - 3) + "Z\" fill=\"" + colour + "\"/>";
        }
        s += "\n";
    }
    // Beats, downbeats, 8-count starts, counts.
    const std::set<std::size_t> downs(d.downbeats.begin(), d.downbeats.end());
    const std::set<std::size_t> eights(d.eight_counts.begin(), d.eight_counts.end());
    const double beat_px = d.beats.size() > 1 ? f.w * (d.beats.back() - d.beats.front()) /
                                                    static_cast<double>(d.beats.size() - 1) / (f.t1 - f.t0)
                                              : 0.0;
    for (std::size_t i = 0; i < d.beats.size(); ++i) {
        if (!f.visible(d.beats[i])) continue;
        const double x = f.x(d.beats[i]);
        if (eights.count(i))
            s += "<line x1=\"" + num(x) + "\" x2=\"" + num(x) + "\" y1=\"" + num(beats.y) + "\" y2=\"" + num(beats.y + beats.h) +
                 "\" stroke=\"#0b4f80\" stroke-width=\"2\"/>";
        else {
            const bool down = downs.count(i) > 0;
            s += "<line x1=\"" + num(x) + "\" x2=\"" + num(x) + "\" y1=\"" + num(beats.y + (down ? 6 : 13)) + "\" y2=\"" +
                 num(beats.y + beats.h - 12) + "\" stroke=\"" + (down ? "#4a5562" : "#9aa3ad") + "\"/>";
        }
        if (beat_px >= kMinCountSpacing_px && i < d.counts.size())
            s += "<text x=\"" + num(x) + "\" y=\"" + num(beats.y + beats.h - 2) + "\" font-size=\"9\" text-anchor=\"middle\" fill=\"" +
                 (d.counts[i] == 1 ? "#0b4f80\" font-weight=\"bold" : "#4a5562") + "\">" + std::to_string(d.counts[i]) + "</text>";
    }
    s += "\n";
    // Truth.
    if (d.truth) {
        const auto& tr = *d.truth;
        for (std::size_t i = 0; i < tr.times_s.size(); ++i) {
            if (!f.visible(tr.times_s[i])) continue;
            const double x = f.x(tr.times_s[i]);
            const std::string colour = str(tr.matched[i] ? kMatchColour : kMissColour);
            const double hh = truth.h / 2 - 4;
            s += "<path class=\"truth\" d=\"M" + num(x) + "," + num(truth.y + 4) + " l4.5," + num(hh) + " l-4.5," + num(hh) +
                 " l-4.5," + num(-hh) + "Z\" fill=\"" + colour + "\"/>";
        }
        for (std::size_t i = 0; i < d.boundaries.size() && i < tr.predicted_matched.size(); ++i) {
            if (tr.predicted_matched[i] || !f.visible(d.boundaries[i].time_s)) continue;
            const double x = f.x(d.boundaries[i].time_s), yc = truth.y + truth.h / 2;
            s += "<path d=\"M" + num(x - 3.5) + "," + num(yc - 3.5) + " L" + num(x + 3.5) + "," + num(yc + 3.5) + " M" +
                 num(x - 3.5) + "," + num(yc + 3.5) + " L" + num(x + 3.5) + "," + num(yc - 3.5) + "\" stroke=\"" +
                 str(kMissColour) + "\" stroke-width=\"1.8\"/>";
        }
        s += "\n";
    }
    // Boundaries over every lane, one dot per source at the top.
    for (const auto& b : d.boundaries) {
        if (!f.visible(b.time_s)) continue;
        const double x = f.x(b.time_s);
        const auto first = source_style(b.sources.empty() ? "" : b.sources.front());
        s += "<g class=\"boundary\"><line x1=\"" + num(x) + "\" x2=\"" + num(x) + "\" y1=\"" + num(segs.y) + "\" y2=\"" +
             num(height - kBottom_px) + "\" stroke=\"" + str(first.colour) + "\" stroke-width=\"1.4\" opacity=\"0.85\"/>";
        for (std::size_t k = 0; k < b.sources.size(); ++k)
            s += "<circle cx=\"" + num(x) + "\" cy=\"" + num(segs.y + 4 + 7.0 * static_cast<double>(k)) +
                 "\" r=\"3\" fill=\"" + str(source_style(b.sources[k]).colour) + "\" stroke=\"#ffffff\" stroke-width=\"0.8\"/>";
        s += "</g>\n";
    }
    s += "</g>\n</svg>\n";
    return s;
}

}  // namespace choreoseg::report
