// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/motion/repetition.h"

#include <algorithm>
#include <cmath>

namespace choreoseg::motion {

namespace {

// The shape at a fractional frame, linearly interpolated, clamped into the take.
Eigen::RowVectorXf shape_at(const ShapeTrack& shape, double frame) {
    const auto last = static_cast<double>(shape.frame_count() - 1);
    const double f = std::clamp(frame, 0.0, last);
    const auto a = static_cast<Eigen::Index>(std::floor(f));
    const Eigen::Index b = std::min<Eigen::Index>(a + 1, static_cast<Eigen::Index>(last));
    const auto t = static_cast<float>(f - static_cast<double>(a));
    return (1.0f - t) * shape.positions.row(a) + t * shape.positions.row(b);
}

// One row per beat: the pose and its velocity (per beat) at samples_per_beat instants, each
// column standardised over the take so that no joint or axis dominates by its range alone.
Eigen::MatrixXf beat_descriptors(const ShapeTrack& shape, const std::vector<double>& beat_frames, int sub) {
    const auto nb = static_cast<Eigen::Index>(beat_frames.size());
    const Eigen::Index dims = shape.positions.cols();
    Eigen::MatrixXf s(nb * sub, 2 * dims);
    for (Eigen::Index i = 0; i < nb; ++i) {
        const auto ii = static_cast<std::size_t>(i);
        const double step = ii + 1 < beat_frames.size() ? beat_frames[ii + 1] - beat_frames[ii]
                                                        : beat_frames[ii] - beat_frames[ii - 1];
        for (int k = 0; k < sub; ++k)
            s.block(i * sub + k, 0, 1, dims) = shape_at(shape, beat_frames[ii] + step * k / sub);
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

// Distances from beat i to every beat, `sq` holding each row's squared norm.
Eigen::MatrixXf distance_rows(const Eigen::MatrixXf& rows, const Eigen::VectorXf& rows_sq, const Eigen::MatrixXf& d,
                              const Eigen::VectorXf& sq) {
    Eigen::MatrixXf out = -2.0f * rows * d.transpose();
    out.colwise() += rows_sq;
    out.rowwise() += sq.transpose();
    return out.cwiseMax(0.0f).cwiseSqrt();
}

// The take's typical distance between two beats: the median over every pair, or over the
// pairs of evenly spaced rows once there are more than kMaxPairs (a long take).
double median_distance(const Eigen::MatrixXf& d, const Eigen::VectorXf& sq) {
    constexpr std::size_t kMaxPairs = 2'000'000;
    const auto nb = static_cast<std::size_t>(d.rows());
    const std::size_t stride = (nb * nb + kMaxPairs - 1) / kMaxPairs;
    std::vector<Eigen::Index> picked;
    for (std::size_t i = 0; i < nb; i += std::max<std::size_t>(1, stride)) picked.push_back(static_cast<Eigen::Index>(i));
    const Eigen::MatrixXf rows = d(picked, Eigen::all);
    const Eigen::MatrixXf dist = distance_rows(rows, sq(picked), d, sq);
    std::vector<float> values;
    values.reserve(picked.size() * nb);
    for (Eigen::Index r = 0; r < dist.rows(); ++r)
        for (Eigen::Index j = 0; j < dist.cols(); ++j)
            if (j != picked[static_cast<std::size_t>(r)]) values.push_back(dist(r, j));
    if (values.empty()) return 0.0;
    auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), mid, values.end());
    return *mid;
}

}  // namespace

std::vector<double> repetition_change(const ShapeTrack& shape, const std::vector<double>& beat_frames,
                                      const RepetitionParams& p) {
    const std::size_t nb = beat_frames.size();
    std::vector<double> out(nb, 0.0);
    const auto lag = static_cast<std::size_t>(std::ceil(std::max(1.0, p.min_lag_beats)));
    if (nb < lag + 2 || shape.frame_count() < 2 || p.samples_per_beat < 1 || !(p.similarity_width > 0.0))
        return out;
    const Eigen::MatrixXf d = beat_descriptors(shape, beat_frames, p.samples_per_beat);

    const Eigen::VectorXf sq = d.rowwise().squaredNorm();
    const double median = median_distance(d, sq);
    if (!(median > 0.0)) return out;  // a frozen take: every beat alike, nothing repeats
    const auto inv_width = static_cast<float>(1.0 / (p.similarity_width * median));

    // A block of distance rows at a time (one matrix product each), never the whole
    // beats x beats matrix; row i is compared with row i - 1 shifted by one beat.
    constexpr Eigen::Index kBlockRows = 64;
    Eigen::RowVectorXf prev;
    for (Eigen::Index i0 = 0; i0 < static_cast<Eigen::Index>(nb); i0 += kBlockRows) {
        const Eigen::Index m = std::min<Eigen::Index>(kBlockRows, static_cast<Eigen::Index>(nb) - i0);
        const Eigen::MatrixXf sim =
            (-(distance_rows(d.middleRows(i0, m), sq.segment(i0, m), d, sq).array() * inv_width).square()).exp();
        for (Eigen::Index r = 0; r < m; ++r) {
            const auto ii = static_cast<std::size_t>(i0 + r);
            if (ii > 0) {
                float best = 0.0f;
                for (std::size_t j = 1; j < nb; ++j) {
                    if ((j > ii ? j - ii : ii - j) < lag) continue;
                    const auto jj = static_cast<Eigen::Index>(j);
                    best = std::max(best, std::abs(sim(r, jj) - prev[jj - 1]));
                }
                out[ii] = best;
            }
            prev = sim.row(r);
        }
    }
    return out;
}

}  // namespace choreoseg::motion
