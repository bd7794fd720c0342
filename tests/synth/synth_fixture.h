// SPDX-License-Identifier: GPL-3.0-or-later
// A library made the way users make one: `choreoseg segment` on the bundled sample, its JSON
// beside a copy of the BVH; and helpers to run synth and read its outputs.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/test_support.h"

namespace choreoseg::test {

// A folder with dance.bvh (the sample) and dance.json, segmented with the sample's known grid.
class SampleLibrary {
public:
    explicit SampleLibrary(const std::string& method = "okada") {
        std::filesystem::create_directories(dir());
        std::filesystem::copy_file(source_dir() / "data/sample/dance.bvh", dir() / "dance.bvh");
        const auto r = run_cli({"segment", (dir() / "dance.bvh").string(), "--bpm", "120", "--first-beat", "1",
                                "--offset", "0.25", "--method", method, "-o", (dir() / "dance.json").string()});
        if (r.exit_code != 0) ADD_FAILURE() << "segment failed: " << r.err;
    }
    std::filesystem::path dir() const { return tmp_ / "lib"; }
    const TempDir& tmp() const { return tmp_; }

private:
    TempDir tmp_;
};

inline nlohmann::json read_json_file(const std::filesystem::path& p) { return nlohmann::json::parse(read_file(p)); }

struct SynthRun {
    CliResult cli;
    nlohmann::json plan;
};

// Runs `choreoseg synth` writing OUT.bvh and OUT.json (the plan) into `out_dir`.
inline SynthRun run_synth(const std::filesystem::path& lib, const std::filesystem::path& out_bvh,
                          std::vector<std::string> target) {
    std::vector<std::string> args{"synth", "--library", lib.string(), "-o", out_bvh.string(), "--plan",
                                  out_bvh.string() + ".plan.json"};
    args.insert(args.end(), target.begin(), target.end());
    SynthRun r;
    r.cli = run_cli(args);
    if (r.cli.exit_code == 0) r.plan = read_json_file(out_bvh.string() + ".plan.json");
    return r;
}

}  // namespace choreoseg::test
