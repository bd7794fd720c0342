// SPDX-License-Identifier: GPL-3.0-or-later
#include "flag_rules.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "choreoseg/fusion/method.h"
#include "segment_params_cli.h"
#include "tracker_params_cli.h"

namespace choreoseg::cli {

namespace {

// What builds or hears the beat grid and aligns the clocks: nothing to do when the
// segmentation is read from a file.
constexpr std::array kGridAndClock = {"--grid", "--bpm", "--first-beat", "--first-downbeat",
                                      "--meter", "--tracker", "--offset", "--auto-offset", "--offset-range",
                                      "--count-with-dancer"};

const CLI::Option* find(const CLI::App& cmd, const std::string& name) {
    return cmd.get_option_no_throw(name);
}

bool given(const CLI::App& cmd, const std::string& name) {
    const CLI::Option* o = find(cmd, name);
    return o && o->count() > 0;
}

std::string method_of(const CLI::App& cmd) {
    const CLI::Option* o = find(cmd, "--method");
    if (!o || o->count() == 0) return "okada";
    return o->as<std::string>();
}

// "okada, okada-paper and footsteps": the methods whose entry has `what` set.
std::string methods_where(bool fusion::MethodInfo::*what) {
    std::vector<const char*> names;
    for (const auto& i : fusion::method_table())
        if (i.*what) names.push_back(i.name);
    std::string out;
    for (std::size_t k = 0; k < names.size(); ++k) {
        if (k > 0) out += k + 1 == names.size() ? " and " : ", ";
        out += names[k];
    }
    return out;
}

[[noreturn]] void refuse(const std::string& flag, const std::string& why) {
    throw CLI::ValidationError(flag, why);
}

// Refuses any flag of `table`'s rows (those `reader` reads, or all of them) that was given.
template <class Params>
void refuse_rows(const CLI::App& cmd, const ParamTable<Params>& table, const std::string& why,
                 std::optional<int> reader = std::nullopt) {
    for (const auto& row : table.rows) {
        const std::string flag = std::string("--") + row.flag;
        if ((!reader || row.reader == *reader) && given(cmd, flag)) refuse(flag, why);
    }
}

void grid_rules(const CLI::App& cmd) {
    const bool audio = given(cmd, "--audio");
    const bool grid = given(cmd, "--grid");
    if (given(cmd, "--first-beat") && (audio || grid))
        refuse("--first-beat", std::string("places a hand-built grid; with ") + (audio ? "--audio the beats are heard" : "--grid the beats are read") +
                                   " (--first-downbeat pins their 8-counts)");
    if (grid) {
        if (given(cmd, "--bpm")) refuse("--bpm", "the --grid file already fixes the tempo");
        if (given(cmd, "--meter")) refuse("--meter", "the --grid file already fixes the bars");
    }
    if (given(cmd, "--tracker") && !audio) refuse("--tracker", "chooses how --audio is heard; no --audio given");
    if (given(cmd, "--count-with-dancer") && !audio)
        refuse("--count-with-dancer", "counts the heard --audio grid as the dancer does; no --audio given");
    if (!audio) refuse_rows(cmd, tracker_param_table(), "tunes how --audio is heard; no --audio given");
}

void segmentation_rules(const CLI::App& cmd) {
    if (given(cmd, "--offset-range") && !given(cmd, "--auto-offset"))
        refuse("--offset-range", "bounds the --auto-offset search; without --auto-offset it changes nothing");
    const std::string method = method_of(cmd);
    const auto m = fusion::parse_method(method);
    if (!m) return;  // --method's own check refuses it
    const auto& info = fusion::method_info(*m);
    if (!method_reads(info, kOkadaAdditions))
        refuse_rows(cmd, segment_param_table(),
                    "tunes --method " + methods_where(&fusion::MethodInfo::okada_additions) + " only; --method " +
                        method + " does not read it",
                    kOkadaAdditions);
    if (!method_reads(info, kFootstepRuleMethods))
        refuse_rows(cmd, segment_param_table(),
                    "tunes the footstep rule of " + methods_where(&fusion::MethodInfo::footstep_rule) + " only",
                    kFootstepRuleMethods);
    if (!method_reads(info, kSnappingMethods))
        refuse_rows(cmd, segment_param_table(), "--method " + method + " cuts on the beat grid alone; nothing is snapped",
                    kSnappingMethods);
}

void segment_rules(const CLI::App& cmd) {
    grid_rules(cmd);
    segmentation_rules(cmd);
}

void report_rules(const CLI::App& cmd) {
    if (given(cmd, "--tolerance-beats") && !given(cmd, "--truth"))
        refuse("--tolerance-beats", "is how --truth boundaries match; no --truth given");
    if (given(cmd, "--embed-audio") && !given(cmd, "--audio"))
        refuse("--embed-audio", "embeds the --audio file; no --audio given");
    if (given(cmd, "--segments")) {
        const std::string why = "--segments reads a finished segmentation; settings that make one do not apply";
        for (const char* f : kGridAndClock)
            if (given(cmd, f)) refuse(f, why);
        if (given(cmd, "--method")) refuse("--method", why);
        refuse_rows(cmd, segment_param_table(), why);
        refuse_rows(cmd, tracker_param_table(), why);
        return;
    }
    segment_rules(cmd);
}

void batch_rules(const CLI::App& cmd) {
    if (given(cmd, "--merge")) {
        // Merging joins summaries: it reads no input and runs nothing.
        for (const CLI::Option* o : cmd.get_options()) {
            const std::string name = o->get_name();
            if (o->count() == 0 || name == "--merge" || name == "--out" || name == "--quiet" || name == "--help")
                continue;
            if (name == "input") continue;  // refused with its own message by the command
            refuse(name, "--merge only joins shard summaries; it runs nothing, so this changes nothing");
        }
        return;
    }
    if (given(cmd, "--beats-only")) {
        const std::string why = "--beats-only computes beat grids; segmentation settings do not apply";
        for (const char* f : {"--method", "--auto-offset", "--offset-range", "--count-with-dancer", "--tolerance-beats",
                              "--fps", "--joint", "--clips"})
            if (given(cmd, f)) refuse(f, why);
        refuse_rows(cmd, segment_param_table(), why);
        return;
    }
    segmentation_rules(cmd);
}

}  // namespace

void refuse_ignored_flags(const CLI::App& cmd) {
    const std::string& name = cmd.get_name();
    if (name == "segment") return segment_rules(cmd);
    if (name == "report" || name == "plot") return report_rules(cmd);
    if (name == "batch") return batch_rules(cmd);
}

}  // namespace choreoseg::cli
