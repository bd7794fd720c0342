// SPDX-License-Identifier: GPL-3.0-or-later
#include "generated_take.h"

#include <memory>

namespace choreoseg::test {

const GeneratedTake& generated_take() {
    static const std::unique_ptr<TempDir> dir = std::make_unique<TempDir>();
    static const GeneratedTake take = [] {
        GeneratedTake t;
        const gen::Sample s = gen::make_sample(t.options);
        gen::write_sample(dir->path().string(), s);
        t.dir = dir->path();
        t.bvh = (t.dir / "dance.bvh").string();
        t.wav = (t.dir / "song.wav").string();
        for (const auto& b : s.truth.at("boundaries")) t.truth_audio_s.push_back(b.at("audio_time_s").get<double>());
        return t;
    }();
    return take;
}

}  // namespace choreoseg::test
