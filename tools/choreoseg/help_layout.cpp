// SPDX-License-Identifier: GPL-3.0-or-later
#include "help_layout.h"

#include <map>

namespace choreoseg::cli {

namespace {

// The heading of each option, by its long name; an option not listed is a tunable of the
// method, under "Advanced".
const std::map<std::string, std::string>& headings() {
    static const std::map<std::string, std::string> h{
        // What is read.
        {"--audio", "Input"}, {"--grid", "Input"}, {"--segments", "Input"}, {"--truth", "Input"},
        {"--mocap-format", "Input"}, {"--fps", "Input"}, {"--joint", "Input"}, {"--profile", "Input"},
        {"--recursive", "Input"}, {"--beats-only", "Input"}, {"--library", "Input"},
        // The beat grid and the clocks.
        {"--bpm", "Grid"}, {"--first-beat", "Grid"}, {"--first-downbeat", "Grid"}, {"--meter", "Grid"},
        {"--tracker", "Grid"}, {"--offset", "Grid"}, {"--auto-offset", "Grid"}, {"--offset-range", "Grid"},
        {"--count-with-dancer", "Grid"},
        {"--min-bpm", "Grid"}, {"--max-bpm", "Grid"}, {"--check-bpm", "Grid"}, {"--bpm-tolerance", "Grid"},
        {"--beats", "Grid"}, {"--grid-from", "Grid"}, {"--beat-model", "Grid"},
        // Which method.
        {"--method", "Method"}, {"--order", "Method"}, {"--seed", "Method"},
        {"--min-confidence", "Method"}, {"--boundaries", "Method"}, {"--boundary-model", "Method"},
        {"--learned-decision", "Method"},
        // What is written.
        {"--output", "Output"}, {"--format", "Output"}, {"--clips", "Output"}, {"--title", "Output"},
        {"--embed-audio", "Output"}, {"--from", "Output"}, {"--to", "Output"}, {"--width", "Output"},
        {"--tolerance-beats", "Output"}, {"--out", "Output"}, {"--plan", "Output"},
        {"--boundary-candidates", "Output"},
        // How a batch runs.
        {"--jobs", "Run"}, {"--fail-fast", "Run"}, {"--resume", "Run"}, {"--shard", "Run"}, {"--merge", "Run"},
        {"--quiet", "Run"},
    };
    return h;
}

class NamesFormatter : public CLI::Formatter {
public:
    std::string make_option_name(const CLI::Option* opt, bool is_positional) const override {
        const std::string raw = CLI::Formatter::make_option_name(opt, is_positional);
        std::string out;
        bool in_value = false;  // inside "{false}", the value a negated name sets
        for (const char c : raw) {
            if (c == '{') in_value = true;
            if (!in_value) out += c == ',' ? std::string(", ") : std::string(1, c);
            if (c == '}') in_value = false;
        }
        return out;
    }
};

}  // namespace

std::shared_ptr<CLI::Formatter> help_formatter() { return std::make_shared<NamesFormatter>(); }

void arrange_help(CLI::App* cmd, const std::vector<std::string>& examples) {
    for (CLI::Option* o : cmd->get_options()) {
        if (o->get_positional() && o->get_lnames().empty()) continue;  // the positional stays first
        const auto names = o->get_lnames();
        if (names.empty() || names.front() == "help") continue;
        const auto it = headings().find("--" + names.front());
        o->group(it == headings().end() ? "Advanced" : it->second);
    }
    std::string footer = "\nExamples:\n";
    for (const auto& e : examples) footer += "  " + e + "\n";
    cmd->footer(footer);
}

}  // namespace choreoseg::cli
