// SPDX-License-Identifier: GPL-3.0-or-later
// A switch is a flag with its negation (`--repetition-gates-cues`, `--no-repetition-gates-cues`);
// the older spelling with a value ("--repetition-gates-cues false") keeps its meaning.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "segment_fixture.h"
#include "support/test_support.h"

using choreoseg::test::run_cli;
using choreoseg::test::TempDir;
using nlohmann::json;

namespace {

struct SwitchInputs {
    TempDir dir;
    std::string bvh = (dir / "dance.bvh").string();
    SwitchInputs() { choreoseg::test::write_bvh_file(bvh, choreoseg::test::stepping_dancer(300)); }
};

// The echoed value of `key` after `segment BVH --bpm 120 ARGS...`; exit 0 is required.
json echoed(const SwitchInputs& in, const std::vector<std::string>& args, const std::string& key) {
    std::vector<std::string> all{"segment", in.bvh, "--bpm", "120"};
    all.insert(all.end(), args.begin(), args.end());
    const auto r = run_cli(all);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.exit_code == 0 ? json::parse(r.out)["parameters"][key] : json();
}

}  // namespace

TEST(SwitchFlags, NegationAndEverySpellingOfAValueSetTheSwitch) {
    SwitchInputs in;
    const std::string key = "repetition_gates_cues";
    EXPECT_EQ(echoed(in, {}, key), true);  // the default, so the spellings below change something
    EXPECT_EQ(echoed(in, {"--no-repetition-gates-cues"}, key), false);
    EXPECT_EQ(echoed(in, {"--repetition-gates-cues", "false"}, key), false);
    EXPECT_EQ(echoed(in, {"--repetition-gates-cues", "OFF"}, key), false);
    EXPECT_EQ(echoed(in, {"--repetition-gates-cues=0"}, key), false);
    EXPECT_EQ(echoed(in, {"--no-repetition-gates-cues", "--repetition-gates-cues"}, key), true);
    EXPECT_EQ(echoed(in, {"--learned-decision", "false"}, "learned_decision"), false);
    EXPECT_EQ(echoed(in, {"--no-drop-unsnapped-footsteps"}, "drop_unsnapped_footsteps"), false);
}

TEST(SwitchFlags, AFlagBeforeTheTakeDoesNotSwallowIt) {
    SwitchInputs in;
    const auto r = run_cli({"segment", "--no-learned-decision", in.bvh, "--bpm", "120"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(json::parse(r.out)["parameters"]["learned_decision"], false);
    const auto on = run_cli({"segment", "--learned-decision", in.bvh, "--bpm", "120"});
    ASSERT_EQ(on.exit_code, 0) << on.err;
    EXPECT_EQ(json::parse(on.out)["parameters"]["learned_decision"], true);
}

TEST(SwitchFlags, AWordThatIsNotATruthValueIsRefused) {
    SwitchInputs in;
    const auto r = run_cli({"segment", in.bvh, "--bpm", "120", "--learned-decision", "maybe"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("maybe"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
}

TEST(SwitchFlags, HelpListsBothNamesAndTheDefault) {
    for (const char* sub : {"segment", "report", "plot", "batch"}) {
        const auto r = run_cli({sub, "--help"});
        ASSERT_EQ(r.exit_code, 0) << sub;
        EXPECT_NE(r.out.find("--learned-decision, --no-learned-decision"), std::string::npos)
            << sub;
        EXPECT_NE(r.out.find("(default: on)"), std::string::npos) << sub;
        EXPECT_EQ(r.out.find("BOOLEAN"), std::string::npos)
            << sub << ": a switch still takes a value\n"
            << r.out;
        EXPECT_EQ(r.out.find("{false}"), std::string::npos) << sub;
    }
}
