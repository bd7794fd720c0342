// SPDX-License-Identifier: GPL-3.0-or-later
#include "usage_errors.h"

#include <algorithm>
#include <iostream>

#include "choreoseg/cli_common.h"
#include "choreoseg/core/quote_input.h"

namespace choreoseg::cli {

namespace {

// At most this many edits from a real name counts as a slip ("--bmp" for "--bpm" is one);
// further than that, a suggestion would more often mislead than help.
constexpr std::size_t kMaxSuggestionEdits = 2;

// Optimal string alignment distance: insertions, deletions, substitutions and swaps of two
// neighbouring characters each cost one.
std::size_t edit_distance(const std::string& a, const std::string& b) {
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
    for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= n; ++i)
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[n][m];
}

const CLI::App* chosen_subcommand(const CLI::App& app, int argc, const char* const* argv) {
    const auto parsed = app.get_subcommands();
    if (!parsed.empty()) return parsed.front();
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg.empty() || arg[0] == '-') continue;
        for (const CLI::App* sub : app.get_subcommands({}))
            if (sub->get_name() == arg) return sub;
    }
    return nullptr;
}

std::vector<std::string> flag_names(const CLI::App& cmd) {
    std::vector<std::string> names;
    for (const CLI::Option* o : cmd.get_options()) {
        for (const auto& l : o->get_lnames()) names.push_back("--" + l);
        for (const auto& s : o->get_snames()) names.push_back("-" + s);
    }
    return names;
}

std::vector<std::string> subcommand_names(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
    return names;
}

std::string joined(const std::vector<std::string>& v) {
    std::string out;
    for (const auto& s : v) {
        if (!out.empty()) out += ", ";
        out += s;
    }
    return out;
}

// The first word of argv that is neither an option nor the value of --max-mocap-mb: what
// the user meant as a subcommand.
std::string first_word(int argc, const char* const* argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--max-mocap-mb") {
            ++i;
            continue;
        }
        if (!arg.empty() && arg[0] != '-') return arg;
    }
    return "";
}

std::string unknown_arguments(const CLI::App& app, const CLI::App* sub, const std::string& prefix) {
    std::vector<std::string> extras = app.remaining(true);
    for (const std::string& arg : extras) {
        if (arg.size() < 2 || arg[0] != '-') continue;
        const std::string flag = arg.substr(0, arg.find('='));
        std::vector<std::string> known = flag_names(app);
        if (sub) {
            const auto own = flag_names(*sub);
            known.insert(known.end(), own.begin(), own.end());
        }
        std::string line = "unknown flag " + quote_input(flag);
        const std::string near = closest_match(flag, known);
        if (!near.empty()) line += "; did you mean " + near + "?";
        return line + " (" + prefix + " --help lists the flags)";
    }
    if (!extras.empty()) return "unexpected argument " + quote_input(extras.front());
    return "";
}

}  // namespace

std::string command_prefix(const CLI::App& app, int argc, const char* const* argv) {
    std::string prefix = "choreoseg";
    for (const CLI::App* sub = chosen_subcommand(app, argc, argv); sub;) {
        prefix += " " + sub->get_name();
        const auto nested = sub->get_subcommands();
        sub = nested.empty() ? nullptr : nested.front();
    }
    return prefix;
}

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
    std::string best;
    std::size_t best_distance = kMaxSuggestionEdits + 1;
    for (const auto& c : candidates) {
        const std::size_t d = edit_distance(word, c);
        // A one-letter flag is one edit from every other; only suggest what is longer than the slip.
        if (d < best_distance && d < c.size() / 2 + 1) {
            best = c;
            best_distance = d;
        }
    }
    return best;
}

int print_usage_error(const CLI::App& app, const CLI::Error& e, int argc, const char* const* argv) {
    const CLI::App* sub = chosen_subcommand(app, argc, argv);
    const std::string prefix = command_prefix(app, argc, argv);
    std::string line;
    if (!sub) {
        const std::string word = first_word(argc, argv);
        const auto names = subcommand_names(app);
        if (!word.empty()) {
            line = "unknown subcommand " + quote_input(word);
            const std::string near = closest_match(word, names);
            if (!near.empty()) line += "; did you mean '" + near + "'?";
            else line += " (subcommands: " + joined(names) + ")";
        } else if (dynamic_cast<const CLI::ExtrasError*>(&e) == nullptr) {
            line = "a subcommand is required: " + joined(names) + " (choreoseg --help)";
        }
    }
    if (line.empty() && dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) line = unknown_arguments(app, sub, prefix);
    if (line.empty()) line = e.what();
    print_run_error(prefix, line);
    return kExitUsageError;
}

void print_run_error(const std::string& prefix, const std::string& what) {
    // The readers already quoted their input; this only keeps stray bytes off the terminal.
    std::cerr << printable_text(prefix + ": " + what, std::string_view::npos, false) << "\n";
}

}  // namespace choreoseg::cli
