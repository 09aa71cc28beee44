// Evolution inside and outside a shear band (spec section 9): planar void ratio and pure rotation
// value Omega against axial strain, in measurement circles placed in the band found at a late
// state and beside it, over a series of saved frames (protocol/biaxial_output.hpp writes
// frames/particles_<kkkk>.csv and frames/frames.csv; the named states O..E do as a coarse series).
//
// Why circles follow the material: the platen shortens the specimen by up to 15 %, so a circle
// fixed in space drifts off the grains it should describe (a band discs slide along, not across).
// Each circle is placed at a reference frame; the discs whose centres it holds there are its
// members, and at every frame its centre is the reference centre plus the members' mean
// displacement. `follow_material = false` keeps circles fixed in space.
//
// Void ratio: exact disc-circle lens areas (circle_porosity.hpp) over all discs, against the
// circle's area inside the specimen outline (as localization.hpp does), e = n / (1 - n).
// Omega = integral APR dt (Eq. 15), summed over frame intervals: per interval the mean over the
// geometric contacts of the later frame whose contact point lies in the circle of
// ((Delta rot_1 - Delta alpha) r_1 + (Delta rot_2 - Delta alpha) r_2) / rbar (Eq. 14 with rates
// times dt; add_interval_rotation in field_grid.hpp uses the same formula). Omega is 0 at frame 0.
//
// Cold path: plain data, non-template inline functions.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "mhbs/core/error.hpp"
#include "mhbs/io/svg_canvas.hpp"  // write_file_atomically
#include "mhbs/measure/band_membership.hpp"
#include "mhbs/measure/circle_porosity.hpp"
#include "mhbs/measure/localization.hpp"
#include "mhbs/measure/measurement_circle.hpp"
#include "mhbs/measure/pure_rotation.hpp"
#include "mhbs/measure/result_folder.hpp"
#include "mhbs/measure/shear_band.hpp"

namespace mhbs::measure {

/// The discs at one frame of a series.
struct disc_frame {
    double eps_a = 0;
    disc_state discs{};
};

/// Reads `dir`/frames/frames.csv (frame, eps_a) and the frame files it lists,
/// frames/particles_<kkkk>.csv (x, y, r, rotation). Empty when there is no index.
[[nodiscard]] inline std::vector<disc_frame> read_frame_series(const std::string& dir) {
    std::vector<disc_frame> out;
    const std::string index = dir + "/frames/frames.csv";
    if (!std::filesystem::exists(index)) return out;
    for (const auto& row : detail::read_numeric_csv(index, {"frame", "eps_a"})) {
        disc_frame f;
        f.eps_a = row[1];
        const std::string path = fmt::format("{}/frames/particles_{:04d}.csv", dir, static_cast<long long>(row[0]));
        for (const auto& p : detail::read_numeric_csv(path, {"x", "y", "r", "rotation"})) {
            f.discs.x.push_back(p[0]);
            f.discs.y.push_back(p[1]);
            f.discs.r.push_back(p[2]);
            f.discs.rotation.push_back(p[3]);
        }
        f.discs.state = 'F';
        out.push_back(std::move(f));
    }
    return out;
}

/// A circle of the evolution, at the reference frame.
struct evolution_circle {
    measurement_circle circle{};
    bool inside = false;  // inside the band
};

struct circle_placement {
    int per_band = 3;   // inside circles along each band (and as many outside, where they fit)
    double radius = 0;  // 0: half the band thickness, within [2, 3] d50
    double d50 = 0;     // required
};

/// Circles on the centre line of each band, at 1/(n+1) .. n/(n+1) of its extent, and outside
/// circles as near as possible to the points h + R + d50/2 either side of them (h the band's half
/// thickness, R the radius), among candidates on a d50/2 grid that lie inside the specimen and keep
/// R clear of every band's strip, at least 2 R from each other. Circles reaching out of the
/// specimen (less than 98 % of their area inside the outline) are not used.
[[nodiscard]] inline std::vector<evolution_circle> place_circles(const std::vector<band>& bands,
                                                                 const specimen_outline& outline,
                                                                 const circle_placement& o) {
    require_positive("circle_placement.d50", o.d50);
    require_in_closed("circle_placement.per_band", o.per_band, 1, 50);
    require_non_negative("circle_placement.radius", o.radius);
    std::vector<evolution_circle> out;
    if (bands.empty()) return out;
    auto fits = [&](const measurement_circle& c) { return outline.inside_area(c) >= 0.98 * c.area(); };
    // Outside targets, first one side per inside circle, alternating, then the other sides.
    std::vector<std::array<double, 3>> first, second;  // x, y, R
    for (const auto& b : bands) {
        const double h = 0.5 * b.thickness;
        const double R = o.radius > 0 ? o.radius : std::clamp(h, 2 * o.d50, 3 * o.d50);
        const double dx = b.end_x - b.start_x, dy = b.end_y - b.start_y, L = std::hypot(dx, dy);
        if (!(L > 0)) continue;
        const double nx = -dy / L, ny = dx / L;
        for (int k = 0; k < o.per_band; ++k) {
            const double t = double(k + 1) / double(o.per_band + 1);
            const measurement_circle c{b.start_x + t * dx, b.start_y + t * dy, R};
            if (!fits(c)) continue;
            out.push_back({c, true});
            const double off = h + R + 0.5 * o.d50, side = out.size() % 2 ? 1.0 : -1.0;
            first.push_back({c.x + side * off * nx, c.y + side * off * ny, R});
            second.push_back({c.x - side * off * nx, c.y - side * off * ny, R});
        }
    }
    // Outside: candidates on a grid, clear of every band strip by the radius.
    first.insert(first.end(), second.begin(), second.end());
    std::vector<evolution_circle> outside;
    const double step = 0.5 * o.d50, left = outline.x0(), right = outline.x1();
    const std::size_t wanted = std::size_t(o.per_band) * bands.size();
    for (std::size_t q = 0; q < first.size() && outside.size() < wanted; ++q) {
        const auto [tx, ty, R] = first[q];
        double best = std::numeric_limits<double>::infinity();
        measurement_circle pick{};
        for (double y = outline.bottom + R; y <= outline.top - R; y += step)
            for (double x = left + R; x <= right - R; x += step) {
                const double d2 = (x - tx) * (x - tx) + (y - ty) * (y - ty);
                if (d2 >= best) continue;
                bool clear = true;
                for (const auto& b : bands) clear = clear && distance_to_band(b, x, y) >= 0.5 * b.thickness + R;
                for (const auto& c : outside) clear = clear && std::hypot(x - c.circle.x, y - c.circle.y) >= 2 * R;
                const measurement_circle c{x, y, R};
                if (!clear || !fits(c)) continue;
                best = d2;
                pick = c;
            }
        if (std::isfinite(best)) outside.push_back({pick, false});
    }
    out.insert(out.end(), outside.begin(), outside.end());
    return out;
}

/// One row of the evolution: a circle at a frame.
struct band_evolution_point {
    double eps_a = 0;
    std::size_t circle = 0;  // index into the circles given
    bool inside = false;
    double x = 0, y = 0, r = 0;  // the circle at this frame
    double void_ratio = no_data;
    double omega = 0;            // rad, since frame 0
    std::size_t contacts = 0;    // contacts of the last interval in the circle
};

struct band_evolution_options {
    bool follow_material = true;
    double gap_fraction = 0.01;  // geometric contacts: gap below this fraction of r_i + r_j
};

/// Void ratio and Omega of every circle at every frame (rows by frame, then circle). `reference`
/// is the frame the circles are placed in. Frames must hold the same discs in the same order.
[[nodiscard]] inline std::vector<band_evolution_point> band_evolution(const std::vector<disc_frame>& frames,
                                                                      std::size_t reference,
                                                                      const std::vector<evolution_circle>& circles,
                                                                      const band_evolution_options& o = {}) {
    if (frames.empty()) throw invalid_parameter("band_evolution frames", "no frame given");
    if (reference >= frames.size())
        throw invalid_parameter("band_evolution reference frame", double(reference),
                                fmt::format("[0, {}]", frames.size() - 1));
    require_in_closed("band_evolution gap_fraction", o.gap_fraction, 0.0, 0.5);
    const auto& ref = frames[reference].discs;
    for (std::size_t f = 0; f < frames.size(); ++f)
        if (frames[f].discs.size() != ref.size() || frames[f].discs.y.size() != ref.size() ||
            frames[f].discs.r.size() != ref.size() || frames[f].discs.rotation.size() != ref.size())
            throw invalid_parameter(fmt::format("band_evolution frame {} disc count", f), double(frames[f].discs.size()),
                                    fmt::format("exactly {} (as the reference frame, every column)", ref.size()));
    const double row = median_diameter(ref);

    std::vector<std::vector<std::uint32_t>> members(circles.size());
    for (std::size_t c = 0; c < circles.size(); ++c) {
        const auto& mc = circles[c].circle;
        require_positive(fmt::format("band_evolution circle {} radius", c), mc.radius);
        mhbs::detail::require_finite(fmt::format("band_evolution circle {} x", c), mc.x);
        mhbs::detail::require_finite(fmt::format("band_evolution circle {} y", c), mc.y);
        for (std::size_t k = 0; k < ref.size(); ++k)
            if (mc.contains(ref.x[k], ref.y[k])) members[c].push_back(std::uint32_t(k));
        if (members[c].empty())
            throw invalid_parameter(fmt::format("band_evolution circle {}", c),
                                    fmt::format("({}, {}) radius {} holds no disc centre at the reference frame", mc.x,
                                                mc.y, mc.radius));
    }

    std::vector<band_evolution_point> out;
    out.reserve(frames.size() * circles.size());
    std::vector<double> omega(circles.size(), 0.0);
    for (std::size_t f = 0; f < frames.size(); ++f) {
        const auto& now = frames[f].discs;
        const auto outline = outline_of(now, row);
        std::vector<std::array<std::uint32_t, 2>> pairs;
        std::vector<double> value, px, py;
        if (f > 0) {  // interval pure rotation of each contact of this frame
            const auto& before = frames[f - 1].discs;
            pairs = geometric_contacts(now, o.gap_fraction);
            value.resize(pairs.size());
            px.resize(pairs.size());
            py.resize(pairs.size());
            for (std::size_t k = 0; k < pairs.size(); ++k) {
                const auto i = pairs[k][0], j = pairs[k][1];
                const double turn = branch_turn(before.x[j] - before.x[i], before.y[j] - before.y[i], now.x[j] - now.x[i],
                                                now.y[j] - now.y[i]);
                const double ti = now.rotation[i] - before.rotation[i] - turn;
                const double tj = now.rotation[j] - before.rotation[j] - turn;
                value[k] = (ti * now.r[i] + tj * now.r[j]) / (0.5 * (now.r[i] + now.r[j]));
                const double dx = now.x[j] - now.x[i], dy = now.y[j] - now.y[i], d = std::hypot(dx, dy);
                const double a = d > 0 ? (now.r[i] - 0.5 * (now.r[i] + now.r[j] - d)) / d : 0.0;
                px[k] = now.x[i] + a * dx;
                py[k] = now.y[i] + a * dy;
            }
        }
        for (std::size_t c = 0; c < circles.size(); ++c) {
            measurement_circle mc = circles[c].circle;
            if (o.follow_material) {
                double sx = 0, sy = 0;
                for (auto k : members[c]) sx += now.x[k] - ref.x[k], sy += now.y[k] - ref.y[k];
                mc.x += sx / double(members[c].size());
                mc.y += sy / double(members[c].size());
            }
            band_evolution_point p;
            p.eps_a = frames[f].eps_a;
            p.circle = c;
            p.inside = circles[c].inside;
            p.x = mc.x, p.y = mc.y, p.r = mc.radius;
            const double area = outline.inside_area(mc);
            if (area >= 0.5 * mc.area()) {
                const auto por = circle_porosity(mc, now.x.data(), now.y.data(), now.r.data(), now.size());
                p.void_ratio = porosity_from_solid(por.solid_area, area).void_ratio;
            }
            double sum = 0;
            for (std::size_t k = 0; k < pairs.size(); ++k)
                if (mc.contains(px[k], py[k])) sum += value[k], ++p.contacts;
            if (p.contacts) omega[c] += sum / double(p.contacts);
            p.omega = omega[c];
            out.push_back(p);
        }
    }
    return out;
}

/// band_evolution.csv: eps_a, circle id, inside (1) or outside (0), x, y, r, void_ratio, omega.
inline void write_band_evolution_csv(const std::vector<band_evolution_point>& rows, const std::string& path) {
    std::string s = "eps_a,circle,inside,x,y,r,void_ratio,omega\n";
    auto out = std::back_inserter(s);
    for (const auto& p : rows)
        fmt::format_to(out, "{:.9g},{},{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", p.eps_a, p.circle, int(p.inside), p.x,
                       p.y, p.r, p.void_ratio, p.omega);
    io::write_file_atomically(path, s);
}

}  // namespace mhbs::measure
