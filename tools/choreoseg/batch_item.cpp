// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/batch_item.h"

namespace choreoseg::cli::batch {

const char* status_name(ItemStatus s) {
    switch (s) {
        case ItemStatus::Ok: return "ok";
        case ItemStatus::Failed: return "failed";
        case ItemStatus::Skipped: return "skipped";
        case ItemStatus::BpmMismatch: return "bpm_mismatch";
    }
    return "failed";
}

std::optional<ItemStatus> parse_status(const std::string& name) {
    for (ItemStatus s : {ItemStatus::Ok, ItemStatus::Failed, ItemStatus::Skipped, ItemStatus::BpmMismatch})
        if (name == status_name(s)) return s;
    return std::nullopt;
}

}  // namespace choreoseg::cli::batch
