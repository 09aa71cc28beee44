// Pictures of a biaxial test: the stress-strain chart (q and eps_v against eps_a, states marked)
// and specimen snapshots with mosaic-coloured discs (blocks assigned at state O, so a shear band
// shows as offset blocks), membranes, platens and broken bonds. SVG first, PNG through
// rsvg-convert when it is installed.
#pragma once

#include <memory>
#include <string>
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

inline void write_stress_strain_chart(const biaxial_result& res, const std::string& directory) {
    io::chart c;
    c.title = "Biaxial test: deviatoric stress and volumetric strain";
    c.x_label = "axial strain eps_a (%)";
    c.y_label = "deviatoric stress q (kPa)";
    c.y2_label = "volumetric strain eps_v (%, compression +)";
    io::series q{"q", {}, {}, "#1f77b4"};
    io::series ev{"eps_v", {}, {}, "#d62728", true, true};
    for (const auto& m : res.history) {
        q.x.push_back(100 * m.eps_a);
        q.y.push_back(m.q / 1e3);
        ev.x.push_back(100 * m.eps_a);
        ev.y.push_back(100 * m.eps_v);
    }
    c.lines = {q, ev};
    for (const auto& st : res.states) c.points.push_back({std::string(1, st.name), 100 * st.eps_a, st.q / 1e3});
    const std::string svg = directory + "/stress_strain.svg";
    io::write_chart_svg(c, svg);
    io::svg_to_png(svg, directory + "/stress_strain.png");
}

/// Draws O, B and E (and the rest of the named states' particle files are written anyway).
inline void attach_pictures(biaxial_output& out, bool force_chains = true) {
    auto mosaic = std::make_shared<std::vector<std::uint32_t>>();
    out.set_picture_states("OABCDE");
    out.set_picture_writer([mosaic, force_chains](const specimen_snapshot& s, const std::string& dir) {
        if (s.state == 'O') *mosaic = mosaic_at_start(s);
        if (s.state == 'O' || s.state == 'B' || s.state == 'E') write_specimen_picture(s, *mosaic, dir);
        if (force_chains && (s.state == 'B' || s.state == 'E')) write_specimen_picture(s, *mosaic, dir, true);
    });
    out.set_chart_writer([](const biaxial_result& res, const std::string& dir) { write_stress_strain_chart(res, dir); });
}

}  // namespace mhbs::protocol
