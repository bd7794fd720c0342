// SPDX-License-Identifier: GPL-3.0-or-later
// The learned beat and downbeat activation: a small temporal convolutional network (after
// Boeck & Davies, ISMIR 2019/2020) over the log filterbank, run with Eigen. Weights come
// from tools/train/train_beat_tcn.py; the shipped ones are compiled into the binary.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "log_filterbank.h"

namespace choreoseg::audio {

// Per-frame probabilities at the spectrogram's frame rate.
struct BeatActivations {
    double frame_rate_hz = 100.0;
    std::vector<float> beat;
    std::vector<float> downbeat;
};

class BeatActivationModel {
  public:
    // Parses a weights file (format: tools/train/beat_tcn.py). Throws DecodeError naming
    // `name` when it is missing, truncated or not a weights file.
    static BeatActivationModel from_file(const std::string& path);
    static BeatActivationModel from_bytes(const unsigned char* data, std::size_t size,
                                          const std::string& name);
    // The weights compiled into the binary (data/models/beat_tcn_v1.bin at build time).
    static BeatActivationModel shipped();

    int bands() const { return bands_; }
    // Throws std::invalid_argument when the spectrogram's band count differs from the model's.
    BeatActivations run(const Spectrogram& s) const;

  private:
    struct Conv {
        int dilation = 1;
        std::vector<Eigen::MatrixXf> taps;  // one (out x in) matrix per kernel offset
        Eigen::VectorXf bias;
    };
    // out = bias + sum_j taps[j] * in(:, t + (j - k/2) * dilation), zero outside the input.
    static Eigen::MatrixXf apply(const Conv& c, const Eigen::MatrixXf& in);

    int bands_ = 0;
    Eigen::VectorXf mean_, inv_std_;  // standardisation of [bands, flux]
    Conv front_;
    std::vector<Conv> layers_;  // residual, ELU
    Conv head_;                 // 1x1, two logits: beat, downbeat
};

}  // namespace choreoseg::audio
