// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/repetition.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace choreoseg::motion {

namespace {

// Rows of the pose track at fractional frames, linearly interpolated, clamped into the take.
Eigen::RowVectorXf pose_at(const ShapeTrack& pose, double frame) {
    const auto last = static_cast<double>(pose.frame_count() - 1);
    const double f = std::clamp(frame, 0.0, last);
    const auto a = static_cast<Eigen::Index>(std::floor(f));
    const Eigen::Index b = std::min<Eigen::Index>(a + 1, static_cast<Eigen::Index>(last));
    const auto t = static_cast<float>(f - static_cast<double>(a));
    return (1.0f - t) * pose.positions.row(a) + t * pose.positions.row(b);
}

// One row per beat: the pose and its velocity (per beat) at samples_per_beat instants, each
// column standardised over the take so that no joint or axis dominates by its range alone.
Eigen::MatrixXf beat_descriptors(const ShapeTrack& pose, const std::vector<double>& beat_frames, int sub) {
    const auto nb = static_cast<Eigen::Index>(beat_frames.size());
    const Eigen::Index dims = pose.positions.cols();
    Eigen::MatrixXf s(nb * sub, 2 * dims);
    for (Eigen::Index i = 0; i < nb; ++i) {
        const auto ii = static_cast<std::size_t>(i);
        const double step = ii + 1 < beat_frames.size() ? beat_frames[ii + 1] - beat_frames[ii]
                                                        : beat_frames[ii] - beat_frames[ii - 1];
        for (int k = 0; k < sub; ++k)
            s.block(i * sub + k, 0, 1, dims) = pose_at(pose, beat_frames[ii] + step * k / sub);
    }
    const Eigen::Index n = s.rows();
    for (Eigen::Index r = 0; r < n; ++r) {
        const Eigen::Index a = std::max<Eigen::Index>(0, r - 1), b = std::min<Eigen::Index>(n - 1, r + 1);
        s.block(r, dims, 1, dims) =
            (s.block(b, 0, 1, dims) - s.block(a, 0, 1, dims)) * (static_cast<float>(sub) / static_cast<float>(b - a));
    }
    for (Eigen::Index c = 0; c < s.cols(); ++c) {
        const float mean = s.col(c).mean();
        s.col(c).array() -= mean;
        const float sd = std::sqrt(s.col(c).squaredNorm() / static_cast<float>(n));
        if (sd > 1e-9f) s.col(c) /= sd;
        else s.col(c).setZero();
    }
    // Row-major reshape: beat i's samples side by side.
    Eigen::MatrixXf out(nb, sub * s.cols());
    for (Eigen::Index i = 0; i < nb; ++i)
        for (int k = 0; k < sub; ++k) out.block(i, k * s.cols(), 1, s.cols()) = s.row(i * sub + k);
    return out;
}

// Calls f(i, distances from beat i to every beat) for i in order, a block of rows at a time so
// that a long take never holds its whole beats x beats matrix.
template <class F>
void for_each_distance_row(const Eigen::MatrixXf& d, F&& f) {
    constexpr Eigen::Index kBlockRows = 64;  // one matrix product per block, not one per beat
    const Eigen::Index nb = d.rows();
    const Eigen::VectorXf sq = d.rowwise().squaredNorm();
    Eigen::RowVectorXf row(nb);
    for (Eigen::Index i0 = 0; i0 < nb; i0 += kBlockRows) {
        const Eigen::Index m = std::min(kBlockRows, nb - i0);
        const Eigen::MatrixXf gram = d.middleRows(i0, m) * d.transpose();
        for (Eigen::Index r = 0; r < m; ++r) {
            const Eigen::Index i = i0 + r;
            row = ((sq.transpose().array() + sq[i]) - 2.0f * gram.row(r).array()).max(0.0f).sqrt();
            f(i, row);
        }
    }
}

}  // namespace

std::vector<double> repetition_change(const ShapeTrack& pose, const std::vector<double>& beat_frames,
                                      const RepetitionParams& p) {
    const std::size_t nb = beat_frames.size();
    std::vector<double> out(nb, 0.0);
    const auto lag = static_cast<std::size_t>(std::ceil(std::max(1.0, p.min_lag_beats)));
    if (nb < lag + 2 || pose.frame_count() < 2 || p.samples_per_beat < 1 || !(p.similarity_width > 0.0))
        return out;
    const Eigen::MatrixXf d = beat_descriptors(pose, beat_frames, p.samples_per_beat);

    // The take's typical distance between two beats: the median over (at most about a
    // million, evenly strided) pairs.
    constexpr std::uint64_t kMaxMedianPairs = 1'000'000;
    const std::uint64_t pairs = static_cast<std::uint64_t>(nb) * (nb - 1) / 2;
    const std::uint64_t stride = std::max<std::uint64_t>(1, pairs / kMaxMedianPairs);
    std::vector<float> sample;
    std::uint64_t k = 0;
    for_each_distance_row(d, [&](Eigen::Index i, const Eigen::RowVectorXf& row) {
        for (Eigen::Index j = i + 1; j < row.size(); ++j)
            if (k++ % stride == 0) sample.push_back(row[j]);
    });
    auto mid = sample.begin() + static_cast<std::ptrdiff_t>(sample.size() / 2);
    std::nth_element(sample.begin(), mid, sample.end());
    const double median = *mid;
    if (!(median > 0.0)) return out;  // a frozen take: every beat alike, nothing repeats
    const auto inv_width = static_cast<float>(1.0 / (p.similarity_width * median));

    Eigen::RowVectorXf prev, sim;
    for_each_distance_row(d, [&](Eigen::Index i, const Eigen::RowVectorXf& row) {
        sim = (-(row.array() * inv_width).square()).exp();
        if (i > 0) {
            const auto ii = static_cast<std::size_t>(i);
            float best = 0.0f;
            for (std::size_t j = 1; j < nb; ++j) {
                if ((j > ii ? j - ii : ii - j) < lag) continue;
                best = std::max(best, std::abs(sim[static_cast<Eigen::Index>(j)] - prev[static_cast<Eigen::Index>(j - 1)]));
            }
            out[ii] = best;
        }
        std::swap(prev, sim);
    });
    return out;
}

}  // namespace choreoseg::motion
