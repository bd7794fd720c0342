// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg-tempo-candidates LIST OUT.tsv [--min-bpm B] [--max-bpm B] [--activation dsp|net]`:
// for every line "ID<TAB>AUDIO" of LIST, the tempo-level candidates of free listening and
// their features, exactly as `choreoseg beats` computes them (TempoEstimator::level_candidates
// on the same activation), one row "ID BPM FEATURE..." per candidate. The fit script
// (fit_tempo_level.py) reads this. Exit 1 naming the file on bad input, 2 on bad usage.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <numeric>
#include <string>
#include <vector>

#include "beat_activation.h"
#include "choreoseg/audio/analyze.h"
#include "decoder.h"
#include "grid_decoder.h"
#include "log_filterbank.h"
#include "novelty.h"
#include "onset_features.h"
#include "tempo.h"

namespace ca = choreoseg::audio;

namespace {
int usage() {
    std::cerr << "usage: choreoseg-tempo-candidates LIST OUT.tsv [--min-bpm B] [--max-bpm B]"
                 " [--activation dsp|net]  (LIST: lines ID<TAB>AUDIO)\n";
    return 2;
}

// The activation the tracker's tempo stage reads, and the band curves beside it.
std::vector<float> activation_of(const std::string& audio, bool net, ca::TempoBands& bands) {
    ca::OnsetAnalyzer onsets;
    ca::LogFilterbank fb;
    std::vector<std::string> warnings;
    ca::decode_file(
        audio, onsets.params().sample_rate_hz,
        [&](const float* s, std::size_t n) {
            onsets.push(s, n);
            if (net) fb.push(s, n);
        },
        warnings);
    const auto f = onsets.finish();
    const ca::AnalysisOptions defaults;
    bands = ca::tempo_bands(f);
    if (!net) {
        ca::NoveltyParams np;
        np.smooth_sd_s = defaults.tunables.novelty_smooth_s;
        return ca::combine_novelty(f, np);
    }
    static const auto model = ca::BeatActivationModel::shipped();
    auto act = model.run(fb.finish()).beat;
    const double mean = act.empty() ? 0.0
                                    : std::accumulate(act.begin(), act.end(), 0.0) /
                                          static_cast<double>(act.size());
    if (mean > 0)
        for (auto& v : act) v = static_cast<float>(v / mean);
    bands = {};  // the learned path reads its activation only
    return act;
}
}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) return usage();
    double min_bpm = ca::AnalysisOptions{}.min_bpm, max_bpm = ca::AnalysisOptions{}.max_bpm;
    bool net = false;
    for (int i = 3; i < argc; ++i) {
        const std::string a = argv[i];
        if (i + 1 >= argc) return usage();
        const std::string v = argv[++i];
        try {
            if (a == "--min-bpm") min_bpm = std::stod(v);
            else if (a == "--max-bpm") max_bpm = std::stod(v);
            else if (a == "--activation" && (v == "dsp" || v == "net")) net = v == "net";
            else return usage();
        } catch (const std::exception&) {
            return usage();
        }
    }
    if (!(min_bpm > 0) || !(max_bpm > min_bpm)) return usage();
    std::ifstream list(argv[1]);
    if (!list) {
        std::cerr << "choreoseg-tempo-candidates: " << argv[1] << ": cannot read\n";
        return 1;
    }
    const std::string out_path = argv[2], tmp = out_path + ".tmp";
    std::ofstream out(tmp);
    out << "id\tbpm";
    for (auto n : ca::kTempoFeatureNames) out << "\t" << n;
    out << "\n";
    std::string line;
    int lineno = 0;
    const ca::TempoParams tp;
    const ca::TempoEstimator tempo(100.0, min_bpm, max_bpm, tp);
    while (std::getline(list, line)) {
        ++lineno;
        if (line.empty() || line[0] == '#') continue;
        const auto tab = line.find('\t');
        if (tab == std::string::npos) {
            std::cerr << "choreoseg-tempo-candidates: " << argv[1] << ":" << lineno
                      << ": expected ID<TAB>AUDIO\n";
            return 1;
        }
        const std::string id = line.substr(0, tab), audio = line.substr(tab + 1);
        ca::TempoBands bands;
        std::vector<float> act;
        try {
            act = activation_of(audio, net, bands);
        } catch (const std::exception& e) {
            std::cerr << "choreoseg-tempo-candidates: " << e.what() << "\n";
            return 1;
        }
        for (const auto& c : tempo.level_candidates(act, bands)) {
            out << id << "\t" << c.bpm;
            for (double x : c.features) out << "\t" << x;
            out << "\n";
        }
    }
    out.close();
    if (!out.good() || std::rename(tmp.c_str(), out_path.c_str()) != 0) {
        std::cerr << "choreoseg-tempo-candidates: " << out_path << ": cannot write\n";
        return 1;
    }
    return 0;
}
