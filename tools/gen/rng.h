// SPDX-License-Identifier: GPL-3.0-or-later
// A seeded random source whose output is the same on every platform and library: the
// standard distributions are implementation-defined, so we derive our own from mt19937_64
// (whose raw sequence the standard fixes). The committed sample depends on this.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace choreoseg::gen {

class Rng {
  public:
    explicit Rng(std::uint64_t seed) : engine_(seed) {}

    // Uniform in [0, 1), 53 bits.
    double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    // Uniform integer in [lo, hi].
    int integer(int lo, int hi) {
        return lo + static_cast<int>(uniform() * static_cast<double>(hi - lo + 1));
    }
    // Standard normal by Box-Muller (one value per call; simplicity over speed).
    double gaussian() {
        const double u1 = 1.0 - uniform();  // (0, 1]: log stays finite
        const double u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }
    bool chance(double p) { return uniform() < p; }

  private:
    std::mt19937_64 engine_;
};

}  // namespace choreoseg::gen
