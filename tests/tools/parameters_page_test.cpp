// SPDX-License-Identifier: GPL-3.0-or-later
// docs/parameters.md is generated from the parameter tables; this fails when it is stale.
// Regenerate with `build/tools/choreoseg help-parameters --markdown > docs/parameters.md`.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "choreoseg/detector_params_cli.h"
#include "choreoseg/parameters_page.h"
#include "choreoseg/segment_params_cli.h"
#include "choreoseg/tracker_params_cli.h"
#include "support/test_support.h"

namespace {

std::string parameters_page_on_disk() {
    std::ifstream f(choreoseg::test::source_dir() / "docs" / "parameters.md", std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

// Every default lies in its own range, and no flag or key is declared twice.
template <class Params>
void expect_table_consistent(const choreoseg::cli::ParamTable<Params>& table, std::set<std::string>& flags) {
    Params defaults;
    std::set<std::string> keys;
    for (const auto& row : table.rows) {
        EXPECT_TRUE(flags.insert(row.flag).second) << row.flag;
        EXPECT_TRUE(keys.insert(row.key).second) << row.key;
        EXPECT_FALSE(std::string(row.reason).empty()) << row.flag;
        const auto field = row.field(defaults);
        if (std::holds_alternative<bool*>(field)) continue;
        const double v = std::holds_alternative<int*>(field) ? *std::get<int*>(field) : *std::get<double*>(field);
        // A negative min_confidence means "the model's threshold"; it is inside [-1, 1] too.
        EXPECT_GE(v, row.range.min) << row.flag;
        EXPECT_LE(v, row.range.max) << row.flag;
        if (row.range.above_min) {
            EXPECT_GT(v, row.range.min) << row.flag;
        }
        // A range the checks cannot state would pass every value unchecked.
        EXPECT_TRUE(std::isfinite(row.range.max) || row.range.min == 0.0) << row.flag;
    }
}

}  // namespace

TEST(ParametersPage, MatchesTheTables) {
    const std::string on_disk = parameters_page_on_disk();
    ASSERT_FALSE(on_disk.empty()) << "docs/parameters.md is missing";
    EXPECT_EQ(on_disk, choreoseg::cli::parameters_markdown())
        << "docs/parameters.md is stale: build/tools/choreoseg help-parameters --markdown > docs/parameters.md";
}

TEST(ParametersPage, EveryRowNamesAFlagOnceWithItsDefaultInRange) {
    std::set<std::string> flags;
    expect_table_consistent(choreoseg::cli::segment_param_table(), flags);
    expect_table_consistent(choreoseg::cli::detector_param_table(), flags);
    expect_table_consistent(choreoseg::cli::tracker_param_table(), flags);
    EXPECT_GT(flags.size(), 40u);
}

TEST(ParametersPage, ListsEveryFlagWithItsDefault) {
    const std::string page = choreoseg::cli::parameters_markdown();
    EXPECT_NE(page.find("| `--symmetry-threshold-deg` | `theta_dif_threshold_deg` | deg | 0 to 180 | 20 |"),
              std::string::npos);
    EXPECT_NE(page.find("| `--snap-window-beats` | `snap_window_beats` | beats | 0 to 0.5 | 0.25 |"), std::string::npos);
    EXPECT_NE(page.find("| `--learned-decision`, `--no-learned-decision` | `learned_decision` | switch | on or off | on |"),
              std::string::npos);
    // The beat tracker's tunables, with the defaults of audio::AnalysisOptions.
    EXPECT_NE(page.find("| `--min-bpm` | `min_bpm` | BPM | 10 to 1000 | 50 |"), std::string::npos);
    EXPECT_NE(page.find("| `--min-onset-flux` | `min_onset_flux` | nepers | 0 to 1000 | 1.5 |"), std::string::npos);
    EXPECT_NE(page.find("| `--tempo-prior-width-octaves` | `tempo_prior_width_octaves` | octaves | 0.05 to 10 | 0.9 |"),
              std::string::npos);
}
