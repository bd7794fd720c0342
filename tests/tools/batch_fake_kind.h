// SPDX-License-Identifier: GPL-3.0-or-later
// A stand-in ItemKind for the batch engine's tests: its outcome is decided by the item id,
// so each test states exactly what every item must end as.
//   id contains "fail"     -> throws (a corrupt file)
//   id contains "mismatch" -> bpm_mismatch, estimate twice the manual BPM
//   otherwise              -> ok, tempo = bpm column or 120, segments = index % 7 + 1,
//                             and P/R/F1 = 0.5/1.0/0.6667 when a truth file is named
// The result file records what recall needs, as the real kinds' JSON does.
#pragma once

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "choreoseg/batch_item.h"
#include "choreoseg/cli_common.h"

namespace choreoseg::test {

struct FakeKind {
    std::atomic<int> calls{0};
    std::atomic<int> in_flight{0};
    std::atomic<int> max_in_flight{0};
    std::chrono::milliseconds work_time{0};

    cli::batch::ItemKind kind() {
        using namespace cli::batch;
        ItemKind k;
        k.result_suffix = ".fake.json";
        k.run = [this](const BatchItem& item, const std::atomic<bool>&) {
            ++calls;
            const int now = ++in_flight;
            int seen = max_in_flight.load();
            while (now > seen && !max_in_flight.compare_exchange_weak(seen, now)) {
            }
            if (work_time.count() > 0) std::this_thread::sleep_for(work_time);
            --in_flight;
            if (item.id.find("fail") != std::string::npos)
                throw cli::InputError(item.audio + ": corrupt file");
            ItemResult r;
            const double manual = item.check_bpm.value_or(100.0);
            if (item.id.find("mismatch") != std::string::npos) {
                r.status = ItemStatus::BpmMismatch;
                r.tempo_bpm = 2.0 * manual;
                r.manual_bpm = manual;
                r.bpm_relation = "double";
            } else {
                r.status = ItemStatus::Ok;
                r.tempo_bpm = item.bpm.value_or(120.0);
                if (item.check_bpm) {
                    r.manual_bpm = *item.check_bpm;
                    r.bpm_relation = "same";
                }
            }
            r.segments = item.index % 7 + 1;
            if (!item.truth.empty()) {
                r.precision = 0.5;
                r.recall = 1.0;
                r.f1 = 2.0 / 3.0;
            }
            nlohmann::json j{{"id", item.id},
                             {"status", status_name(r.status)},
                             {"tempo", *r.tempo_bpm},
                             {"segments", *r.segments},
                             {"scored", r.f1.has_value()}};
            if (r.manual_bpm) j["check"] = {{"manual", *r.manual_bpm}, {"relation", r.bpm_relation}};
            r.result_json = j.dump();
            return r;
        };
        k.recall = [](const BatchItem& item, const nlohmann::json& j) {
            ItemResult r;
            if (j.at("id") != item.id) throw std::runtime_error("result of another item");
            r.status = *parse_status(j.at("status").get<std::string>());
            r.tempo_bpm = j.at("tempo").get<double>();
            r.segments = j.at("segments").get<std::size_t>();
            if (j.contains("check")) {
                r.manual_bpm = j["check"]["manual"].get<double>();
                r.bpm_relation = j["check"]["relation"].get<std::string>();
            }
            if (j.at("scored").get<bool>()) {
                r.precision = 0.5;
                r.recall = 1.0;
                r.f1 = 2.0 / 3.0;
            }
            return r;
        };
        return k;
    }
};

}  // namespace choreoseg::test
