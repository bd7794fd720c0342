// SPDX-License-Identifier: GPL-3.0-or-later
// Writes a report page from hand-built data (no pipeline involved), with a click-track WAV
// beside it and the expectations the browser test checks: report_fixture OUT_DIR.
// It lets the page be tested in a browser independently of the segmentation modules.
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "choreoseg/report_data.h"
#include "choreoseg/report_html.h"

namespace {
using namespace choreoseg::report;

constexpr double kBpm = 120.0;
constexpr double kFirstBeat_s = 0.5;
constexpr int kBeats = 48;
constexpr double kFps = 30.0;
constexpr int kSampleRate = 22050;

// A 15-joint figure: pelvis root, spine, head; arms and legs of two bones each plus hands/feet.
struct JointDef {
    const char* name;
    int parent;
    double x, y, z;  // rest offset from the parent (metres, Y up)
};
constexpr JointDef kJoints[] = {
    {"Hips", -1, 0, 1.0, 0},          {"Chest", 0, 0, 0.3, 0},         {"Head", 1, 0, 0.35, 0},
    {"LeftShoulder", 1, 0.2, 0.2, 0}, {"LeftElbow", 3, 0.28, 0, 0},     {"LeftHand", 4, 0.25, 0, 0},
    {"RightShoulder", 1, -0.2, 0.2, 0}, {"RightElbow", 6, -0.28, 0, 0}, {"RightHand", 7, -0.25, 0, 0},
    {"LeftHip", 0, 0.1, 0, 0},        {"LeftKnee", 9, 0, -0.45, 0},     {"LeftFoot", 10, 0, -0.45, 0.05},
    {"RightHip", 0, -0.1, 0, 0},      {"RightKnee", 12, 0, -0.45, 0},   {"RightFoot", 13, 0, -0.45, 0.05},
};
constexpr int kJointCount = sizeof(kJoints) / sizeof(kJoints[0]);

Skeleton make_skeleton(double duration_s) {
    Skeleton sk;
    sk.fps = kFps;
    sk.units = "m";
    sk.frame_count = static_cast<std::size_t>(duration_s * kFps) + 1;
    for (const auto& j : kJoints) {
        sk.joint_names.push_back(j.name);
        sk.parents.push_back(j.parent);
    }
    const double beat_s = 60.0 / kBpm;
    for (std::size_t f = 0; f < sk.frame_count; ++f) {
        const double t = static_cast<double>(f) / kFps;
        const double phase = 2.0 * std::numbers::pi * t / (2.0 * beat_s);
        double px[kJointCount], py[kJointCount], pz[kJointCount];
        for (int j = 0; j < kJointCount; ++j) {
            const auto& d = kJoints[j];
            double ox = d.x, oy = d.y, oz = d.z;
            // arms swing up and down, the right arm half a cycle behind in the second half
            if (j == 4 || j == 5 || j == 7 || j == 8) {
                const double lag = (j >= 7 && t > duration_s / 2) ? std::numbers::pi : 0.0;
                const double a = 0.9 * std::sin(phase + lag);
                const double len = std::abs(d.x);
                ox = (d.x > 0 ? 1 : -1) * len * std::cos(a);
                oy = len * std::sin(a);
            }
            if (j == 10 || j == 13) oz = 0.15 * std::sin(phase + (j == 13 ? std::numbers::pi : 0.0));
            if (d.parent < 0) {
                px[j] = 0.8 * std::sin(2.0 * std::numbers::pi * t / 8.0);
                py[j] = oy + 0.04 * std::sin(2.0 * phase);
                pz[j] = 0.3 * std::cos(2.0 * std::numbers::pi * t / 8.0);
            } else {
                px[j] = px[d.parent] + ox;
                py[j] = py[d.parent] + oy;
                pz[j] = pz[d.parent] + oz;
            }
            sk.positions.push_back(static_cast<float>(px[j]));
            sk.positions.push_back(static_cast<float>(py[j]));
            sk.positions.push_back(static_cast<float>(pz[j]));
        }
    }
    return sk;
}

ReportData make_data(const std::string& audio_name) {
    ReportData d;
    d.title = "fixture: hand-built report";
    d.method = "fixture";
    d.audio_src = audio_name;
    d.bpm = kBpm;
    const double beat_s = 60.0 / kBpm;
    for (int i = 0; i < kBeats; ++i) d.beats.push_back(kFirstBeat_s + i * beat_s);
    d.duration_s = d.beats.back() + beat_s;
    for (int i = 0; i < kBeats; i += 4) d.downbeats.push_back(static_cast<std::size_t>(i));
    for (int i = 0; i < kBeats; i += 8) d.eight_counts.push_back(static_cast<std::size_t>(i));
    d.counts = eight_count_numbers(d.beats.size(), d.eight_counts);

    constexpr double kSeriesStep_s = 0.01;
    d.envelope.step_s = d.novelty.step_s = kSeriesStep_s;
    for (double t = 0; t < d.duration_s; t += kSeriesStep_s) {
        const double since = std::fmod(t - kFirstBeat_s + 10 * beat_s, beat_s);
        d.envelope.values.push_back(0.2 + 0.8 * std::exp(-since / 0.08));
        d.novelty.values.push_back(since < kSeriesStep_s ? 1.0 : 0.05);
    }
    d.skeleton = make_skeleton(d.duration_s);
    d.theta_dif_deg.step_s = 1.0 / kFps;
    for (std::size_t f = 0; f < d.skeleton.frame_count; ++f) {
        const double t = static_cast<double>(f) / kFps;
        d.theta_dif_deg.values.push_back(t > d.duration_s / 2 ? 60.0 + 40.0 * std::sin(t * 3.0) : 4.0 + 3.0 * std::sin(t * 5.0));
    }
    d.symmetry_threshold_deg = 20.0;
    d.symmetric_runs.push_back({0.0, d.duration_s / 2});

    FootLane left{"left", {}, {}}, right{"right", {}, {}};
    for (int i = 0; i + 1 < kBeats; ++i) {
        auto& lane = i % 2 ? right : left;
        lane.contacts.push_back({d.beats[i], d.beats[i] + 1.5 * beat_s});
        lane.touchdowns_s.push_back(d.beats[i] - 0.03);
    }
    d.feet = {left, right};

    // 8-count starts plus one symmetry boundary (the arms stop mirroring at beat 28)
    std::vector<std::pair<std::size_t, std::vector<std::string>>> cuts;
    for (std::size_t i : d.eight_counts) cuts.push_back({i, {"eight_count"}});
    cuts[3].second.push_back("footstep");
    cuts.insert(cuts.begin() + 4, {28, {"symmetry"}});
    for (const auto& [beat, sources] : cuts) {
        const double t = d.beats[beat];
        d.boundaries.push_back({t, static_cast<std::size_t>(std::lround(t * kFps)), beat, sources});
    }
    for (std::size_t i = 0; i < d.boundaries.size(); ++i) {
        const double s = d.boundaries[i].time_s;
        const double e = i + 1 < d.boundaries.size() ? d.boundaries[i + 1].time_s : d.duration_s;
        d.segments.push_back({s, e, d.boundaries[i].frame, static_cast<std::size_t>(std::lround(e * kFps)),
                              (e - s) / beat_s, ""});
    }
    TruthLane truth;
    truth.tolerance_label = "±0.5 beat";
    for (std::size_t i : d.eight_counts) truth.times_s.push_back(d.beats[i] + 0.05);
    truth.times_s.push_back(d.beats[20]);  // a truth boundary nobody predicted
    std::sort(truth.times_s.begin(), truth.times_s.end());
    for (double t : truth.times_s) {
        truth.tolerance_s.push_back(0.5 * beat_s);
        truth.matched.push_back(std::abs(t - d.beats[20]) > 1e-9);
    }
    for (const auto& b : d.boundaries) truth.predicted_matched.push_back(b.sources.front() == "eight_count");
    truth.precision = 6.0 / 7.0;
    truth.recall = 6.0 / 7.0;
    truth.f1 = 6.0 / 7.0;
    d.truth = truth;
    return d;
}

void write_click_wav(const std::string& path, double duration_s, const std::vector<double>& beats) {
    const auto n = static_cast<std::uint32_t>(duration_s * kSampleRate);
    std::vector<std::int16_t> pcm(n, 0);
    for (double b : beats) {
        const auto start = static_cast<std::uint32_t>(b * kSampleRate);
        for (std::uint32_t k = 0; k < kSampleRate / 20 && start + k < n; ++k) {
            const double env = std::exp(-static_cast<double>(k) / (kSampleRate / 100.0));
            pcm[start + k] = static_cast<std::int16_t>(12000.0 * env * std::sin(2.0 * std::numbers::pi * 1000.0 * k / kSampleRate));
        }
    }
    std::ofstream out(path, std::ios::binary);
    auto u32 = [&](std::uint32_t v) { out.write(reinterpret_cast<const char*>(&v), 4); };
    auto u16 = [&](std::uint16_t v) { out.write(reinterpret_cast<const char*>(&v), 2); };
    out.write("RIFF", 4);
    u32(36 + 2 * n);
    out.write("WAVEfmt ", 8);
    u32(16), u16(1), u16(1), u32(kSampleRate), u32(2 * kSampleRate), u16(2), u16(16);
    out.write("data", 4);
    u32(2 * n);
    out.write(reinterpret_cast<const char*>(pcm.data()), static_cast<std::streamsize>(2 * n));
}
}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: report_fixture OUT_DIR\n";
        return 2;
    }
    const std::string dir = argv[1];
    const ReportData d = make_data("fixture.wav");
    write_click_wav(dir + "/fixture.wav", d.duration_s, d.beats);
    std::ofstream(dir + "/fixture.html") << render_report_html(d);
    // The expectations, written from the hand-built values (not read back from the page).
    nlohmann::json expect;
    expect["boundaries"] = nlohmann::json::array();
    for (const auto& b : d.boundaries) expect["boundaries"].push_back({{"audio_time_s", b.time_s}});
    expect["segments"] = nlohmann::json::array();
    for (const auto& s : d.segments) expect["segments"].push_back({{"audio_start_s", s.start_s}, {"audio_end_s", s.end_s}});
    expect["joints"] = kJointCount;
    // The hand-built take starts at audio time 0 and lasts its frames.
    expect["take_span"] = {0.0, static_cast<double>(d.skeleton.frame_count - 1) / kFps};
    std::ofstream(dir + "/fixture.expect.json") << expect.dump(1) << "\n";
    return 0;
}
