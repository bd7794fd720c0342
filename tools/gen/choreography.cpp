// SPDX-License-Identifier: GPL-3.0-or-later
#include "gen/choreography.h"

#include <array>
#include <stdexcept>

#include "gen/rng.h"

namespace choreoseg::gen {

namespace {
constexpr int kBeatsPerEightCount = 8;
// Ways to split an 8-count into primitives: not every boundary is an 8-count.
const std::vector<std::vector<int>> kSplits = {{8},       {4, 4},    {2, 6}, {6, 2},
                                               {4, 2, 2}, {2, 2, 4}, {8},    {4, 4}};
constexpr std::array<ArmPhrase, 3> kSymmetric = {ArmPhrase::sym_raise, ArmPhrase::sym_pump,
                                                 ArmPhrase::sym_reach};
constexpr std::array<ArmPhrase, 4> kAsymmetric = {ArmPhrase::left_raise, ArmPhrase::right_pump,
                                                  ArmPhrase::contrast, ArmPhrase::alternate_pump};
constexpr std::array<int, 3> kIntervals = {0, 1, 2};
// Redraw budget when a draw misses a required feature; far more than ever needed.
constexpr int kMaxDraws = 1000;

Choreography draw(const ChoreographyOptions& opt, Rng& rng) {
    Choreography c;
    int beat = 0;
    for (int e = 0; e < opt.eight_counts; ++e) {
        const auto& split =
            kSplits[static_cast<std::size_t>(rng.integer(0, static_cast<int>(kSplits.size()) - 1))];
        for (std::size_t i = 0; i < split.size(); ++i) {
            Primitive p;
            p.start_beat = beat;
            p.beats = split[i];
            const bool sym = rng.chance(0.5);
            p.arms = sym ? kSymmetric[static_cast<std::size_t>(rng.integer(0, 2))]
                         : kAsymmetric[static_cast<std::size_t>(rng.integer(0, 3))];
            p.step_interval = kIntervals[static_cast<std::size_t>(rng.integer(0, 2))];
            if (i > 0) {
                // Inside an 8-count a boundary must be visible in the motion: change the
                // symmetry, the stepping, or both.
                const Primitive& prev = c.primitives.back();
                const int what = rng.integer(0, 2);
                if (what != 1 && is_symmetric(p.arms) == is_symmetric(prev.arms)) {
                    p.arms = is_symmetric(prev.arms)
                                 ? kAsymmetric[static_cast<std::size_t>(rng.integer(0, 3))]
                                 : kSymmetric[static_cast<std::size_t>(rng.integer(0, 2))];
                }
                if (what != 0 && p.step_interval == prev.step_interval) {
                    p.step_interval = kIntervals[static_cast<std::size_t>(
                        (prev.step_interval + rng.integer(1, 2)) % 3)];
                }
            }
            // A 2-beat phrase is too short for a 4-beat arm cycle; use the 2-beat pump instead.
            if (p.beats % 4 != 0 && p.arms != ArmPhrase::sym_pump &&
                p.arms != ArmPhrase::right_pump) {
                p.arms = is_symmetric(p.arms) ? ArmPhrase::sym_pump : ArmPhrase::right_pump;
            }
            c.primitives.push_back(p);
            beat += p.beats;
        }
    }
    c.total_beats = beat;
    return c;
}

bool has_required_variety(const Choreography& c) {
    bool sym = false, asym = false, every_beat = false, every_two = false, change_inside = false,
         short_phrase = false;
    for (std::size_t i = 0; i < c.primitives.size(); ++i) {
        const Primitive& p = c.primitives[i];
        sym |= is_symmetric(p.arms);
        asym |= !is_symmetric(p.arms);
        every_beat |= p.step_interval == 1;
        every_two |= p.step_interval == 2;
        short_phrase |= p.beats == 2 || p.beats == 6;
        if (i > 0 && p.start_beat % kBeatsPerEightCount != 0 &&
            p.step_interval != c.primitives[i - 1].step_interval && p.step_interval != 0 &&
            c.primitives[i - 1].step_interval != 0)
            change_inside = true;
    }
    return sym && asym && every_beat && every_two && change_inside && short_phrase;
}
}  // namespace

const char* arm_phrase_name(ArmPhrase a) {
    switch (a) {
        case ArmPhrase::rest:
            return "rest";
        case ArmPhrase::sym_raise:
            return "sym_raise";
        case ArmPhrase::sym_pump:
            return "sym_pump";
        case ArmPhrase::sym_reach:
            return "sym_reach";
        case ArmPhrase::left_raise:
            return "left_raise";
        case ArmPhrase::right_pump:
            return "right_pump";
        case ArmPhrase::contrast:
            return "contrast";
        case ArmPhrase::alternate_pump:
            return "alternate_pump";
    }
    return "?";
}

bool is_symmetric(ArmPhrase a) {
    return a == ArmPhrase::rest || a == ArmPhrase::sym_raise || a == ArmPhrase::sym_pump ||
           a == ArmPhrase::sym_reach;
}

std::vector<std::string> Boundary::sources() const {
    std::vector<std::string> s;
    if (eight_count) s.emplace_back("eight_count");
    if (symmetry) s.emplace_back("symmetry");
    if (footstep) s.emplace_back("footstep");
    return s;
}

std::vector<Boundary> Choreography::boundaries() const {
    std::vector<Boundary> out;
    for (std::size_t i = 0; i < primitives.size(); ++i) {
        const Primitive& p = primitives[i];
        Boundary b;
        b.beat = p.start_beat;
        b.eight_count = p.start_beat % kBeatsPerEightCount == 0;
        if (i > 0) {
            const Primitive& q = primitives[i - 1];
            b.symmetry = is_symmetric(p.arms) != is_symmetric(q.arms);
            b.footstep = p.step_interval != q.step_interval;
        }
        out.push_back(b);
    }
    if (!primitives.empty()) {
        // The dancer stops on the final downbeat: the closing 8-count start.
        Boundary end;
        end.beat = total_beats;
        end.eight_count = true;
        out.push_back(end);
    }
    return out;
}

void validate(const Choreography& c) {
    int beat = 0;
    for (const Primitive& p : c.primitives) {
        if (p.start_beat != beat || p.beats <= 0)
            throw std::logic_error("primitives do not tile the dance");
        if (p.start_beat / kBeatsPerEightCount !=
            (p.start_beat + p.beats - 1) / kBeatsPerEightCount)
            throw std::logic_error("a primitive spans an 8-count start");
        beat += p.beats;
    }
    if (beat != c.total_beats) throw std::logic_error("total_beats does not match the primitives");
    for (const Boundary& b : c.boundaries())
        if (b.sources().empty())
            throw std::logic_error("boundary at beat " + std::to_string(b.beat) + " has no reason");
}

Choreography make_choreography(const ChoreographyOptions& opt) {
    if (opt.eight_counts < 2)
        throw std::invalid_argument("a choreography needs at least two 8-counts");
    Rng rng(opt.seed);
    for (int attempt = 0; attempt < kMaxDraws; ++attempt) {
        Choreography c = draw(opt, rng);
        if (has_required_variety(c)) {
            validate(c);
            return c;
        }
    }
    throw std::runtime_error("no choreography with the required variety for this seed");
}

}  // namespace choreoseg::gen
