// SPDX-License-Identifier: GPL-3.0-or-later
#include "gen/sample.h"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "choreoseg/motion/bvh_writer.h"
#include "gen/music_corpus.h"
#include "gen/music_truth.h"
#include "gen/skeleton.h"
#include "gen/wav_io.h"

namespace choreoseg::gen {

namespace {
constexpr double kMinBpm = 60.0;
constexpr double kMaxBpm = 180.0;   // faster and a step every beat is no longer a plausible step
constexpr double kSongTailS = 1.5;  // the final hit rings out after the last beat

std::string fmt(double v) {
    std::ostringstream o;
    o << v;
    return o.str();
}

long frame_of(double audio_s, const SampleOptions& o) {
    return std::lround((audio_s - o.offset_s) * o.fps);
}

nlohmann::json runs_json(const std::vector<bool>& flags, bool value, const SampleOptions& o) {
    nlohmann::json runs = nlohmann::json::array();
    std::size_t i = 0;
    while (i < flags.size()) {
        if (flags[i] != value) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j + 1 < flags.size() && flags[j + 1] == value) ++j;
        runs.push_back({{"first_frame", i},
                        {"last_frame", j},
                        {"start_s", round_us(static_cast<double>(i) / o.fps)},
                        {"end_s", round_us(static_cast<double>(j) / o.fps)}});
        i = j + 1;
    }
    return runs;
}

nlohmann::json make_truth(const Sample& s) {
    const SampleOptions& o = s.options;
    const audio::BeatGrid& grid = s.song.truth.grid;
    nlohmann::json j = truth_json(s.song.truth, "song.wav");
    // Keep the grid and audio keys; replace the corpus-only ones with the sample's.
    j.erase("spec");
    j.erase("description");
    j["generator"] = {{"command", sample_command(o)},
                      {"bpm", o.bpm},
                      {"fps", o.fps},
                      {"seed", o.seed},
                      {"eight_counts", o.eight_counts}};
    const auto frames = s.dance.bvh.frames.rows();
    j["mocap"] = {{"path", "dance.bvh"},
                  {"format", "bvh"},
                  {"frames", frames},
                  {"fps", o.fps},
                  {"duration_s", round_us(static_cast<double>(frames - 1) / o.fps)}};
    j["offset_s"] = o.offset_s;
    j["dance_first_beat"] = 0;  // dance beat k is grid beat k

    nlohmann::json bounds = nlohmann::json::array();
    for (const Boundary& b : s.choreography.boundaries()) {
        const double at = grid.beats[static_cast<std::size_t>(b.beat)];
        bounds.push_back({{"beat", b.beat},
                          {"audio_time_s", round_us(at)},
                          {"time_s", round_us(at - o.offset_s)},
                          {"frame", frame_of(at, o)},
                          {"sources", b.sources()}});
    }
    j["boundaries"] = bounds;

    nlohmann::json prims = nlohmann::json::array();
    for (const Primitive& p : s.choreography.primitives) {
        const double a0 = grid.beats[static_cast<std::size_t>(p.start_beat)];
        const double a1 = grid.beats[static_cast<std::size_t>(p.start_beat + p.beats)];
        prims.push_back(
            {{"start_beat", p.start_beat},
             {"beats", p.beats},
             {"arms", arm_phrase_name(p.arms)},
             {"symmetric", is_symmetric(p.arms)},
             {"step_interval_beats",
              p.step_interval > 0 ? nlohmann::json(p.step_interval) : nlohmann::json(nullptr)},
             {"start_audio_s", round_us(a0)},
             {"end_audio_s", round_us(a1)},
             {"start_frame", frame_of(a0, o)},
             {"end_frame", frame_of(a1, o)}});
    }
    j["primitives"] = prims;
    j["symmetric_runs"] = runs_json(s.dance.symmetric, true, o);
    j["asymmetric_runs"] = runs_json(s.dance.symmetric, false, o);

    nlohmann::json falls = nlohmann::json::object(), contacts = nlohmann::json::object();
    for (Foot foot : {Foot::left, Foot::right}) {
        nlohmann::json list = nlohmann::json::array();
        for (const Step& st : s.dance.steps) {
            if (st.foot != foot) continue;
            const double at = st.land_s + o.offset_s;
            list.push_back({{"frame", frame_of(at, o)},
                            {"time_s", round_us(st.land_s)},
                            {"audio_time_s", round_us(at)},
                            {"beat", st.beat},
                            {"lift_time_s", round_us(st.lift_s)}});
        }
        falls[foot_joint_name(foot)] = list;
        // Frames at which this foot is flat and still: not strictly inside a swing.
        std::vector<bool> planted(static_cast<std::size_t>(frames), true);
        for (const Step& st : s.dance.steps) {
            if (st.foot != foot) continue;
            for (long f = 0; f < frames; ++f) {
                const double t = static_cast<double>(f) / o.fps;
                if (t > st.lift_s && t < st.land_s) planted[static_cast<std::size_t>(f)] = false;
            }
        }
        nlohmann::json runs = nlohmann::json::array();
        for (const auto& r : runs_json(planted, true, o))
            runs.push_back({{"first_frame", r["first_frame"]}, {"last_frame", r["last_frame"]}});
        contacts[foot_joint_name(foot)] = runs;
    }
    j["footfalls"] = falls;
    j["contacts"] = contacts;
    const BodyDims& d = body_dims();
    j["skeleton"] = {{"units", "cm"},
                     {"up_axis", "Y"},
                     {"facing", "+Z"},
                     {"floor_y_cm", 0.0},
                     {"ankle_contact_height_cm", d.ankle_height_cm},
                     {"lift_height_cm", DanceOptions{}.feet.lift_height_cm}};
    return j;
}
}  // namespace

std::string sample_command(const SampleOptions& o) {
    std::string c = "choreoseg-gen sample --bpm " + fmt(o.bpm) + " --fps " + fmt(o.fps) +
                    " --seed " + std::to_string(o.seed) + " --offset " + fmt(o.offset_s) +
                    " --first-beat " + fmt(o.first_beat_s) + " --eight-counts " +
                    std::to_string(o.eight_counts) + " --sample-rate " +
                    std::to_string(o.sample_rate);
    return c;
}

Sample make_sample(const SampleOptions& o) {
    if (o.bpm < kMinBpm || o.bpm > kMaxBpm)
        throw std::invalid_argument("bpm must be within 60..180");
    if (o.fps < 30.0 || o.fps > 120.0) throw std::invalid_argument("fps must be within 30..120");
    if (o.offset_s < 0.0 || o.offset_s > o.first_beat_s)
        throw std::invalid_argument("offset must be >= 0 and not after the first beat");
    Sample s;
    s.options = o;
    s.choreography = make_choreography({o.eight_counts, o.seed});
    const int beats = s.choreography.total_beats;

    MusicSpec m;
    m.name = "song";
    m.sample_rate = o.sample_rate;
    m.tempo = TempoCurve::constant(o.bpm);
    m.first_beat_s = o.first_beat_s;
    m.duration_s = o.first_beat_s + beats * 60.0 / o.bpm + kSongTailS;
    m.tail_s = kSongTailS - 0.3;  // the dance's closing beat is in the grid, the one after is not
    m.pattern = DrumPattern::four_on_floor;  // a kick on every beat, as dance music has
    m.chord_pad = true;
    m.seed = o.seed;
    s.song = render_music(m);
    const auto& audio_beats = s.song.truth.grid.beats;
    if (audio_beats.size() != static_cast<std::size_t>(beats) + 1)
        throw std::logic_error("song grid does not match the dance's beats");

    std::vector<double> beat_s;
    for (double a : audio_beats) beat_s.push_back(a - o.offset_s);
    DanceOptions d;
    d.fps = o.fps;
    s.dance = render_dance(s.choreography, beat_s, beat_s.back() + o.end_hold_s, d);
    s.truth = make_truth(s);
    return s;
}

void write_sample(const std::string& dir, const Sample& s) {
    std::filesystem::create_directories(dir);
    const std::filesystem::path d(dir);
    std::ostringstream bvh;
    motion::write_bvh(s.dance.bvh, bvh);
    write_text_file((d / "dance.bvh").string(), bvh.str());
    write_wav_pcm16((d / "song.wav").string(), s.song.samples, s.song.truth.sample_rate,
                    s.song.truth.channels);
    write_text_file((d / "song.beats").string(), beats_file_text(s.song.truth.grid));
    write_text_file((d / "truth.json").string(), s.truth.dump(2) + "\n");
}

}  // namespace choreoseg::gen
