// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/pipeline/run_segmentation.h"

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <stdexcept>

#include "choreoseg/fusion/boundary_model.h"
#include "choreoseg/fusion/grid_sync.h"
#include "choreoseg/fusion/segmenter.h"
#include "choreoseg/fusion/timeline.h"
#include "choreoseg/motion/detectors.h"
#include "choreoseg/pipeline/dancer_count.h"
#include "choreoseg/pipeline/pipeline_error.h"
#include "offset_decision.h"
#include "warning_text.h"

namespace choreoseg::pipeline {

namespace {

// The take sticks out of the music by more than this before we say so: a frame or two of
// rounding at the end is not worth a warning.
constexpr double kOverhangWarnS = 0.1;

// A hand-built grid without a meter counts in 4: the paper's dances and most dance music.
constexpr int kDefaultMeter = 4;

class Run {
  public:
    explicit Run(const SegmentRequest& r) : r_(r) {}
    SegmentResult go();

  private:
    void warn(const std::string& w) {
        out_.warnings.push_back(w);
        if (r_.on_warning) r_.on_warning(w);
    }
    void validate() const;
    void read_and_detect();
    void choose_offset();
    audio::AnalysisOptions hearing() const;
    MusicGrid hear(double take_s) const;
    void decide_offset(bool heard, bool hand);
    void check_overlap(double take_s);
    void compare_with_heard();
    void count_with_dancer();
    std::optional<double> hear_at_dancers_level();
    void warn_unless_following(bool use_motion);
    void segment();
    fusion::OffsetSearch search() const {
        fusion::OffsetSearch s;
        s.center_s = out_.offset_s;
        s.range_s = r_.offset_range_s;
        return s;
    }
    const std::string& grid_source_path() const { return r_.audio.empty() ? r_.grid_file : r_.audio; }

    const SegmentRequest& r_;
    SegmentResult out_;
};

void Run::validate() const {
    require_readable_file(r_.mocap.path);
    if (!r_.audio.empty()) require_readable_file(r_.audio);
    if (!r_.grid_file.empty()) require_readable_file(r_.grid_file);
    if (!r_.audio.empty() && !r_.grid_file.empty()) throw UsageError("--grid", "give either --audio or --grid, not both");
    if (r_.grid_from == GridChoice::Heard && r_.audio.empty() && r_.grid_file.empty())
        throw UsageError("--grid-from", "audio needs the soundtrack (--audio SONG) or a beats JSON (--grid)");
}

void Run::read_and_detect() {
    auto t = detect_take(r_.mocap, r_.detectors);
    out_.detectors = std::move(t.detectors);
    out_.take = std::move(t.read.take);
    out_.description = std::move(t.read.description);
    out_.body_map = std::move(t.read.body_map);
    out_.features = std::move(t.read.features);
    out_.candidates = std::move(t.candidates);
    out_.symmetry = std::move(t.symmetry);
    out_.dancer = grid_for(GridFromMotion{&out_.take.motion, &out_.body_map, &out_.features, {}, std::nullopt});
}

// The caller's offset, else the Dance-with-Melody config.json's, else 0.
void Run::choose_offset() {
    if (r_.offset_s) {
        out_.offset_s = *r_.offset_s;
        out_.offset_source = OffsetSource::Given;
    } else if (out_.take.dwm_config) {
        out_.offset_s = out_.take.dwm_config->offset_s();
        out_.offset_source = OffsetSource::Config;
    }
}

// The request's hearing options with the choices the other grids share.
audio::AnalysisOptions Run::hearing() const {
    audio::AnalysisOptions o = r_.hearing;
    o.bpm = r_.bpm;
    o.meter = r_.meter;
    o.first_downbeat_s = r_.first_downbeat_s;
    o.tracker = r_.tracker;
    return o;
}

MusicGrid Run::hear(double take_s) const {
    if (!r_.grid_file.empty()) return grid_for(GridFromFile{r_.grid_file, r_.first_downbeat_s});
    if (!r_.audio.empty()) {
        return grid_for(GridFromAudio{r_.audio, hearing()});
    }
    // The hand grid reaches over every place the offset (or its search) may put the take,
    // and back to audio time 0 (or earlier, where the take starts before it): beat indices
    // then count from the first beat of the music, as they do on a heard grid.
    GridByHand spec;
    spec.bpm = *r_.bpm;
    spec.meter = r_.meter.value_or(kDefaultMeter);
    spec.first_beat_s = r_.first_beat_s;
    spec.first_downbeat_s = r_.first_downbeat_s;
    const double period = 60.0 / spec.bpm;
    const double reach = r_.auto_offset ? r_.offset_range_s : 0.0;
    spec.from_s = std::min(0.0, std::min(r_.first_beat_s, out_.offset_s - reach) - period);
    spec.to_s = std::max(r_.first_beat_s, out_.offset_s + reach + take_s) + period;
    return grid_for(spec);
}

void Run::decide_offset(bool heard, bool hand) {
    if (!r_.auto_offset) return;
    if (heard)
        out_.offset_decision = decide_offset_on_heard_grid(out_.music, out_.dancer, search(), out_.offset_s,
                                                           [this](const std::string& w) { warn(w); });
    else if (hand)
        out_.offset_decision =
            decide_offset_on_hand_grid(out_.music, out_.candidates, search(), out_.offset_s, r_.mocap.path);
    else
        warn("--auto-offset: no soundtrack or grid to align the motion with; keeping the offset " +
             fixed_text(out_.offset_s) + " s");
}

// Fails when the offset leaves no overlap between the take and the music; warns when part of
// the take lies outside it (those parts get no music boundaries: documented behaviour).
void Run::check_overlap(double take_s) {
    if (!out_.music.audio) return;
    const double audio_s = out_.music.audio->duration_s;
    const double offset = out_.offset_s;
    const std::string& src = grid_source_path();
    if (offset >= audio_s || offset + take_s <= 0.0)
        throw InputError(src + ": offset " + fixed_text(offset) + " s puts the take (" + fixed_text(take_s) +
                         " s) outside the audio (" + fixed_text(audio_s) + " s long)");
    if (offset + take_s > audio_s + kOverhangWarnS)
        warn(src + ": the audio (" + fixed_text(audio_s) + " s) ends before the take does (offset " +
             fixed_text(offset) + " s + " + fixed_text(take_s) + " s); its last " +
             fixed_text(offset + take_s - audio_s) + " s get no beat boundaries, only unsnapped footsteps");
    if (offset < -kOverhangWarnS)
        warn(src + ": the take starts " + fixed_text(-offset) + " s before the audio; that part gets no beat boundaries");
}

void Run::compare_with_heard() { out_.sync = fusion::compare_grids(out_.music.grid, out_.dancer.grid, search()); }

void Run::count_with_dancer() {
    if (!r_.count_with_dancer || r_.audio.empty() || !out_.dancer.grid.tempo || !out_.sync) return;
    DancerCount done;
    if (!r_.bpm) done.heard_bpm = hear_at_dancers_level();
    // Followed at the sync's best offset; the dancer's 8-counts must also land on heard
    // beats at the offset the take is segmented with.
    if (out_.sync->follows_audio && !r_.first_downbeat_s) {
        done.moved_beats = follow_dancer_eight_counts(out_.music.grid, out_.dancer.grid, out_.offset_s,
                                                      fusion::SyncParams{}.on_beat_tolerance_beats);
        if (done.moved_beats && *done.moved_beats != 0) {
            const long n = std::labs(*done.moved_beats);
            warn("the dancer's count one is " + std::to_string(n) + (n == 1 ? " beat" : " beats") +
                 (*done.moved_beats > 0 ? " after" : " before") +
                 " the heard one: the 8-counts follow the dancer (--first-downbeat S sets it by hand, "
                 "--no-count-with-dancer keeps the heard one)");
        }
    }
    out_.dancer_count = done;
}

// Where the dancer keeps half or double the heard tempo (and that tempo lies in the range
// the song may be heard in), hears the song again at it. Returns the tempo first heard then.
std::optional<double> Run::hear_at_dancers_level() {
    const auto level = dancer_tempo_level(*out_.sync, fusion::SyncParams{}.tempo_tolerance);
    if (!level || *level == 1.0) return std::nullopt;
    const double heard_bpm = out_.sync->audio_bpm;
    audio::AnalysisOptions again = hearing();
    again.bpm = heard_bpm * *level;
    if (*again.bpm < again.min_bpm || *again.bpm > again.max_bpm) return std::nullopt;
    MusicGrid regrid = grid_for(GridFromAudio{r_.audio, again});
    if (regrid.grid.beats.size() < 2) return std::nullopt;
    warn("the dancer keeps the beat at " + std::string(*level < 1.0 ? "half" : "double") + " the heard " +
         fixed_text(heard_bpm, 1) + " BPM: the song is heard again at " + fixed_text(*again.bpm, 1) +
         " BPM, the dancer's count (--no-count-with-dancer keeps the heard tempo)");
    for (const auto& w : regrid.warnings) warn(w);
    out_.music.grid = std::move(regrid.grid);
    if (out_.song) out_.song->analysis.bpm = again.bpm;
    compare_with_heard();
    return heard_bpm;
}

void Run::warn_unless_following(bool use_motion) {
    const auto& sync = *out_.sync;
    // A take without a beat of its own says nothing about following (the sync says why).
    if (!sync.follows_audio && out_.dancer.grid.tempo)
        warn("the dancer does not follow the music (" + sync.reason + "; motion " + fixed_text(sync.motion_bpm, 1) +
             " BPM, heard " + fixed_text(sync.audio_bpm, 1) + " BPM): segmenting on the " +
             (use_motion ? "motion's grid" : "heard grid (--grid-from motion uses the dancer's)"));
}

void Run::segment() {
    out_.method = r_.method;
    fusion::SegmentParams params = r_.params;
    if (!r_.boundary_model_file.empty()) {
        try {
            params.boundary_model = fusion::read_boundary_model(r_.boundary_model_file);
        } catch (const std::invalid_argument& e) {
            throw InputError(e.what());
        }
    }
    const fusion::Timeline tl{out_.take.motion.fps, out_.take.motion.frame_count(), out_.offset_s};
    try {
        out_.segmentation = fusion::segment(out_.music.grid, out_.candidates, tl, out_.method, params);
    } catch (const std::invalid_argument& e) {
        throw InputError(r_.mocap.path + ": " + e.what());
    }
    out_.params = fusion::applied_params(out_.method, params);
    out_.auto_offset = r_.auto_offset;
    out_.count_with_dancer = r_.count_with_dancer;
    out_.offset_range_s = r_.offset_range_s;
}

SegmentResult Run::go() {
    validate();
    read_and_detect();
    const double take_s = out_.take.motion.duration_s();
    choose_offset();
    const bool heard = !r_.audio.empty() || !r_.grid_file.empty();
    const bool hand = !heard && r_.bpm && *r_.bpm > 0.0;
    const bool use_motion = r_.grid_from == GridChoice::Motion || (r_.grid_from == GridChoice::Default && !heard && !hand);
    if (use_motion && !out_.dancer.grid.tempo)
        throw InputError(r_.mocap.path + ": no beat in the motion (" + out_.dancer.motion->no_beat_reason +
                         "); give the soundtrack (--audio SONG), a grid (--grid) or the tempo by hand "
                         "(--bpm N --first-beat S)");
    if (heard || hand) {
        out_.music = hear(take_s);
        if (!r_.audio.empty() && out_.music.grid.beats.size() < 2)
            throw InputError(r_.audio +
                             ": no beats found in the music; build the grid by hand from the tempo "
                             "(segment --bpm N --first-beat S; batch columns bpm, first_beat_s)");
        for (const auto& w : out_.music.warnings) warn(w);
        if (!r_.audio.empty())
            out_.song = HeardSong{hearing(), *out_.music.audio, out_.music.novelty, out_.music.novelty_rate_hz,
                                  std::move(out_.music.envelope)};
    }
    decide_offset(heard, hand);
    if (!use_motion) check_overlap(take_s);
    if (heard) {
        compare_with_heard();
        if (!use_motion) count_with_dancer();
        warn_unless_following(use_motion);
    }
    if (use_motion) {
        out_.music = out_.dancer;
        for (double& t : out_.music.grid.beats) t += out_.offset_s;
        if (r_.grid_from == GridChoice::Default)
            warn("no soundtrack or grid given: segmenting on the beat seen in the motion (" +
                 fixed_text(out_.dancer.grid.tempo->bpm, 2) + " BPM, " + std::to_string(out_.dancer.grid.meter) +
                 " beats a bar, confidence " + fixed_text(out_.dancer.motion->confidence, 2) + ")");
    }
    segment();
    return std::move(out_);
}

}  // namespace

SegmentResult run_segmentation(const SegmentRequest& request) { return Run(request).go(); }

}  // namespace choreoseg::pipeline
