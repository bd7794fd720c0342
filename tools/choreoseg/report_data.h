// SPDX-License-Identifier: GPL-3.0-or-later
// What the report and the plot draw: the results of one segmentation run, flattened into
// plain values on the audio clock. The HTML and SVG writers read only this, so they can be
// tested on hand-built data and filled from the real pipeline by report_builder.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace choreoseg::report {

// A signal sampled every step_s seconds from start_s (audio time).
struct SampledSeries {
    double start_s = 0.0;
    double step_s = 0.0;
    std::vector<double> values;

    bool empty() const { return values.empty() || step_s <= 0.0; }
};

struct TimeSpan {
    double start_s = 0.0;
    double end_s = 0.0;
};

// One foot's ground contacts and the touch-down candidates the footstep detector emitted.
struct FootLane {
    std::string foot;  // "left" or "right"
    std::vector<TimeSpan> contacts;
    std::vector<double> touchdowns_s;
};

struct ReportBoundary {
    double time_s = 0.0;  // audio time
    std::size_t frame = 0;
    std::optional<std::size_t> beat;   // index into ReportData::beats
    std::vector<std::string> sources;  // JSON spelling: "eight_count", "symmetry", ...
};

struct ReportSegment {
    double start_s = 0.0;  // audio time
    double end_s = 0.0;
    std::size_t start_frame = 0;
    std::size_t end_frame = 0;
    double beats = 0.0;
    std::string label;
};

// World positions of every joint per frame, already turned Y-up (x right, y up, z toward
// the viewer of the front view). Frame i plays at audio time offset_s + i / fps.
// Unit horizontal vectors of the y-up frame the page draws in: a joint's screen x in a figure
// view is the dot product of its position with that view's vector (report_view.h).
struct ViewAxes {
    // The defaults are the BVH convention (the dancer faces +Z, their left is +X).
    std::array<double, 3> front{1.0, 0.0, 0.0};  // towards the dancer's left
    std::array<double, 3> side{0.0, 0.0, -1.0};  // backwards: the dancer faces screen left
    bool from_body = false;                      // false: the defaults, no facing could be read
};

struct Skeleton {
    std::vector<std::string> joint_names;
    std::vector<int> parents;  // -1 for a root; empty when the layout has no hierarchy
    double fps = 30.0;
    std::size_t frame_count = 0;
    std::vector<float> positions;  // frame-major: (frame * joints + joint) * 3 + axis
    std::string units = "unknown";
    ViewAxes view;
    std::string sides;  // 'L', 'R' or 'C' per joint, from the body map (report_joint_sides.h)

    std::size_t joint_count() const { return joint_names.size(); }
};

// The ground truth, matched one to one against the predicted boundaries.
struct TruthLane {
    std::vector<double> times_s;          // audio time
    std::vector<bool> matched;            // per truth boundary
    std::vector<bool> predicted_matched;  // per ReportData::boundaries entry
    std::vector<double> tolerance_s;      // per truth boundary, the half-width that counted
    double precision = 0.0;
    double recall = 0.0;
    double f1 = 0.0;
    std::string tolerance_label;  // e.g. "±0.5 beat"
};

struct ReportData {
    std::string title;
    std::string method;
    std::string audio_src;  // relative URL or data: URI; empty when there is no soundtrack
    double duration_s = 0.0;  // length of the audio clock shown
    double offset_s = 0.0;    // audio time of mocap frame 0
    std::optional<double> bpm;
    int meter = 4;

    SampledSeries envelope;  // waveform envelope, 0..1
    SampledSeries novelty;   // onset novelty, 0..1

    std::vector<double> beats;               // audio time
    std::vector<int> counts;                 // per beat, its count 1..8 within the 8-count
    std::vector<std::size_t> downbeats;      // indices into beats
    std::vector<std::size_t> eight_counts;   // indices into beats

    SampledSeries theta_dif_deg;  // |theta_R - theta_L| of the elbow angles, per frame
    double symmetry_threshold_deg = 0.0;
    std::vector<TimeSpan> symmetric_runs;

    std::vector<FootLane> feet;
    std::vector<ReportBoundary> boundaries;
    std::vector<ReportSegment> segments;
    Skeleton skeleton;
    std::optional<TruthLane> truth;
};

// Count 1..8 of each beat within its 8-count: the k-th beat after an 8-count start is k+1
// (wrapping after 8); beats before the first start count back from it, so the beat just
// before is 8. Without 8-count starts the counts run 1..8 from the first beat.
std::vector<int> eight_count_numbers(std::size_t beat_count, const std::vector<std::size_t>& eight_counts);

}  // namespace choreoseg::report
