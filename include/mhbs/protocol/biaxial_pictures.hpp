// Pictures of a biaxial test: the stress-strain chart (q and eps_v against eps_a, states marked)
// and specimen snapshots with mosaic-coloured discs (blocks assigned at state O, so a shear band
// shows as offset blocks), membranes, platens and broken bonds. SVG first, PNG through
// rsvg-convert when it is installed.
#pragma once

#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "mhbs/io/chart.hpp"
#include "mhbs/io/png.hpp"
#include "mhbs/io/specimen_picture.hpp"
#include "mhbs/protocol/biaxial_output.hpp"

namespace mhbs::protocol {

inline void write_specimen_picture(const specimen_snapshot& s, const std::vector<std::uint32_t>& mosaic,
                                   const std::string& directory, bool with_forces = false) {
    io::specimen_view v;
    v.x = s.x;
    v.y = s.y;
    v.r = s.r;
    if (mosaic.size() == s.x.size()) v.colour_index = mosaic;
    double xl = 1e300, xr = -1e300;
    for (const auto& p : s.left_chain) xl = std::min(xl, p[0]);
    for (const auto& p : s.right_chain) xr = std::max(xr, p[0]);
    const double pad = 0.05 * (xr - xl);
    v.segments = {{xl - pad, s.bottom, xr + pad, s.bottom}, {xl - pad, s.top, xr + pad, s.top}};
    v.polylines = {s.left_chain, s.right_chain};
    v.marks = s.broken_bonds;
    if (with_forces) v.force_lines = s.normal_force_lines();
    v.title = fmt::format("state {}: axial strain {:.2f} %, {} bonds intact, {} broken", s.state, 100 * s.eps_a,
                          s.bonds_intact, s.broken_bonds.size());
    const std::string svg = fmt::format("{}/specimen_{}{}.svg", directory, s.state, with_forces ? "_forces" : "");
    io::write_specimen_svg(v, svg);
    io::svg_to_png(svg, svg.substr(0, svg.size() - 4) + ".png");
}

/// The bond breakage rate dN/d eps_a, in broken bonds per % of axial strain, over intervals of at
/// least `interval` axial strain, as steps (x in %, two points per interval). history.csv has the
/// rate of every row (1e-4 strain), a few bonds each: drawn per interval the curve shows the trend
/// instead of counting noise.
inline std::pair<std::vector<double>, std::vector<double>> breakage_rate_steps(const std::vector<biaxial_sample>& history,
                                                                              double interval) {
    std::pair<std::vector<double>, std::vector<double>> xy;
    auto broken = [](const biaxial_sample& m) { return double(m.broken[0] + m.broken[1] + m.broken[2] + m.broken[3]); };
    std::size_t from = 0;
    for (std::size_t k = 1; k < history.size(); ++k) {
        const auto& a = history[from];
        const auto& b = history[k];
        if (b.eps_a - a.eps_a + 1e-12 < interval && k + 1 < history.size()) continue;
        if (b.eps_a <= a.eps_a) continue;
        const double per_percent = (broken(b) - broken(a)) / (100 * (b.eps_a - a.eps_a));
        xy.first.insert(xy.first.end(), {100 * a.eps_a, 100 * b.eps_a});
        xy.second.insert(xy.second.end(), {per_percent, per_percent});
        from = k;
    }
    return xy;
}

/// The interval over which the drawn breakage rate counts: a twentieth of the strain the test
/// reached, between one history row of 1e-4 and 0.1 % (a 15 % test gets 150 steps of 0.1 %, a test
/// stopped at 0.3 % 20 steps of 0.015 % instead of three).
[[nodiscard]] inline double breakage_rate_interval(const std::vector<biaxial_sample>& history) noexcept {
    const double reached = history.empty() ? 0.0 : history.back().eps_a;
    return std::clamp(reached / 20.0, 1e-4, 1e-3);
}

/// Two panels on one axial-strain axis: q with eps_v, then q with the bond breakage rate
/// dN/d eps_a (spec section 8; the source draws the rate against the stress-strain curve).
inline std::vector<io::chart> stress_strain_charts(const biaxial_result& res) {
    io::series q{"q", {}, {}, "#1f77b4"};
    io::series ev{"eps_v", {}, {}, "#d62728", true, true};
    const double interval = breakage_rate_interval(res.history);
    io::series rate{fmt::format("bond breakage rate dN/d eps_a (per {:g} % interval)", 100 * interval), {}, {},
                    "#2ca02c", true};
    for (const auto& m : res.history) {
        q.x.push_back(100 * m.eps_a);
        q.y.push_back(m.q / 1e3);
        ev.x.push_back(100 * m.eps_a);
        ev.y.push_back(100 * m.eps_v);
    }
    const auto steps = breakage_rate_steps(res.history, interval);
    rate.x = steps.first;
    rate.y = steps.second;
    io::chart top;
    top.title = "Biaxial test: deviatoric stress and volumetric strain";
    top.x_label = "axial strain eps_a (%)";
    top.y_label = "deviatoric stress q (kPa)";
    top.y2_label = "volumetric strain eps_v (%, compression +)";
    top.lines = {q, ev};
    for (const auto& st : res.states) top.points.push_back({std::string(1, st.name), 100 * st.eps_a, st.q / 1e3});
    std::vector<io::chart> panels{top};
    if (res.bonds_initial > 0) {
        io::chart bottom = top;
        bottom.title = "Bond breakage rate against q";
        bottom.y2_label = "broken bonds per % axial strain";
        bottom.lines = {q, rate};
        // A rate axis from its smallest value made a quiet interval look like none at all.
        const double most = rate.y.empty() ? 0.0 : *std::max_element(rate.y.begin(), rate.y.end());
        if (most > 0) bottom.y2_range = io::axis_range{0.0, 1.05 * most};
        panels.push_back(bottom);
    }
    return panels;
}

inline void write_stress_strain_chart(const biaxial_result& res, const std::string& directory) {
    const auto panels = stress_strain_charts(res);
    const std::string svg = directory + "/stress_strain.svg";
    io::write_stacked_charts_svg(panels, svg, 900, panels.size() > 1 ? 480 : 600);
    io::svg_to_png(svg, directory + "/stress_strain.png");
}

/// Draws O, B and E (and the rest of the named states' particle files are written anyway).
/// The mosaic is the folder's (assigned at O, kept in checkpoints), so a resumed run colours alike.
inline void attach_pictures(biaxial_output& out, bool force_chains = true) {
    out.set_picture_states("OABCDE");
    out.set_picture_writer([&out, force_chains](const specimen_snapshot& s, const std::string& dir) {
        const auto& mosaic = out.mosaic();
        if (s.state == 'O' || s.state == 'B' || s.state == 'E') write_specimen_picture(s, mosaic, dir);
        if (force_chains && (s.state == 'B' || s.state == 'E')) write_specimen_picture(s, mosaic, dir, true);
    });
    out.set_chart_writer([](const biaxial_result& res, const std::string& dir) { write_stress_strain_chart(res, dir); });
}

}  // namespace mhbs::protocol
