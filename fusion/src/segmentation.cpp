// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/fusion/segmentation.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace choreoseg::fusion {

std::optional<double> beat_position(const audio::BeatGrid& grid, double t) {
    const auto& b = grid.beats;
    if (b.size() < 2) return std::nullopt;
    if (t <= b.front()) return (t - b[0]) / (b[1] - b[0]);
    if (t >= b.back()) {
        const std::size_t n = b.size();
        return static_cast<double>(n - 1) + (t - b[n - 1]) / (b[n - 1] - b[n - 2]);
    }
    const auto i =
        static_cast<std::size_t>(std::upper_bound(b.begin(), b.end(), t) - b.begin()) - 1;
    return static_cast<double>(i) + (t - b[i]) / (b[i + 1] - b[i]);
}

namespace {
std::string source_list(const Boundary& b) {
    std::string s;
    for (BoundarySource src : b.sources) {
        if (!s.empty()) s += "+";
        s += source_name(src);
    }
    return s;
}
}  // namespace

std::vector<Segment> make_segments(const std::vector<Boundary>& boundaries,
                                   const Timeline& timeline, const audio::BeatGrid& grid) {
    std::vector<Segment> out;
    if (timeline.frame_count == 0) return out;
    const std::size_t last = timeline.frame_count - 1;
    struct Cut {
        std::size_t frame;
        double time_s;
        const Boundary* boundary;
    };
    std::vector<Cut> cuts{{0, 0.0, nullptr}};
    for (const Boundary& b : boundaries) {
        if (b.frame == 0) {
            cuts.front() = {0, b.time_s, &b};
        } else if (b.frame < last || (last == 0)) {
            cuts.push_back({b.frame, b.time_s, &b});
        }
    }
    for (std::size_t i = 0; i < cuts.size(); ++i) {
        Segment s;
        s.start_frame = cuts[i].frame;
        s.start_s = cuts[i].frame == 0 ? 0.0 : cuts[i].time_s;
        const bool final = i + 1 == cuts.size();
        s.end_frame = final ? last : cuts[i + 1].frame - 1;
        s.end_s = final ? timeline.duration_s() : cuts[i + 1].time_s;
        if (cuts[i].boundary) s.start_beat = cuts[i].boundary->beat;
        const auto p0 = beat_position(grid, s.start_s + timeline.offset_s);
        const auto p1 = beat_position(grid, s.end_s + timeline.offset_s);
        // Round to a hundredth of a beat: a frame at 40 fps is already ~0.05 beat at 120 bpm.
        if (p0 && p1) s.beats = std::round((*p1 - *p0) * 100.0) / 100.0;
        s.label = "segment " + std::to_string(i + 1);
        if (cuts[i].boundary) s.label += " (" + source_list(*cuts[i].boundary) + ")";
        out.push_back(std::move(s));
    }
    return out;
}

}  // namespace choreoseg::fusion
