// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg segment MOCAP --audio SONG`: the choreographic primitives of a dance (issue 5).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "choreoseg/audio/analyze.h"
#include "choreoseg/commands.h"
#include "choreoseg/fusion/offset_estimation.h"
#include "choreoseg/fusion/segmenter.h"
#include "choreoseg/motion/body_map.h"
#include "choreoseg/motion/bvh_writer.h"
#include "choreoseg/motion/detectors.h"
#include "choreoseg/motion/features.h"
#include "choreoseg/motion/load.h"
#include "grid_json.h"
#include "segment_json.h"

namespace choreoseg::cli {

namespace {
struct SegmentOptions {
    std::string mocap;
    std::string audio;
    std::string grid_file;
    std::string output;
    std::string format = "json";
    std::string method = "okada";
    std::string clips_dir;
    // Clocks.
    double offset_s = 0.0;
    bool auto_offset = false;
    double offset_range_s = 30.0;  // issue 5 default: a take rarely starts later than that
    // Hand-built grid (the paper's setting).
    double bpm = 0.0;
    double first_beat_s = 0.0;
    std::optional<double> first_downbeat_s;
    int meter = 4;
    // Mocap loading.
    std::string mocap_format = "auto";
    std::optional<double> fps;
    std::vector<std::string> joints;
    std::string body_profile;
    std::string tracker = "choreoseg";
    fusion::SegmentParams params;
};

// The take sticks out of the music by more than this before we say so: a frame or two of
// rounding at the end is not worth a warning.
constexpr double kOverhangWarnS = 0.1;

std::string fmt(double v, int digits = 3) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

motion::LoadedMocap load(const SegmentOptions& o) {
    const auto format = motion::parse_mocap_format(o.mocap_format);
    if (!format) throw CLI::ValidationError("--mocap-format", "unknown format " + o.mocap_format);
    auto m = motion::load_mocap(o.mocap, *format, o.fps);
    if (m.motion.frame_count() < 2)
        throw InputError(o.mocap + ": the take has " + std::to_string(m.motion.frame_count()) +
                         " frame(s); segmentation needs at least 2");
    return m;
}

motion::BodyMap body_map(const SegmentOptions& o, const motion::Motion& m) {
    motion::BodyMapOverrides overrides;
    if (!o.body_profile.empty()) overrides = motion::read_body_profile(o.body_profile);
    overrides.source = "--joint";
    for (const auto& spec : o.joints) {
        try {
            motion::add_joint_override(overrides, spec);
        } catch (const std::invalid_argument& e) {
            throw CLI::ValidationError("--joint", e.what());
        }
    }
    try {
        return motion::resolve_body_map(m, overrides);
    } catch (const motion::BodyMapError& e) {
        throw InputError(o.mocap + ": " + e.what());
    }
}

struct Music {
    audio::BeatGrid grid;
    nlohmann::json audio = nullptr;
    nlohmann::json grid_json;
    std::optional<double> duration_s;
    std::vector<float> novelty;
    double novelty_rate_hz = 0.0;
};

// Drops the beats before t_s (the backward extension only had to keep the 8-count phase).
void trim_before(audio::BeatGrid& g, double t_s) {
    const auto first = static_cast<std::size_t>(
        std::lower_bound(g.beats.begin(), g.beats.end(), t_s - 1e-9) - g.beats.begin());
    if (first == 0) return;
    g.beats.erase(g.beats.begin(), g.beats.begin() + static_cast<long>(first));
    for (auto* idx : {&g.downbeat_indices, &g.eight_count_indices}) {
        std::vector<std::size_t> kept;
        for (std::size_t i : *idx)
            if (i >= first) kept.push_back(i - first);
        *idx = std::move(kept);
    }
}

// A beats JSON written earlier by `choreoseg beats` (or any tool writing that shape).
Music read_grid(const std::string& path) {
    Music m;
    std::ifstream in(path, std::ios::binary);
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(path + ": not a beats JSON (" + std::string(e.what()).substr(0, 80) + ")");
    }
    auto grid = grid_from_json(j);
    if (!grid)
        throw InputError(
            path + ": not a beats JSON: needs increasing \"beats\" (and downbeats, eight_counts)");
    if (grid->beats.size() < 2) throw InputError(path + ": no beats in the grid");
    m.grid = std::move(*grid);
    m.grid_json = j;
    m.audio = j.contains("audio") ? j["audio"] : nlohmann::json(nullptr);
    if (m.audio.is_object() && m.audio.contains("duration_s") && m.audio["duration_s"].is_number())
        m.duration_s = m.audio["duration_s"].get<double>();
    return m;
}

Music hear(const SegmentOptions& o, double take_s) {
    if (!o.grid_file.empty()) return read_grid(o.grid_file);
    Music m;
    if (!o.audio.empty()) {
        audio::AnalysisOptions ao;
        if (o.bpm > 0.0) ao.bpm = o.bpm;
        ao.tracker = o.tracker == "aubio" ? audio::Tracker::Aubio : audio::Tracker::Choreoseg;
        auto a = audio::analyze_file(o.audio, ao);
        if (a.grid.beats.size() < 2)
            throw InputError(
                o.audio +
                ": no beats found in the music; give --bpm N --first-beat S to build the "
                "grid by hand");
        for (const auto& w : a.warnings) std::cerr << "choreoseg segment: " << w << "\n";
        m.grid_json = grid_to_json(a, o.tracker.c_str());
        m.audio = m.grid_json.contains("audio") ? m.grid_json["audio"] : nlohmann::json(nullptr);
        m.duration_s = a.info.duration_s;
        m.grid = std::move(a.grid);
        m.novelty = std::move(a.novelty);
        m.novelty_rate_hz = a.frame_rate_hz;
        return m;
    }
    // --first-beat fixes the phase; the grid extends both ways, by whole 8-counts backwards so
    // the phase holds, over every place the offset (or its search) may put the take.
    const double period = 60.0 / o.bpm;
    const double search = o.auto_offset ? o.offset_range_s : 0.0;
    const double lo = std::min(o.first_beat_s, o.offset_s - search) - period;
    const double hi = std::max(o.first_beat_s, o.offset_s + search + take_s) + period;
    const double eight_count_s = 2.0 * o.meter * period;
    const double back =
        std::ceil(std::max(0.0, o.first_beat_s - lo) / eight_count_s) * eight_count_s;
    audio::ManualGridSpec spec;
    spec.bpm = o.bpm;
    spec.meter = o.meter;
    spec.first_beat_s = o.first_beat_s - back;
    spec.first_downbeat_s = o.first_downbeat_s.value_or(o.first_beat_s);
    spec.end_s = hi;
    m.grid = audio::make_manual_grid(spec);
    trim_before(m.grid, lo);
    m.grid_json = manual_grid_json(m.grid);
    return m;
}

nlohmann::json params_json(const SegmentOptions& o, const fusion::SegmentParams& p) {
    return {{"snap_window_beats", p.snap_window_beats},
            {"footstep_interval_tolerance_beats", p.footstep_interval_tolerance_beats},
            {"footstep_min_equal_intervals", p.footstep_min_equal_intervals},
            {"footstep_stretch_includes_first_step", p.footstep_stretch_includes_first_step},
            {"min_segment_beats", p.min_segment_beats},
            {"merge_window_beats", p.merge_window_beats},
            {"downbeat_window_beats", p.downbeat_window_beats},
            {"drop_unsnapped_footsteps", p.drop_unsnapped_footsteps},
            {"min_cues", p.min_cues},
            {"off_bar_min_cues", p.off_bar_min_cues},
            {"auto_offset", o.auto_offset},
            {"offset_range_s", o.offset_range_s}};
}

// Motion events that should fall on beats: weight-effort minima and footfalls (mocap time).
std::vector<double> motion_events_s(const motion::MotionCandidates& mc) {
    std::vector<double> t;
    for (const auto& b : mc.motion_beats) t.push_back(static_cast<double>(b.frame) / mc.fps);
    for (const auto& f : mc.footsteps) t.push_back(static_cast<double>(f.frame) / mc.fps);
    return t;
}

// Fails when the offset leaves no overlap between the take and the music; warns when part
// of the take lies outside it (those parts get no music boundaries: documented behaviour).
void check_overlap(const SegmentOptions& o, const Music& m, double offset, double take_s) {
    if (!m.duration_s) return;
    const double audio_s = *m.duration_s;
    const std::string& src = o.audio.empty() ? o.grid_file : o.audio;
    if (offset >= audio_s || offset + take_s <= 0.0)
        throw InputError(src + ": offset " + fmt(offset) + " s puts the take (" + fmt(take_s) +
                         " s) outside the audio (" + fmt(audio_s) + " s long)");
    if (offset + take_s > audio_s + kOverhangWarnS)
        std::cerr << "choreoseg segment: " << src << ": the audio (" << fmt(audio_s)
                  << " s) ends before the take does (offset " << fmt(offset) << " s + "
                  << fmt(take_s) << " s); its last " << fmt(offset + take_s - audio_s)
                  << " s get no beat boundaries, only unsnapped footsteps\n";
    if (offset < -kOverhangWarnS)
        std::cerr << "choreoseg segment: " << src << ": the take starts " << fmt(-offset)
                  << " s before the audio; that part gets no beat boundaries\n";
}

void write_clips(const SegmentOptions& o, const motion::LoadedMocap& m,
                 const fusion::Segmentation& s) {
    if (!m.bvh) throw InputError(o.mocap + ": --clips needs BVH input (this is " + m.format + ")");
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(o.clips_dir, ec);
    if (ec) throw InputError(o.clips_dir + ": cannot create directory: " + ec.message());
    const std::string stem = fs::path(o.mocap).stem().string();
    for (std::size_t i = 0; i < s.segments.size(); ++i) {
        const auto& seg = s.segments[i];
        motion::BvhDocument clip = *m.bvh;
        const auto rows = static_cast<Eigen::Index>(seg.end_frame - seg.start_frame + 1);
        clip.frames = m.bvh->frames.middleRows(static_cast<Eigen::Index>(seg.start_frame), rows);
        char name[64];
        std::snprintf(name, sizeof name, "_%03zu_", i);
        const std::string beat =
            seg.start_beat ? std::to_string(*seg.start_beat) : std::string("offbeat");
        std::ostringstream out;
        motion::write_bvh(clip, out);
        write_output((fs::path(o.clips_dir) / (stem + name + beat + ".bvh")).string(), out.str());
    }
}

int run(const SegmentOptions& o) {
    require_readable_file(o.mocap);
    if (!o.audio.empty()) require_readable_file(o.audio);
    if (!o.grid_file.empty()) require_readable_file(o.grid_file);
    if (!o.audio.empty() && !o.grid_file.empty())
        throw CLI::ValidationError("--grid", "give either --audio or --grid, not both");
    if (o.audio.empty() && o.grid_file.empty() && !(o.bpm > 0.0))
        throw CLI::ValidationError(
            "segment",
            "no beat grid: give the soundtrack (--audio SONG) or the tempo by hand "
            "(--bpm N --first-beat S [--meter 4])");
    const auto method = fusion::parse_method(o.method);
    if (!method) throw CLI::ValidationError("--method", "unknown method " + o.method);

    const auto mocap = load(o);
    const auto map = body_map(o, mocap.motion);
    const double take_s = mocap.motion.duration_s();
    Music music = hear(o, take_s);
    const auto features = motion::compute_features(mocap.motion, map);
    const auto mc = motion::detect_candidates(features, map);

    SegmentReport r;
    r.offset_s = o.offset_s;
    if (o.auto_offset) {
        fusion::OffsetSearch search;
        search.center_s = o.offset_s;
        search.range_s = o.offset_range_s;
        const auto events = motion_events_s(mc);
        if (events.empty())
            throw InputError(o.mocap + ": no motion beats or footsteps to align with the music");
        // The music's onset novelty and the dancer's weight effort: activity on both clocks.
        fusion::ActivityEnvelope audio_env{
            {music.novelty.begin(), music.novelty.end()}, music.novelty_rate_hz, 0.0};
        fusion::ActivityEnvelope motion_env{
            {features.weight_effort.data(),
             features.weight_effort.data() + features.weight_effort.size()},
            mocap.motion.fps,
            0.0};
        const bool envelopes = !audio_env.values.empty() && audio_env.rate_hz > 0.0;
        const auto e = fusion::estimate_offset(music.grid.beats, events, search,
                                               envelopes ? &audio_env : nullptr,
                                               envelopes ? &motion_env : nullptr);
        r.offset_s = e.offset_s;
        r.offset_estimate = nlohmann::json{{"offset_s", e.offset_s},
                                           {"confidence", e.confidence},
                                           {"score", e.score},
                                           {"runner_up_offset_s", e.runner_up_offset_s},
                                           {"runner_up_score", e.runner_up_score},
                                           {"whole_beat_margin", e.whole_beat_margin},
                                           {"used_envelopes", envelopes}};
    }
    check_overlap(o, music, r.offset_s, take_s);

    const fusion::Timeline tl{mocap.motion.fps, mocap.motion.frame_count(), r.offset_s};
    const auto params =
        *method == fusion::Method::OkadaPaper ? fusion::paper_params(o.params) : o.params;
    r.segmentation = fusion::segment(music.grid, mc, tl, *method, params);
    r.mocap = {o.mocap, mocap.format, mocap.motion.frame_count(), mocap.motion.fps};
    r.audio = music.audio;
    r.grid = music.grid_json;
    r.method = fusion::method_name(*method);
    r.parameters = params_json(o, params);

    std::string out;
    if (o.format == "csv")
        out = segments_csv(r);
    else if (o.format == "labels")
        out = segments_labels(r);
    else
        out = report_to_json(r).dump(2) + "\n";
    if (!o.clips_dir.empty()) write_clips(o, mocap, r.segmentation);
    write_output(o.output, out);
    return kExitOk;
}
}  // namespace

void add_segment_command(CLI::App& app, CommandRunner& selected) {
    auto o = std::make_shared<SegmentOptions>();
    auto* cmd = app.add_subcommand("segment", "Segment a dance into choreographic primitives");
    cmd->add_option("mocap", o->mocap, "Mocap file (BVH, Dance-with-Melody JSON)")->required();
    cmd->add_option("--audio", o->audio, "The dance's soundtrack (WAV, FLAC, OGG, MP3)");
    cmd->add_option("--grid", o->grid_file,
                    "A beats JSON from `choreoseg beats` instead of hearing --audio");
    cmd->add_option("-o,--output", o->output, "Write the result here instead of stdout");
    cmd->add_option("--format", o->format,
                    "json (default), csv (one segment a row), labels (Audacity regions)")
        ->check(CLI::IsMember({"json", "csv", "labels"}));
    cmd->add_option("--method", o->method,
                    "okada (default), okada-paper, beats8, beats4, symmetry, footsteps, shiratori")
        ->check(CLI::IsMember(
            {"okada", "okada-paper", "beats8", "beats4", "symmetry", "footsteps", "shiratori"}));
    cmd->add_option("--clips", o->clips_dir,
                    "Write each segment as its own BVH into this directory");
    cmd->add_option("--offset", o->offset_s, "Audio time (s) of mocap frame 0 (default 0)");
    cmd->add_flag("--auto-offset", o->auto_offset,
                  "Estimate the offset by aligning motion beats with the beats");
    cmd->add_option("--offset-range", o->offset_range_s,
                    "Search the offset within +-this many seconds (default 30)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option(
           "--bpm", o->bpm,
           "Tempo: without --audio builds the grid by hand; with it, holds the tracker there")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--first-beat", o->first_beat_s,
                    "Hand-built grid: audio time (s) of a beat that starts an 8-count; the grid "
                    "extends both ways");
    cmd->add_option("--first-downbeat", o->first_downbeat_s,
                    "Hand-built grid: time of the first 8-count start (default: the first beat)");
    cmd->add_option("--meter", o->meter, "Hand-built grid: beats per bar (default 4)")
        ->check(CLI::Range(1, 16));
    cmd->add_option("--tracker", o->tracker,
                    "Beat tracker for --audio: choreoseg (default) or aubio")
        ->check(CLI::IsMember({"choreoseg", "aubio"}));
    cmd->add_option("--mocap-format", o->mocap_format, "auto (default), bvh, dwm-json")
        ->check(CLI::IsMember({"auto", "bvh", "dwm-json"}));
    cmd->add_option("--fps", o->fps, "Override the mocap frame rate")->check(CLI::PositiveNumber);
    cmd->add_option("--joint", o->joints,
                    "Name a body role's joint: ROLE=NAME (e.g. left_elbow=LArm2); repeatable");
    cmd->add_option("--profile", o->body_profile,
                    "Body map profile: JSON {\"left_elbow\": \"NAME\", ...} or the built-in "
                    "dance-with-melody-23");
    auto& p = o->params;
    cmd->add_option("--snap-window-beats", p.snap_window_beats,
                    "A beat within +-this many beats pulls a candidate in (default 0.25)")
        ->check(CLI::Range(0.0, 0.5));
    cmd->add_option("--footstep-interval-tolerance-beats", p.footstep_interval_tolerance_beats,
                    "Footstep intervals this close (beats) count as equal (default 0.25)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--footstep-min-equal-intervals", p.footstep_min_equal_intervals,
                    "Equal intervals that make one primitive (default 2)")
        ->check(CLI::Range(2, 64));
    cmd->add_option(
        "--footstep-stretch-includes-first-step", p.footstep_stretch_includes_first_step,
        "A stretch of equal steps starts one interval before its first landing (default true)");
    cmd->add_option("--min-segment-beats", p.min_segment_beats,
                    "okada: of two boundaries closer than this, keep the better supported (default "
                    "2; 0 = off)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--merge-window-beats", p.merge_window_beats,
                    "okada: cues this close to an 8-count merge into it (default 0 = off)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--downbeat-window-beats", p.downbeat_window_beats,
                    "okada: cues this close to a downbeat move onto it (default 1; 0 = off)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--drop-unsnapped-footsteps", p.drop_unsnapped_footsteps,
                    "okada: drop footstep boundaries that found no beat, for whole-beat segments "
                    "(default true)");
    cmd->add_option(
           "--min-cues", p.min_cues,
           "okada: cues (symmetry, footstep) a boundary off the 8-counts needs (default 1)")
        ->check(CLI::Range(1, 2));
    cmd->add_option("--off-bar-min-cues", p.off_bar_min_cues,
                    "okada: cues a boundary off the bar lines needs (default 1)")
        ->check(CLI::Range(1, 2));
    cmd->callback([o, &selected] { selected = [o] { return run(*o); }; });
}

}  // namespace choreoseg::cli
