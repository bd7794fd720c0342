// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/dwm_config.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "choreoseg/motion/parse_error.h"
#include "text_file.h"

namespace choreoseg::motion {

namespace {
// config.json holds two numbers; anything much larger is not one.
constexpr std::uintmax_t kMaxConfigBytes = 64 * 1024;

long integer_field(const nlohmann::json& j, const char* key, const std::string& path) {
    if (!j.contains(key) || !j[key].is_number_integer())
        throw ParseError(path, std::string("\"") + key + "\" must be an integer (music frame at 25 fps)");
    return j[key].get<long>();
}
}  // namespace

std::optional<DwmConfig> read_dwm_config_beside(const std::string& skeleton_path) {
    namespace fs = std::filesystem;
    const fs::path config = fs::path(skeleton_path).parent_path() / "config.json";
    std::error_code ec;
    if (!fs::is_regular_file(config, ec)) return std::nullopt;
    const std::string path = config.string();
    if (fs::file_size(config, ec) > kMaxConfigBytes) throw ParseError(path, "too large for a Dance-with-Melody config.json");
    const std::string text = read_text_file(path);
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception&) {
        throw ParseError(path, "invalid JSON");
    }
    if (!j.is_object()) throw ParseError(path, "expected {\"start_position\": N, \"end_position\": M}");
    DwmConfig c;
    c.path = path;
    c.start_position = integer_field(j, "start_position", path);
    c.end_position = integer_field(j, "end_position", path);
    if (c.start_position < 0 || c.end_position <= c.start_position)
        throw ParseError(path, "end_position must be after start_position (and start_position >= 0)");
    return c;
}

}  // namespace choreoseg::motion
