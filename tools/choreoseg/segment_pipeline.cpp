// SPDX-License-Identifier: GPL-3.0-or-later
#include "segment_pipeline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "choreoseg/audio/analyze.h"
#include "choreoseg/cli_common.h"
#include "choreoseg/fusion/grid_sync.h"
#include "choreoseg/fusion/offset_estimation.h"
#include "choreoseg/fusion/segmenter.h"
#include "choreoseg/motion/mocap_formats.h"
#include "grid_json.h"
#include "motion_grid_json.h"
#include "segment_params_cli.h"
#include "json_document.h"
#include "number_checks.h"

namespace choreoseg::cli {

namespace {

// The take sticks out of the music by more than this before we say so: a frame or two of
// rounding at the end is not worth a warning.
constexpr double kOverhangWarnS = 0.1;

// A hand-built grid without --meter counts in 4: the paper's dances and most dance music.
constexpr int kDefaultMeter = 4;

// --auto-offset keeps the given offset unless the beats line up this far above chance at the
// best offset (confidence; the generated sample scores 1.0, Dance with Melody's cha-cha against
// its mp3 0.48) and the best beats every alignment at least half a beat away by this share of
// its score (whole_beat_margin): a shift by whole 8-counts that still fits the music scores
// within a few percent of the truth (the sample: 9%), so the margin only has to rule out a tie.
constexpr double kMinOffsetConfidence = 0.6;
constexpr double kMinWholeBeatMargin = 0.05;

std::string fmt(double v, int digits = 3) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

void warn(const SegmentRequest& r, const std::string& w) {
    if (r.on_warning)
        r.on_warning(w);
    else
        std::cerr << r.warning_prefix << ": " << w << "\n";
}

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
HeardMusic read_grid(const std::string& path) {
    HeardMusic m;
    const nlohmann::json j = read_json_document(path);
    auto grid = grid_from_json(j);
    if (!grid)
        throw InputError(path + ": not a beats JSON: needs increasing \"beats\" (and downbeats, eight_counts)");
    if (grid->beats.size() < 2) throw InputError(path + ": no beats in the grid");
    m.grid = std::move(*grid);
    m.grid_json = j;
    m.audio = j.contains("audio") ? j["audio"] : nlohmann::json(nullptr);
    if (m.audio.is_object() && m.audio.contains("duration_s") && m.audio["duration_s"].is_number())
        m.duration_s = m.audio["duration_s"].get<double>();
    return m;
}

HeardMusic hear_audio(const SegmentRequest& r) {
    audio::AnalysisOptions ao;
    ao.bpm = r.bpm;
    ao.meter = r.meter;
    ao.first_downbeat_s = r.first_downbeat_s;
    ao.tracker = r.tracker == "aubio" ? audio::Tracker::Aubio : audio::Tracker::Choreoseg;
    auto a = audio::analyze_file(r.audio, ao);
    if (a.grid.beats.size() < 2)
        throw InputError(r.audio +
                         ": no beats found in the music; build the grid by hand from the tempo "
                         "(segment --bpm N --first-beat S; batch columns bpm, first_beat_s)");
    for (const auto& w : a.warnings) warn(r, w);
    HeardMusic m;
    m.grid_json = grid_to_json(a, r.tracker.c_str());
    m.audio = m.grid_json.contains("audio") ? m.grid_json["audio"] : nlohmann::json(nullptr);
    m.duration_s = a.info.duration_s;
    m.grid = std::move(a.grid);
    m.novelty = std::move(a.novelty);
    m.novelty_rate_hz = a.frame_rate_hz;
    return m;
}

// --first-beat fixes the phase; the grid extends both ways, by whole 8-counts backwards so the
// phase holds, over every place the offset (or its search) may put the take.
HeardMusic build_hand_grid(const SegmentRequest& r, double take_s) {
    const int meter = r.meter.value_or(kDefaultMeter);
    const double period = 60.0 / *r.bpm;
    const double search = r.auto_offset ? r.offset_range_s : 0.0;
    // From audio time 0 (or earlier, where the take starts before it): beat indices then count
    // from the first beat of the music, as they do on a heard grid.
    const double lo = std::min(0.0, std::min(r.first_beat_s, r.offset_s - search) - period);
    const double hi = std::max(r.first_beat_s, r.offset_s + search + take_s) + period;
    const double eight_count_s = 2.0 * meter * period;
    const double back = std::ceil(std::max(0.0, r.first_beat_s - lo) / eight_count_s) * eight_count_s;
    audio::ManualGridSpec spec;
    spec.bpm = *r.bpm;
    spec.meter = meter;
    spec.first_beat_s = r.first_beat_s - back;
    spec.first_downbeat_s = r.first_downbeat_s.value_or(r.first_beat_s);
    spec.end_s = hi;
    HeardMusic m;
    m.grid = audio::make_manual_grid(spec);
    trim_before(m.grid, lo);
    m.grid_json = manual_grid_json(m.grid);
    return m;
}

HeardMusic hear(const SegmentRequest& r, double take_s) {
    if (!r.grid_file.empty()) {
        HeardMusic m = read_grid(r.grid_file);
        if (r.first_downbeat_s) {
            audio::pin_eight_count(m.grid, *r.first_downbeat_s);
            m.grid_json["downbeats"] = m.grid.downbeat_times();
            m.grid_json["eight_counts"] = m.grid.eight_count_times();
        }
        return m;
    }
    if (!r.audio.empty()) return hear_audio(r);
    return build_hand_grid(r, take_s);
}

// Motion events that should fall on beats: weight-effort minima and footfalls (mocap time).
std::vector<double> motion_events_s(const motion::MotionCandidates& mc) {
    std::vector<double> t;
    for (const auto& b : mc.motion_beats) t.push_back(static_cast<double>(b.frame) / mc.fps);
    for (const auto& f : mc.footsteps) t.push_back(static_cast<double>(f.frame) / mc.fps);
    return t;
}

// A grid built by hand (--bpm) is no music to align grids with: the dancer's own events are
// put on its beats (the paper's setting; the Perfume dancers agree to 0.05 s this way).
nlohmann::json estimate_offset_on_hand_grid(const SegmentRequest& r, const SegmentRun& run, double& offset_s) {
    fusion::OffsetSearch search;
    search.center_s = offset_s;
    search.range_s = r.offset_range_s;
    const auto events = motion_events_s(run.candidates);
    if (events.empty()) throw InputError(r.mocap.path + ": no motion beats or footsteps to align with the grid");
    const auto e = fusion::estimate_offset(run.music.grid.beats, events, search);
    offset_s = e.offset_s;
    return {{"method", "events"},
            {"offset_s", e.offset_s},
            {"confidence", e.confidence},
            {"score", e.score},
            {"runner_up_offset_s", e.runner_up_offset_s},
            {"runner_up_score", e.runner_up_score},
            {"whole_beat_margin", e.whole_beat_margin},
            {"accepted", true}};
}

// Beats against beats: the offset that lays the dancer's grid on the heard one, kept only when
// it is trusted; otherwise the given offset stays and one line says why.
nlohmann::json estimate_offset(const SegmentRequest& r, const SegmentRun& run, double& offset_s) {
    nlohmann::json j = {{"method", "beats"},
                        {"min_confidence", kMinOffsetConfidence},
                        {"min_whole_beat_margin", kMinWholeBeatMargin}};
    if (!run.motion_grid.grid.tempo) {
        std::cerr << r.warning_prefix << ": --auto-offset: no beat in the motion ("
                  << run.motion_grid.no_beat_reason << "); keeping the offset " << fmt(offset_s) << " s\n";
        j["accepted"] = false;
        return j;
    }
    fusion::OffsetSearch search;
    search.center_s = offset_s;
    search.range_s = r.offset_range_s;
    const auto e = fusion::estimate_offset_from_grids(run.music.grid, run.motion_grid.grid, search);
    const bool accepted = e.confidence >= kMinOffsetConfidence && e.whole_beat_margin >= kMinWholeBeatMargin;
    j["offset_s"] = e.offset_s;
    j["confidence"] = e.confidence;
    j["score"] = e.score;
    j["runner_up_offset_s"] = e.runner_up_offset_s;
    j["runner_up_score"] = e.runner_up_score;
    j["whole_beat_margin"] = e.whole_beat_margin;
    j["accepted"] = accepted;
    if (accepted) {
        offset_s = e.offset_s;
    } else {
        std::cerr << r.warning_prefix << ": --auto-offset: the best offset " << fmt(e.offset_s) << " s (confidence "
                  << fmt(e.confidence, 2) << ", runner-up " << fmt(e.runner_up_offset_s) << " s, whole-beat margin "
                  << fmt(e.whole_beat_margin, 2) << ") is below confidence " << kMinOffsetConfidence << " or margin "
                  << kMinWholeBeatMargin << "; keeping the offset " << fmt(offset_s) << " s\n";
    }
    return j;
}

// The grid seen in the dancer, laid on the audio clock at the offset.
HeardMusic motion_music(const SegmentRun& run, const SegmentRequest& r, double offset_s) {
    HeardMusic m;
    m.grid = run.motion_grid.grid;
    for (double& t : m.grid.beats) t += offset_s;
    m.grid_json = motion_grid_to_json(run.motion_grid, describe_take(r.mocap.path, run.mocap), offset_s);
    return m;
}

nlohmann::json sync_to_json(const fusion::GridSync& s) {
    return {{"motion_bpm", std::round(s.motion_bpm * 100) / 100},
            {"audio_bpm", std::round(s.audio_bpm * 100) / 100},
            {"ratio", std::round(s.ratio * 10000) / 10000},
            {"offset_s", std::round(s.offset_s * 1e4) / 1e4},
            {"confidence", std::round(s.confidence * 1000) / 1000},
            {"on_beat_fraction", std::round(s.on_beat_fraction * 1000) / 1000},
            {"drift_beats", std::round(s.drift_beats * 1000) / 1000},
            {"follows_audio", s.follows_audio},
            {"reason", s.reason}};
}

// Fails when the offset leaves no overlap between the take and the music; warns when part of
// the take lies outside it (those parts get no music boundaries: documented behaviour).
void check_overlap(const SegmentRequest& r, const HeardMusic& m, double offset, double take_s) {
    if (!m.duration_s) return;
    const double audio_s = *m.duration_s;
    const std::string& src = r.audio.empty() ? r.grid_file : r.audio;
    if (offset >= audio_s || offset + take_s <= 0.0)
        throw InputError(src + ": offset " + fmt(offset) + " s puts the take (" + fmt(take_s) +
                         " s) outside the audio (" + fmt(audio_s) + " s long)");
    if (offset + take_s > audio_s + kOverhangWarnS)
        warn(r, src + ": the audio (" + fmt(audio_s) + " s) ends before the take does (offset " + fmt(offset) +
                    " s + " + fmt(take_s) + " s); its last " + fmt(offset + take_s - audio_s) +
                    " s get no beat boundaries, only unsnapped footsteps");
    if (offset < -kOverhangWarnS)
        warn(r, src + ": the take starts " + fmt(-offset) + " s before the audio; that part gets no beat boundaries");
}

void validate(const SegmentRequest& r) {
    require_readable_file(r.mocap.path);
    if (!r.audio.empty()) require_readable_file(r.audio);
    if (!r.grid_file.empty()) require_readable_file(r.grid_file);
    if (!r.audio.empty() && !r.grid_file.empty())
        throw CLI::ValidationError("--grid", "give either --audio or --grid, not both");
    if (!r.grid_from.empty() && r.grid_from != "audio" && r.grid_from != "motion")
        throw CLI::ValidationError("--grid-from", "audio or motion");
    if (r.grid_from == "audio" && r.audio.empty() && r.grid_file.empty())
        throw CLI::ValidationError("--grid-from", "audio needs the soundtrack (--audio SONG) or a beats JSON (--grid)");
}

}  // namespace

MocapDescription describe_take(const std::string& path, const motion::LoadedMocap& take) {
    MocapDescription d;
    d.path = path;
    d.format = take.format;
    d.frames = take.motion.frame_count();
    d.fps = take.motion.fps;
    d.fps_source = take.fps_source;
    if (take.dwm_config) d.config = take.dwm_config->path;
    return d;
}

motion::LoadedMocap load_take(const MocapSource& s) {
    if (s.format != motion::kAutoMocapFormat && !motion::find_mocap_reader(s.format))
        throw CLI::ValidationError("--mocap-format", "unknown format " + s.format);
    auto m = motion::load_mocap(s.path, s.format, s.fps);
    if (m.motion.frame_count() < 2)
        throw InputError(s.path + ": the take has " + std::to_string(m.motion.frame_count()) +
                         " frame(s); segmentation needs at least 2");
    return m;
}

motion::BodyMap resolve_take_body_map(const MocapSource& s, const motion::Motion& m) {
    motion::BodyMapOverrides overrides;
    if (!s.body_profile.empty()) overrides = motion::read_body_profile(s.body_profile);
    overrides.source = "--joint";
    for (const auto& spec : s.joints) {
        try {
            motion::add_joint_override(overrides, spec);
        } catch (const std::invalid_argument& e) {
            throw CLI::ValidationError("--joint", e.what());
        }
    }
    try {
        return motion::resolve_body_map(m, overrides);
    } catch (const motion::BodyMapError& e) {
        throw InputError(s.path + ": " + e.what());
    }
}

SegmentRun run_segment_pipeline(const SegmentRequest& request) {
    validate(request);
    const auto method = fusion::parse_method(request.method);
    if (!method) throw CLI::ValidationError("--method", "unknown method " + request.method);

    SegmentRun run;
    run.mocap = load_take(request.mocap);
    run.body_map = resolve_take_body_map(request.mocap, run.mocap.motion);
    const double take_s = run.mocap.motion.duration_s();
    run.features = motion::compute_features(run.mocap.motion, run.body_map);
    run.candidates = motion::detect_candidates(run.features, run.body_map);
    run.motion_grid = motion::motion_beat_grid(run.mocap.motion, run.body_map, run.features);

    // The offset: the caller's, else the Dance-with-Melody config.json's, else 0.
    SegmentRequest r = request;
    std::string offset_source = r.offset_set ? "--offset" : "default";
    if (!r.offset_set && run.mocap.dwm_config) {
        r.offset_s = run.mocap.dwm_config->offset_s();
        offset_source = "config.json";
    }
    const bool heard = !r.audio.empty() || !r.grid_file.empty();
    const bool hand = !heard && r.bpm && *r.bpm > 0.0;
    const bool use_motion = r.grid_from == "motion" || (r.grid_from.empty() && !heard && !hand);
    if (use_motion && !run.motion_grid.grid.tempo)
        throw InputError(r.mocap.path + ": no beat in the motion (" + run.motion_grid.no_beat_reason +
                         "); give the soundtrack (--audio SONG), a grid (--grid) or the tempo by hand "
                         "(--bpm N --first-beat S)");
    if (heard || hand) run.music = hear(r, take_s);

    SegmentReport& rep = run.report;
    rep.offset_s = r.offset_s;
    if (r.auto_offset) {
        if (heard)
            rep.offset_estimate = estimate_offset(r, run, rep.offset_s);
        else if (hand)
            rep.offset_estimate = estimate_offset_on_hand_grid(r, run, rep.offset_s);
        else
            std::cerr << r.warning_prefix << ": --auto-offset: no soundtrack or grid to align the motion with; "
                      << "keeping the offset " << fmt(rep.offset_s) << " s\n";
    }
    if (!use_motion) check_overlap(r, run.music, rep.offset_s, take_s);
    if (heard) {
        fusion::OffsetSearch search;
        search.center_s = rep.offset_s;
        search.range_s = r.offset_range_s;
        const auto sync = fusion::compare_grids(run.music.grid, run.motion_grid.grid, search);
        rep.sync = sync_to_json(sync);
        // A take without a beat of its own says nothing about following (the sync JSON says why).
        if (!sync.follows_audio && run.motion_grid.grid.tempo)
            std::cerr << r.warning_prefix << ": the dancer does not follow the music (" << sync.reason << "; motion "
                      << fmt(sync.motion_bpm, 1) << " BPM, heard "
                      << fmt(sync.audio_bpm, 1) << " BPM): segmenting on the "
                      << (use_motion ? "motion's grid" : "heard grid (--grid-from motion uses the dancer's)") << "\n";
    }
    if (use_motion) {
        const double heard_offset = rep.offset_s;
        run.music = motion_music(run, r, heard_offset);
        if (r.grid_from.empty())
            std::cerr << r.warning_prefix << ": no soundtrack or grid given: segmenting on the beat seen in the motion ("
                      << fmt(run.motion_grid.grid.tempo->bpm, 2) << " BPM, " << run.motion_grid.grid.meter
                      << " beats a bar, confidence " << fmt(run.motion_grid.confidence, 2) << ")\n";
        rep.grid_source = "motion";
    } else {
        rep.grid_source = !r.audio.empty() ? "audio" : !r.grid_file.empty() ? "grid" : "hand";
    }

    const fusion::Timeline tl{run.mocap.motion.fps, run.mocap.motion.frame_count(), rep.offset_s};
    auto params = *method == fusion::Method::OkadaPaper ? fusion::paper_params(r.params) : r.params;
    if (!r.boundary_model_file.empty()) {
        try {
            params.boundary_model = fusion::read_boundary_model(r.boundary_model_file);
        } catch (const std::invalid_argument& e) {
            throw InputError(e.what());
        }
    }
    try {
        rep.segmentation = fusion::segment(run.music.grid, run.candidates, tl, *method, params);
    } catch (const std::invalid_argument& e) {
        throw InputError(r.mocap.path + ": " + e.what());
    }
    rep.mocap = describe_take(r.mocap.path, run.mocap);
    rep.mocap.offset_source = offset_source;
    rep.audio = run.music.audio;
    rep.grid = run.music.grid_json;
    rep.method = fusion::method_name(*method);
    rep.parameters = segment_params_json(params);
    rep.parameters["auto_offset"] = r.auto_offset;
    rep.parameters["offset_range_s"] = r.offset_range_s;
    return run;
}

void add_segment_request_options(CLI::App* cmd, SegmentRequest& r) {
    cmd->add_option("--audio", r.audio, "The dance's soundtrack (WAV, FLAC, OGG, MP3)");
    cmd->add_option("--grid", r.grid_file, "A beats JSON from `choreoseg beats` instead of hearing --audio");
    cmd->add_option("--method", r.method, "Segmentation method")
        ->check(CLI::IsMember({"okada", "okada-paper", "beats8", "beats4", "symmetry", "footsteps", "shiratori"}))
        ->capture_default_str();
    cmd->add_option("--offset", r.offset_s,
                    "Audio time (s) of mocap frame 0 (default 0, or start_position/25 from a Dance-with-Melody "
                    "config.json beside the take)")
        ->each([&r](const std::string&) { r.offset_set = true; })
        ->capture_default_str();
    cmd->add_option("--grid-from", r.grid_from,
                    "Segment on the heard grid (audio: --audio or --grid) or the dancer's (motion); default: "
                    "the heard or hand-built grid when given, else the motion's")
        ->check(CLI::IsMember({"audio", "motion"}));
    cmd->add_flag("--auto-offset", r.auto_offset, "Estimate the offset by aligning motion beats with the beats");
    cmd->add_option("--offset-range", r.offset_range_s, "With --auto-offset: search within +-this many seconds")
        ->check(non_negative_number())
        ->capture_default_str();
    cmd->add_option("--bpm", r.bpm, "Tempo: without --audio builds the grid by hand; with it, holds the tracker there")
        ->check(positive_number());
    cmd->add_option("--first-beat", r.first_beat_s,
                    "Hand-built grid: audio time (s) of a beat that starts an 8-count; the grid extends both ways")
        ->capture_default_str();
    cmd->add_option("--first-downbeat", r.first_downbeat_s,
                    "Audio time (s) of a count 1 that starts an 8-count: pins the heard 8-counts "
                    "to it (the heard beats stay), or places the hand-built grid's (default: the first beat)")
        ->check(non_negative_number());
    cmd->add_option("--meter", r.meter, "Beats per bar (hand-built grid default 4; with --audio, heard)")
        ->check(number_in(1, 16));
    cmd->add_option("--tracker", r.tracker, "Beat tracker for --audio")
        ->check(CLI::IsMember({"choreoseg", "aubio"}))
        ->capture_default_str();
    cmd->add_option("--mocap-format", r.mocap.format, "Mocap format: " + motion::mocap_format_help())
        ->check(CLI::IsMember(motion::mocap_format_choices()))
        ->capture_default_str();
    cmd->add_option("--fps", r.mocap.fps, "Override the mocap frame rate")->check(positive_number());
    cmd->add_option("--joint", r.mocap.joints, "Name a body role's joint: ROLE=NAME (e.g. left_elbow=LArm2); repeatable");
    cmd->add_option("--profile,--body-profile", r.mocap.body_profile,
                    "Body map profile: JSON {\"left_elbow\": \"NAME\", ...} or the built-in dance-with-melody-23");
    add_segment_param_options(cmd, r.params);
    cmd->add_option("--boundary-model", r.boundary_model_file,
                    "okada: boundary model JSON from tools/train/fit_boundary_model.py (default: the shipped one)");
}

}  // namespace choreoseg::cli
