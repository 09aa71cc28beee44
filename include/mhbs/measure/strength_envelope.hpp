// The strength envelope of a set of biaxial tests at different confining pressures (spec section
// 9): peak and residual failure states (sigma_1 = sigma_3 + q), a Mohr-Coulomb fit of each
// (mohr_coulomb.hpp), envelope.json and a picture of the Mohr circles with the fitted lines.
//
// Plain data in: one `envelope_point` per test (from summary.json, result_folder.hpp), so the
// assembly is tested without running anything. Cold path, non-template inline functions.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "mhbs/io/chart.hpp"
#include "mhbs/io/json_object.hpp"
#include "mhbs/measure/mohr_coulomb.hpp"

namespace mhbs::measure {

/// One test: confining pressure and deviatoric stresses at peak and at the end (Pa).
struct envelope_point {
    double sigma_3 = 0, peak_q = 0, residual_q = 0;
    std::string source{};  // result folder, for the record
    [[nodiscard]] double peak_sigma_1() const noexcept { return sigma_3 + peak_q; }
    [[nodiscard]] double residual_sigma_1() const noexcept { return sigma_3 + residual_q; }
};

struct strength_envelope {
    std::vector<envelope_point> points{};
    std::optional<mohr_coulomb_fit> peak{}, residual{};
    std::string peak_error{}, residual_error{};  // why a fit is missing (too few points, slope >= 1)
};

/// Fits peak and residual states. A fit that cannot be made (fewer than two distinct sigma_3, slope
/// outside (-1, 1)) is left empty with the reason; the other may still exist.
[[nodiscard]] inline strength_envelope fit_strength_envelope(std::vector<envelope_point> points) {
    std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.sigma_3 < b.sigma_3; });
    strength_envelope e;
    e.points = std::move(points);
    std::vector<double> s3, s1p, s1r;
    for (const auto& p : e.points) {
        s3.push_back(p.sigma_3);
        s1p.push_back(p.peak_sigma_1());
        s1r.push_back(p.residual_sigma_1());
    }
    try {
        e.peak = fit_mohr_coulomb(s1p, s3);
    } catch (const invalid_parameter& x) {
        e.peak_error = x.what();
    }
    try {
        e.residual = fit_mohr_coulomb(s1r, s3);
    } catch (const invalid_parameter& x) {
        e.residual_error = x.what();
    }
    return e;
}

/// envelope.json: cohesion_peak (Pa), phi_peak_deg, cohesion_residual, phi_residual_deg, r2_peak,
/// r2_residual (null when a fit is missing), the points, and the inputs given as `extra`.
[[nodiscard]] inline io::json_object envelope_json(const strength_envelope& e, const io::json_object& inputs = {}) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    io::json_object j;
    j.number("cohesion_peak", e.peak ? e.peak->cohesion : nan)
        .number("phi_peak_deg", e.peak ? e.peak->phi_deg : nan)
        .number("r2_peak", e.peak ? e.peak->r_squared : nan)
        .number("cohesion_residual", e.residual ? e.residual->cohesion : nan)
        .number("phi_residual_deg", e.residual ? e.residual->phi_deg : nan)
        .number("r2_residual", e.residual ? e.residual->r_squared : nan);
    if (!e.peak_error.empty()) j.string("peak_fit_error", e.peak_error);
    if (!e.residual_error.empty()) j.string("residual_fit_error", e.residual_error);
    std::vector<double> s3, pq, rq, s1p, s1r;
    for (const auto& p : e.points) {
        s3.push_back(p.sigma_3);
        pq.push_back(p.peak_q);
        rq.push_back(p.residual_q);
        s1p.push_back(p.peak_sigma_1());
        s1r.push_back(p.residual_sigma_1());
    }
    io::json_object pts;
    pts.numbers("sigma_3", s3).numbers("peak_q", pq).numbers("residual_q", rq).numbers("peak_sigma_1", s1p)
        .numbers("residual_sigma_1", s1r);
    std::string sources;
    for (const auto& p : e.points) sources += (sources.empty() ? "" : ";") + p.source;
    pts.string("folders", sources);
    j.object("points", pts);
    j.object("inputs", inputs);
    return j;
}

/// Mohr circles (peak solid colours, residual grey-green) and the fitted lines tau = c + sigma tan(phi),
/// in MPa, equal aspect. SVG at `svg_path`.
inline void write_envelope_chart_svg(const strength_envelope& e, const std::string& svg_path, const std::string& title) {
    io::chart c;
    c.title = title;
    c.x_label = "normal stress sigma (MPa, compression +)";
    c.y_label = "shear stress tau (MPa)";
    c.equal_aspect = true;
    double smax = 0;
    for (std::size_t k = 0; k < e.points.size(); ++k) {
        const auto& p = e.points[k];
        const double a = p.sigma_3 / 1e6, b = p.peak_sigma_1() / 1e6, r = p.residual_sigma_1() / 1e6;
        c.circles.push_back({0.5 * (a + b), 0, 0.5 * (b - a), "#1f77b4",
                             k == 0 ? "peak circles" : ""});
        c.circles.push_back({0.5 * (a + r), 0, 0.5 * (r - a), "#2ca02c",
                             k == 0 ? "residual circles" : ""});
        smax = std::max({smax, b, r});
    }
    auto line = [&](const std::optional<mohr_coulomb_fit>& f, const std::string& name, const std::string& colour) {
        if (!f) return;
        const double t = std::tan(f->phi_deg * std::numbers::pi / 180), c0 = f->cohesion / 1e6;
        io::series s{fmt::format("{}: c = {:.3g} MPa, phi = {:.1f} deg, R2 = {:.3f}", name, c0, f->phi_deg, f->r_squared),
                     {}, {}, colour};
        s.dashed = name == "residual";
        const double x0 = c0 < 0 && t > 0 ? -c0 / t : 0.0;
        for (int k = 0; k <= 20; ++k) {
            const double x = x0 + (1.05 * smax - x0) * k / 20.0;
            s.x.push_back(x);
            s.y.push_back(c0 + x * t);
        }
        c.lines.push_back(std::move(s));
    };
    line(e.peak, "peak", "#08306b");
    line(e.residual, "residual", "#00441b");
    c.x_range = io::axis_range{0, 1.1 * std::max(smax, 1e-3)};
    c.y_range = io::axis_range{0, 0.6 * std::max(smax, 1e-3)};
    io::write_chart_svg(c, svg_path, 900, 560);
}

}  // namespace mhbs::measure
