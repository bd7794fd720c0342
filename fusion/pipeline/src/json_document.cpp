// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/pipeline/json_document.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "choreoseg/core/input_limits.h"
#include "choreoseg/core/json_scan.h"
#include "choreoseg/pipeline/pipeline_error.h"

namespace choreoseg::pipeline {

nlohmann::json read_json_document(const std::string& path) {
    require_readable_file(path);
    const std::uint64_t limit = input_limits().max_json_document_bytes;
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    auto too_big = [&](std::uint64_t bytes) {
        char buf[160];
        std::snprintf(buf, sizeof buf, ": file is %.1f MiB, over the %.1f MiB limit for JSON documents",
                      static_cast<double>(bytes) / (1 << 20), static_cast<double>(limit) / (1 << 20));
        return InputError(path + buf);
    };
    if (!ec && size > limit) throw too_big(size);
    // Counted again while reading: a pipe has no size, and a file may grow.
    std::ifstream in(path, std::ios::binary);
    std::string text;
    if (!ec) text.reserve(static_cast<std::size_t>(size));
    char chunk[1 << 16];
    while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
        text.append(chunk, static_cast<std::size_t>(in.gcount()));
        if (text.size() > limit) throw too_big(text.size());
    }
    if (const auto at = json_too_deep_at(text, input_limits().max_json_depth))
        throw InputError(path + ":" + std::to_string(line_of_byte(text, *at)) + ": JSON nested deeper than " +
                         std::to_string(input_limits().max_json_depth) + " levels");
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        const std::size_t byte = e.byte > 0 ? e.byte - 1 : 0;
        throw InputError(path + ":" + std::to_string(line_of_byte(text, byte)) + ": invalid JSON: " +
                         json_error_reason(e.what()));
    } catch (const nlohmann::json::exception& e) {
        throw InputError(path + ": invalid JSON: " + json_error_reason(e.what()));
    }
}

}  // namespace choreoseg::pipeline
