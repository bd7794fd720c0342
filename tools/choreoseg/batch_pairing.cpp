// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/batch_pairing.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <map>

#include "choreoseg/cli_common.h"
#include "choreoseg/motion/mocap_formats.h"

namespace choreoseg::cli::batch {

namespace {

namespace fs = std::filesystem;

// In order of preference when one stem has several songs: lossless first.
constexpr std::array<const char*, 4> kAudioExtensions{".wav", ".flac", ".ogg", ".mp3"};

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// Rank of an audio extension in kAudioExtensions, or -1.
int audio_rank(const std::string& ext) {
    for (std::size_t i = 0; i < kAudioExtensions.size(); ++i)
        if (ext == kAudioExtensions[i]) return static_cast<int>(i);
    return -1;
}

bool is_mocap(const std::string& ext) {
    static const std::vector<std::string> kMocap = motion::batch_mocap_extensions();
    return std::find(kMocap.begin(), kMocap.end(), ext) != kMocap.end();
}

std::string mocap_extension_list() {
    std::string out;
    for (const auto& e : motion::batch_mocap_extensions()) out += (out.empty() ? "" : "/") + e;
    return out;
}

bool hidden(const fs::path& rel) {
    for (const auto& part : rel)
        if (!part.empty() && part.string().front() == '.' && part != "." && part != "..") return true;
    return false;
}

std::string id_of(const fs::path& rel) {
    std::string id;
    const fs::path stem_path = rel.parent_path() / rel.stem();
    for (const auto& part : stem_path) {
        if (part.empty()) continue;
        if (!id.empty()) id.push_back('.');
        id += part.string();
    }
    return id;
}

struct Stem {
    std::vector<fs::path> mocap;
    std::vector<std::pair<int, fs::path>> audio;  // rank, path
};

void add_file(std::map<std::string, Stem>& stems, const fs::path& root, const fs::path& file) {
    const fs::path rel = file.lexically_relative(root);
    if (hidden(rel)) return;
    const std::string ext = lower(file.extension().string());
    if (is_mocap(ext)) {
        stems[id_of(rel)].mocap.push_back(file);
    } else if (const int rank = audio_rank(ext); rank >= 0) {
        stems[id_of(rel)].audio.emplace_back(rank, file);
    }
}

}  // namespace

PairingResult pair_directory(const std::string& dir, bool recursive, BatchMode mode) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw InputError(dir + ": not a directory");
    const fs::path root(dir);
    std::map<std::string, Stem> stems;
    try {
        if (recursive) {
            for (const auto& e : fs::recursive_directory_iterator(root))
                if (e.is_regular_file()) add_file(stems, root, e.path());
        } else {
            for (const auto& e : fs::directory_iterator(root))
                if (e.is_regular_file()) add_file(stems, root, e.path());
        }
    } catch (const fs::filesystem_error& e) {
        throw InputError(dir + ": cannot list: " + e.code().message());
    }

    PairingResult out;
    for (auto& [id, stem] : stems) {
        std::sort(stem.audio.begin(), stem.audio.end());
        std::sort(stem.mocap.begin(), stem.mocap.end());
        if (stem.mocap.size() > 1 && mode == BatchMode::Segment)
            throw InputError(stem.mocap[1].string() + ": same id \"" + id + "\" as " + stem.mocap[0].string());
        for (std::size_t i = 1; i < stem.audio.size(); ++i) {
            if (stem.audio[i].first == stem.audio[0].first)
                throw InputError(stem.audio[i].second.string() + ": same id \"" + id + "\" as " +
                                 stem.audio[0].second.string());
            out.warnings.push_back(stem.audio[i].second.string() + ": ignored, " +
                                   stem.audio[0].second.string() + " has the same stem");
        }
        BatchItem item;
        item.id = id;
        if (mode == BatchMode::BeatsOnly) {
            if (stem.audio.empty()) continue;
            item.audio = stem.audio[0].second.string();
        } else {
            if (stem.mocap.empty()) {
                out.warnings.push_back(stem.audio[0].second.string() + ": ignored, no " + mocap_extension_list() +
                                       " with the same stem");
                continue;
            }
            item.mocap = stem.mocap[0].string();
            if (stem.audio.empty()) {
                item.listing_error = item.mocap + ": no audio file with the same stem (.wav, .flac, .ogg, .mp3)";
            } else {
                item.audio = stem.audio[0].second.string();
            }
        }
        item.index = out.items.size();
        out.items.push_back(std::move(item));
    }
    return out;
}

}  // namespace choreoseg::cli::batch
