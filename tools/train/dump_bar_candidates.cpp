// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg-bar-candidates LIST OUT.jsonl [--net]`: for every line "ID<TAB>AUDIO[<TAB>BEAT_MODEL]"
// of LIST, the default tracker's beats and the bar readings its bar decision weighs, with their
// features, exactly as `choreoseg beats` computes them; one JSON object a line:
// {"id", "beats": [s...], "meter", "first_downbeat", "names": [...], "candidates": [[meter, phase,
// feature...], ...]} ("meter", "first_downbeat": the hand rule's choice). --net also runs the beat
// network (BEAT_MODEL, else the shipped weights) for the learned downbeat cue; the beats stay the
// onset tracker's. The fit script (fit_bar_phase.py) reads this. Exit 1 naming the file on bad
// input, 2 on bad usage.
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>

#include "bar_phase_model.h"
#include "choreoseg/audio/analyze.h"

namespace ca = choreoseg::audio;

namespace {
int usage() {
    std::cerr << "usage: choreoseg-bar-candidates LIST OUT.jsonl [--net]  (LIST: lines ID<TAB>AUDIO[<TAB>BEAT_MODEL])\n";
    return 2;
}

// Any weight above 0 makes the tracker run the network and measure its downbeat cue; the rule's
// own choice is then not the shipped one, so it is only reported without --net.
constexpr double kDumpDownbeatNetWeight = 1.0;

void write_json_string(std::ostream& out, const std::string& s) {
    out << '"';
    for (char c : s) {
        if (c == '"' || c == '\\') out << '\\' << c;
        else if (static_cast<unsigned char>(c) < 0x20) out << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c) << std::dec;
        else out << c;
    }
    out << '"';
}

void write_clip(std::ostream& out, const std::string& id, const ca::AudioAnalysis& a) {
    out << "{\"id\":";
    write_json_string(out, id);
    out << ",\"beats\":[";
    for (std::size_t i = 0; i < a.grid.beats.size(); ++i) out << (i ? "," : "") << a.grid.beats[i];
    const std::size_t first = a.grid.downbeat_indices.empty() ? 0 : a.grid.downbeat_indices.front();
    out << "],\"meter\":" << a.grid.meter << ",\"first_downbeat\":" << first << ",\"names\":[";
    for (std::size_t i = 0; i < ca::kBarFeatureCount; ++i) out << (i ? "," : "") << '"' << ca::kBarFeatureNames[i] << '"';
    out << "],\"candidates\":[";
    for (std::size_t i = 0; i < a.bar_candidates.size(); ++i) {
        const auto& c = a.bar_candidates[i];
        out << (i ? "," : "") << '[' << c.meter << ',' << c.first_downbeat;
        for (double x : c.features) out << ',' << x;
        out << ']';
    }
    out << "]}\n";
}
}  // namespace

int main(int argc, char** argv) {
    if (argc < 3 || argc > 4) return usage();
    bool net = false;
    if (argc == 4) {
        if (std::string(argv[3]) != "--net") return usage();
        net = true;
    }
    std::ifstream list(argv[1]);
    if (!list) {
        std::cerr << "choreoseg-bar-candidates: " << argv[1] << ": cannot read\n";
        return 1;
    }
    const std::string out_path = argv[2], tmp = out_path + ".tmp";
    std::ofstream out(tmp);
    out << std::setprecision(9);
    std::string line;
    int lineno = 0;
    while (std::getline(list, line)) {
        ++lineno;
        if (line.empty() || line[0] == '#') continue;
        const auto tab = line.find('\t');
        if (tab == std::string::npos) {
            std::cerr << "choreoseg-bar-candidates: " << argv[1] << ":" << lineno << ": expected ID<TAB>AUDIO\n";
            return 1;
        }
        const std::string id = line.substr(0, tab);
        std::string audio = line.substr(tab + 1), model;
        if (const auto t2 = audio.find('\t'); t2 != std::string::npos) model = audio.substr(t2 + 1), audio.resize(t2);
        ca::AnalysisOptions o;
        if (net) o.tunables.downbeat_net_weight = kDumpDownbeatNetWeight, o.beat_model = model;
        try {
            write_clip(out, id, ca::analyze_file(audio, o));
        } catch (const std::exception& e) {
            std::cerr << "choreoseg-bar-candidates: " << e.what() << "\n";
            return 1;
        }
    }
    out.close();
    if (!out.good() || std::rename(tmp.c_str(), out_path.c_str()) != 0) {
        std::cerr << "choreoseg-bar-candidates: " << out_path << ": cannot write\n";
        return 1;
    }
    return 0;
}
