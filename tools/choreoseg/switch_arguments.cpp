// SPDX-License-Identifier: GPL-3.0-or-later
#include "switch_arguments.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <set>
#include <string_view>

namespace choreoseg::cli {

namespace {

// The long names of the switches: options without a value that also have a "no-" name.
std::set<std::string> switch_names(const CLI::App& app) {
    std::set<std::string> names;
    for (const CLI::App* cmd : app.get_subcommands([](const CLI::App*) { return true; })) {
        for (const CLI::Option* o : cmd->get_options()) {
            if (o->get_items_expected_max() != 0) continue;
            const auto& l = o->get_lnames();
            for (const std::string& name : l)
                if (std::find(l.begin(), l.end(), "no-" + name) != l.end())
                    names.insert("--" + name);
        }
    }
    return names;
}

bool is_truth_word(std::string word) {
    std::transform(word.begin(), word.end(), word.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    static constexpr std::array<std::string_view, 8> kWords{"true", "false", "on", "off",
                                                            "yes",  "no",    "1",  "0"};
    return std::find(kWords.begin(), kWords.end(), word) != kWords.end();
}

}  // namespace

std::vector<std::string> join_switch_values(const CLI::App& app, int argc,
                                            const char* const* argv) {
    const std::set<std::string> switches = switch_names(app);
    std::vector<std::string> out;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--") {  // everything after it is positional
            out.insert(out.end(), argv + i, argv + argc);
            break;
        }
        if (i + 1 < argc && switches.count(arg) && is_truth_word(argv[i + 1])) {
            out.push_back(arg + "=" + argv[++i]);
        } else {
            out.push_back(arg);
        }
    }
    return out;
}

}  // namespace choreoseg::cli
