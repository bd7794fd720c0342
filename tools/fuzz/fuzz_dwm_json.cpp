// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzzes the Dance-with-Melody positions reader (JSON).
#include <cstdint>
#include <string>
#include <string_view>

#include "choreoseg/motion/dwm_json_reader.h"
#include "fuzz_check.h"

namespace mo = choreoseg::motion;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string name = "fuzz.json";
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        (void)mo::parse_dwm_json(text, name);
    } catch (const mo::ParseError& e) {
        const std::string what = e.what();
        FUZZ_CHECK(what.rfind(name, 0) == 0);
        FUZZ_CHECK(what.find('\n') == std::string::npos);
    }
    return 0;
}
