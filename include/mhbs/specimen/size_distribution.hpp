// Particle size distributions by number (spec section 8): a piecewise-linear cumulative
// distribution of diameters. The default is the spec's choice, uniform by number on 6.0-8.9 mm.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "mhbs/core/error.hpp"

namespace mhbs::specimen {

class size_distribution {
public:
    /// Uniform by number on [d_min, d_max] (m).
    static size_distribution uniform(double d_min = 6.0e-3, double d_max = 8.9e-3) {
        return size_distribution({{d_min, 0.0}, {d_max, 1.0}});
    }

    /// points: (diameter in m, cumulative fraction by number), increasing in both, from 0 to 1.
    explicit size_distribution(std::vector<std::pair<double, double>> points) : points_(std::move(points)) {
        if (points_.size() < 2) throw invalid_parameter("size_distribution", "needs at least two points");
        if (points_.front().second != 0.0 || points_.back().second != 1.0)
            throw invalid_parameter("size_distribution", "cumulative fraction must run from 0 to 1");
        for (std::size_t k = 0; k < points_.size(); ++k) {
            require_positive(fmt::format("size_distribution diameter[{}]", k), points_[k].first);
            if (k > 0 && !(points_[k].first > points_[k - 1].first && points_[k].second >= points_[k - 1].second))
                throw invalid_parameter(fmt::format("size_distribution point[{}]", k), points_[k].first,
                                        "diameters strictly increasing, fractions non-decreasing");
        }
    }

    template <class Ar>
    void serialize(Ar& ar) {
        ar(points_);
    }

    [[nodiscard]] double d_min() const noexcept { return points_.front().first; }
    [[nodiscard]] double d_max() const noexcept { return points_.back().first; }

    /// Diameter at cumulative fraction u in [0, 1].
    [[nodiscard]] double quantile(double u) const noexcept {
        for (std::size_t k = 1; k < points_.size(); ++k)
            if (u <= points_[k].second) {
                const auto [d0, f0] = points_[k - 1];
                const auto [d1, f1] = points_[k];
                return f1 > f0 ? d0 + (d1 - d0) * (u - f0) / (f1 - f0) : d1;
            }
        return d_max();
    }

    [[nodiscard]] double d50() const noexcept { return quantile(0.5); }

    /// Mean disc area pi d^2 / 4 (exact for the piecewise-linear distribution).
    [[nodiscard]] double mean_area() const noexcept {
        double a = 0;
        for (std::size_t k = 1; k < points_.size(); ++k) {
            const auto [d0, f0] = points_[k - 1];
            const auto [d1, f1] = points_[k];
            a += (f1 - f0) * (d0 * d0 + d0 * d1 + d1 * d1) / 3.0;  // mean of d^2 on a uniform piece
        }
        return std::numbers::pi / 4.0 * a;
    }

    /// n radii drawn with the given generator (inverse-CDF sampling, deterministic per seed).
    [[nodiscard]] std::vector<double> sample_radii(std::size_t n, std::mt19937_64& rng) const {
        std::vector<double> r(n);
        for (auto& v : r) v = 0.5 * quantile(double(rng() >> 11) * 0x1.0p-53);
        return r;
    }

private:
    std::vector<std::pair<double, double>> points_;
};

}  // namespace mhbs::specimen
