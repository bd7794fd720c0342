// SPDX-License-Identifier: GPL-3.0-or-later
// `choreoseg-features LIST OUTDIR`: for every line "ID<TAB>AUDIO" of LIST, decodes AUDIO to
// the analysis rate and writes OUTDIR/ID.npy, the log filterbank (float32, frames x bands).
// Exit 1 naming the file on any unreadable input, 2 on bad usage.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "decoder.h"
#include "log_filterbank.h"

namespace {
using choreoseg::audio::LogFilterbank;
using choreoseg::audio::Spectrogram;

// NumPy .npy version 1.0: magic, header length, a dict padded so data starts 64-aligned.
bool write_npy(const std::string& path, const Spectrogram& s) {
    std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" +
                         std::to_string(s.frames()) + ", " + std::to_string(s.bands) + "), }";
    const std::size_t total = 10 + header.size() + 1;
    header.append((64 - total % 64) % 64, ' ');
    header.push_back('\n');
    const std::string tmp = path + ".tmp";
    std::ofstream out(tmp, std::ios::binary);
    const auto len = static_cast<std::uint16_t>(header.size());
    out.write("\x93NUMPY\x01\x00", 8);
    const char lenb[2] = {static_cast<char>(len & 0xff), static_cast<char>(len >> 8)};
    out.write(lenb, 2);
    out.write(header.data(), static_cast<std::streamsize>(header.size()));
    out.write(reinterpret_cast<const char*>(s.values.data()),
              static_cast<std::streamsize>(s.values.size() * sizeof(float)));
    out.close();
    return out.good() && std::rename(tmp.c_str(), path.c_str()) == 0;
}
}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: choreoseg-features LIST OUTDIR  (LIST: lines ID<TAB>AUDIO)\n";
        return 2;
    }
    std::ifstream list(argv[1]);
    if (!list) {
        std::cerr << "choreoseg-features: " << argv[1] << ": cannot read\n";
        return 1;
    }
    std::string line;
    int lineno = 0;
    while (std::getline(list, line)) {
        ++lineno;
        if (line.empty() || line[0] == '#') continue;
        const auto tab = line.find('\t');
        if (tab == std::string::npos) {
            std::cerr << "choreoseg-features: " << argv[1] << ":" << lineno
                      << ": expected ID<TAB>AUDIO\n";
            return 1;
        }
        const std::string id = line.substr(0, tab), audio = line.substr(tab + 1);
        LogFilterbank fb;
        std::vector<std::string> warnings;
        try {
            choreoseg::audio::decode_file(
                audio, fb.params().sample_rate_hz,
                [&](const float* s, std::size_t n) { fb.push(s, n); }, warnings);
        } catch (const std::exception& e) {
            std::cerr << "choreoseg-features: " << e.what() << "\n";
            return 1;
        }
        const std::string out = std::string(argv[2]) + "/" + id + ".npy";
        if (!write_npy(out, fb.finish())) {
            std::cerr << "choreoseg-features: " << out << ": cannot write\n";
            return 1;
        }
    }
    return 0;
}
