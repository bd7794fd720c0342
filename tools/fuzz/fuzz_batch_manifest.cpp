// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzzes the batch manifest reader (CSV with a header) in both batch modes.
#include <cmath>
#include <cstdint>
#include <set>
#include <string>

#include "choreoseg/batch_manifest.h"
#include "choreoseg/cli_common.h"
#include "fuzz_check.h"

namespace ba = choreoseg::cli::batch;

namespace {

// A manifest in a directory, so relative paths are resolved against it.
const std::string kName = "fuzzdir/manifest.csv";

void check(const std::string& text, ba::BatchMode mode) {
    try {
        const auto items = ba::parse_manifest(text, kName, mode);
        std::set<std::string> ids;
        for (std::size_t i = 0; i < items.size(); ++i) {
            const ba::BatchItem& it = items[i];
            FUZZ_CHECK(it.index == i);
            // Every accepted id can name a result file in the output directory.
            bool id_ok = true;
            try {
                ba::check_item_id(it.id, kName);
            } catch (const choreoseg::cli::InputError&) {
                id_ok = false;
            }
            FUZZ_CHECK(id_ok);
            FUZZ_CHECK(ids.insert(it.id).second);
            FUZZ_CHECK(!it.audio.empty());
            FUZZ_CHECK(mode == ba::BatchMode::BeatsOnly || !it.mocap.empty());
            if (it.offset_s) FUZZ_CHECK(std::isfinite(*it.offset_s));
            if (it.bpm) FUZZ_CHECK(std::isfinite(*it.bpm) && *it.bpm > 0);
            if (it.check_bpm) FUZZ_CHECK(std::isfinite(*it.check_bpm) && *it.check_bpm > 0);
            if (it.meter) FUZZ_CHECK(*it.meter >= 2 && *it.meter <= 12);
        }
    } catch (const choreoseg::cli::InputError& e) {
        const std::string what = e.what();
        FUZZ_CHECK(what.rfind(kName, 0) == 0);
        // One line: an id or a field quoted in the message must not carry a line break.
        FUZZ_CHECK(what.find('\n') == std::string::npos);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    check(text, ba::BatchMode::Segment);
    check(text, ba::BatchMode::BeatsOnly);
    return 0;
}
