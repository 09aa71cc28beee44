// Mohr-Coulomb envelope from failure states (spec section 9): regress
//   t = (sigma_1 - sigma_3) / 2   on   s = (sigma_1 + sigma_3) / 2
// by least squares, t = a + b s; then sin(phi) = b and c = a / cos(phi). (The line t = a + b s is
// tangent to every Mohr circle exactly when tau = c + sigma tan(phi) is.) R^2 is that of the t-s fit.
#pragma once

#include <cmath>
#include <cstddef>
#include <numbers>
#include <span>
#include <vector>

#include "mhbs/core/error.hpp"

namespace mhbs::measure {

struct mohr_coulomb_fit {
    double cohesion = 0;      // c (Pa)
    double phi_deg = 0;       // friction angle (degrees)
    double slope = 0;         // b = sin(phi)
    double intercept = 0;     // a = c cos(phi) (Pa)
    double r_squared = 0;     // of the t-s regression (1 when all points are on the line)
    std::size_t points = 0;
};

/// Fits the envelope to pairs (sigma_1, sigma_3) of failure states, compression positive.
/// Needs at least two states with different s; the slope must be in (-1, 1).
[[nodiscard]] inline mohr_coulomb_fit fit_mohr_coulomb(std::span<const double> sigma_1, std::span<const double> sigma_3) {
    if (sigma_1.size() != sigma_3.size()) throw invalid_parameter("sigma_3", "must have as many values as sigma_1");
    const std::size_t n = sigma_1.size();
    if (n < 2) throw invalid_parameter("sigma_1", "needs at least two failure states for a Mohr-Coulomb fit");
    double ms = 0, mt = 0;
    for (std::size_t k = 0; k < n; ++k) {
        ms += 0.5 * (sigma_1[k] + sigma_3[k]);
        mt += 0.5 * (sigma_1[k] - sigma_3[k]);
    }
    ms /= double(n);
    mt /= double(n);
    double sss = 0, sst = 0, stt = 0;  // centred sums (numerically stable closed form)
    for (std::size_t k = 0; k < n; ++k) {
        const double ds = 0.5 * (sigma_1[k] + sigma_3[k]) - ms, dt = 0.5 * (sigma_1[k] - sigma_3[k]) - mt;
        sss += ds * ds;
        sst += ds * dt;
        stt += dt * dt;
    }
    if (!(sss > 0)) throw invalid_parameter("sigma_3", "all states have the same mean stress s; the slope is undefined");
    mohr_coulomb_fit f;
    f.points = n;
    f.slope = sst / sss;
    f.intercept = mt - f.slope * ms;
    if (!(std::abs(f.slope) < 1))
        throw invalid_parameter("Mohr-Coulomb slope", f.slope, "(-1, 1): sin(phi) must be below 1");
    const double phi = std::asin(f.slope);
    f.phi_deg = phi * 180 / std::numbers::pi;
    f.cohesion = f.intercept / std::cos(phi);
    double ss_res = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const double s = 0.5 * (sigma_1[k] + sigma_3[k]), t = 0.5 * (sigma_1[k] - sigma_3[k]);
        const double e = t - (f.intercept + f.slope * s);
        ss_res += e * e;
    }
    f.r_squared = stt > 0 ? 1.0 - ss_res / stt : 1.0;
    return f;
}

/// sigma_1 at failure on the envelope (c, phi) for confining sigma_3: the inverse of the fit,
/// sigma_1 = sigma_3 (1 + sin phi) / (1 - sin phi) + 2 c cos phi / (1 - sin phi).
[[nodiscard]] inline double failure_sigma_1(double cohesion, double phi_deg, double sigma_3) noexcept {
    const double p = phi_deg * std::numbers::pi / 180, s = std::sin(p);
    return (sigma_3 * (1 + s) + 2 * cohesion * std::cos(p)) / (1 - s);
}

}  // namespace mhbs::measure
