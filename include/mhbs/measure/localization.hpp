// Strain localization from a finished biaxial result folder (result_folder.hpp): fields on a grid
// of measurement circles between two saved states, the four band criteria of spec section 9, the
// bands each criterion finds (shear_band.hpp) and their average.
//
// What saved states allow (positions, radii, accumulated rotations; broken-bond midpoints; contact
// normal and shear forces), and how each field is made from them:
//   - void ratio at the later state, with the circle's area clipped to the specimen outline, so
//     circles that reach past the membranes or platens still measure the material (n = 1 - A_s /
//     |circle ∩ specimen|; cells less than half inside are left empty);
//   - displacement since the reference state (field_grid.hpp add_velocity with interval 1) and the
//     engineering shear strain of its gradient (shear_strain_field) -> deformation criterion;
//   - pure rotation over the interval (add_interval_rotation with interval 1: Omega of the interval,
//     rad) on the geometric contacts of the later state (gap below 1 % of r_i + r_j) -> APR
//     criterion |Omega|;
//   - bond breakage density: failures between the two states. Each state's broken-bond file lists
//     every failure since bonding in the order it happened, so the failures after the reference are
//     the rows past the reference file's count;
//   - average stress from the contact forces of the later state (normal and shear; result folders
//     written before the shear force was saved give the tensor of the normal forces alone); its
//     principal direction is what the stress criterion reads -> stress criterion |angle of sigma_1 - mean|.
//
// Cold path: plain data, non-template inline functions.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "mhbs/core/cell_search.hpp"
#include "mhbs/measure/average_stress.hpp"
#include "mhbs/measure/circle_porosity.hpp"
#include "mhbs/measure/field_grid.hpp"
#include "mhbs/measure/result_folder.hpp"
#include "mhbs/measure/scalar_field.hpp"
#include "mhbs/measure/shear_band.hpp"

namespace mhbs::measure {

/// The specimen's outline at one state: bottom and top, and per row of height `row` the left and
/// right extent of the discs in it (membranes bulge, so the sides are not straight).
struct specimen_outline {
    double bottom = 0, top = 0, row = 1;
    std::vector<double> left{}, right{};

    [[nodiscard]] double x0() const { return left.empty() ? 0 : *std::min_element(left.begin(), left.end()); }
    [[nodiscard]] double x1() const { return right.empty() ? 0 : *std::max_element(right.begin(), right.end()); }

    [[nodiscard]] std::size_t row_of(double y) const {
        const double k = std::floor((y - bottom) / row);
        return std::size_t(std::clamp(k, 0.0, double(left.size() - 1)));
    }

    /// Area of `c` inside the outline: exact when the circle lies inside, otherwise a midpoint sum
    /// over 128 strips, scaled by pi R^2 / (the same sum unclipped) to remove the strip bias.
    [[nodiscard]] double inside_area(const measurement_circle& c) const {
        if (left.empty()) return 0;
        const double R = c.radius;
        bool inside = c.y - R >= bottom && c.y + R <= top;
        for (std::size_t k = row_of(c.y - R); inside && k <= row_of(c.y + R); ++k)
            inside = left[k] <= c.x - R && right[k] >= c.x + R;
        if (inside) return c.area();
        constexpr int strips = 128;
        const double dy = 2 * R / strips;
        double clipped = 0, full = 0;
        for (int s = 0; s < strips; ++s) {
            const double y = c.y - R + (s + 0.5) * dy;
            const double h = std::sqrt(std::max(0.0, R * R - (y - c.y) * (y - c.y)));
            full += 2 * h;
            if (y < bottom || y > top) continue;
            const std::size_t k = row_of(y);
            clipped += std::max(0.0, std::min(c.x + h, right[k]) - std::max(c.x - h, left[k]));
        }
        return full > 0 ? c.area() * clipped / full : 0.0;
    }
};

[[nodiscard]] inline specimen_outline outline_of(const disc_state& s, double row) {
    specimen_outline o;
    o.row = row;
    o.bottom = std::numeric_limits<double>::infinity();
    o.top = -o.bottom;
    for (std::size_t k = 0; k < s.size(); ++k) {
        o.bottom = std::min(o.bottom, s.y[k] - s.r[k]);
        o.top = std::max(o.top, s.y[k] + s.r[k]);
    }
    if (!(o.bottom < o.top)) return {};
    const std::size_t rows = std::max<std::size_t>(1, std::size_t(std::ceil((o.top - o.bottom) / row)));
    o.left.assign(rows, std::numeric_limits<double>::infinity());
    o.right.assign(rows, -std::numeric_limits<double>::infinity());
    for (std::size_t k = 0; k < s.size(); ++k) {  // a disc counts in every row it overlaps
        for (std::size_t q = o.row_of(s.y[k] - s.r[k]); q <= o.row_of(s.y[k] + s.r[k]); ++q) {
            o.left[q] = std::min(o.left[q], s.x[k] - s.r[k]);
            o.right[q] = std::max(o.right[q], s.x[k] + s.r[k]);
        }
    }
    // Empty rows (none in a dense specimen) take the previous row's extent.
    for (std::size_t q = 0; q < rows; ++q)
        if (!(o.left[q] <= o.right[q])) {
            o.left[q] = q ? o.left[q - 1] : o.x0();
            o.right[q] = q ? o.right[q - 1] : o.x1();
        }
    return o;
}

/// D50 by number (the median diameter), as the biaxial test uses.
[[nodiscard]] inline double median_diameter(const disc_state& s) {
    if (s.size() == 0) return 0;
    std::vector<double> d(s.r);
    std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
    return 2 * d[d.size() / 2];
}

/// Pairs (i < j) whose gap is below `gap_fraction` x (r_i + r_j): the contacts of a saved state
/// (bonded pairs across a gap included up to that gap). Linked cells (core/cell_search.hpp), O(N).
[[nodiscard]] inline std::vector<std::array<std::uint32_t, 2>> geometric_contacts(const disc_state& s,
                                                                                 double gap_fraction = 0.01) {
    std::vector<std::array<std::uint32_t, 2>> out;
    const std::size_t n = s.size();
    if (n < 2) return out;
    double rmax = 0, x0 = s.x[0], y0 = s.y[0], x1 = x0, y1 = y0;
    for (std::size_t k = 0; k < n; ++k) {
        rmax = std::max(rmax, s.r[k]);
        x0 = std::min(x0, s.x[k]), x1 = std::max(x1, s.x[k]);
        y0 = std::min(y0, s.y[k]), y1 = std::max(y1, s.y[k]);
    }
    const cell_grid grid{x0, y0, x1, y1, 2 * rmax * (1 + gap_fraction) * 1.0001};
    auto near = [&](std::size_t i, std::size_t j) {
        const double reach = (s.r[i] + s.r[j]) * (1 + gap_fraction);
        const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
        return dx * dx + dy * dy <= reach * reach;
    };
    std::vector<particle_pair> pairs;
    cell_pairs<false, false>(s.x.data(), s.y.data(), n, grid, near, pairs);  // never periodic: always true
    out.reserve(pairs.size());
    for (const auto& p : pairs) out.push_back({p.i, p.j});
    return out;
}

/// The grid of a state: `nx` x `ny` square cells centred on the outline's bounding box (nx, ny <= 0:
/// cells of side `spacing`), each with a circle of `radius`.
[[nodiscard]] inline grid_layout localization_grid(const specimen_outline& o, int nx, int ny, double spacing, double radius) {
    const double W = o.x1() - o.x0(), H = o.top - o.bottom;
    if (nx > 0 && ny > 0) {
        grid_layout g;
        g.spacing = std::min(W / nx, H / ny);
        g.nx = nx;
        g.ny = ny;
        g.radius = radius;
        g.x0 = 0.5 * (o.x0() + o.x1()) - 0.5 * nx * g.spacing;
        g.y0 = 0.5 * (o.bottom + o.top) - 0.5 * ny * g.spacing;
        return g;
    }
    return grid_layout::covering(o.x0(), o.bottom, o.x1(), o.top, spacing, radius);
}

/// Which quantities a pair of states could give.
struct localization_sources {
    bool breakage = false, stress = false;
    std::size_t contacts_matched = 0, contacts_unmatched = 0;
    std::size_t broken_bonds = 0;  // failures between the two states
};

/// Average stress per circle from contact forces (compression > 0; force on i = -fn n + fs t):
/// contacts name their discs by index (files from before the indices were saved are matched by
/// exact centre coordinates: both files print the same doubles with 17 digits).
inline void add_contact_force_stress(field_set& f, const disc_state& s, const specimen_outline& outline,
                                    const std::vector<saved_contact_force>& forces, localization_sources& src) {
    struct key_hash {
        std::size_t operator()(const std::pair<std::uint64_t, std::uint64_t>& k) const noexcept {
            return std::size_t(k.first * 0x9E3779B97F4A7C15ull ^ (k.second + 0x7F4A7C15ull + (k.first << 6)));
        }
    };
    auto key = [](double x, double y) {
        std::uint64_t a, b;
        std::memcpy(&a, &x, 8);
        std::memcpy(&b, &y, 8);
        return std::pair{a, b};
    };
    struct matched {
        std::uint32_t i, j;
        double fn, fs;
    };
    std::vector<matched> m;
    const bool indexed = !forces.empty() && std::all_of(forces.begin(), forces.end(), [](const auto& c) { return c.has_index; });
    if (indexed) {
        // The file names its discs: no matching by coordinates.
        for (const auto& c : forces) {
            if (c.i >= s.size() || c.j >= s.size() || c.i == c.j)
                throw invalid_parameter("contacts file disc index", double(std::max(c.i, c.j)),
                                        fmt::format("two different discs below the state's {} discs", s.size()));
            m.push_back({c.i, c.j, c.fn, c.fs});
        }
    }
    std::unordered_map<std::pair<std::uint64_t, std::uint64_t>, std::uint32_t, key_hash> index;
    if (!indexed) {
        index.reserve(s.size() * 2);
        for (std::size_t k = 0; k < s.size(); ++k) index[key(s.x[k], s.y[k])] = std::uint32_t(k);
    }
    for (const auto& c : forces) {
        if (indexed) break;
        const auto a = index.find(key(c.xi, c.yi)), b = index.find(key(c.xj, c.yj));
        if (a == index.end() || b == index.end()) {
            ++src.contacts_unmatched;
            continue;
        }
        m.push_back({a->second, b->second, c.fn, c.fs});
    }
    src.contacts_matched = m.size();
    for (std::size_t k = 0; k < f.grid.size(); ++k) {
        const auto circle = f.grid.circle(k);
        double sum[2][2] = {{0, 0}, {0, 0}}, solid = 0;
        for (std::size_t q = 0; q < s.size(); ++q)
            if (circle.contains(s.x[q], s.y[q])) solid += std::numbers::pi * s.r[q] * s.r[q];
        std::size_t ends = 0;
        for (const auto& c : m) {
            const bool i_in = circle.contains(s.x[c.i], s.y[c.i]), j_in = circle.contains(s.x[c.j], s.y[c.j]);
            if (!i_in && !j_in) continue;
            const double dx = s.x[c.j] - s.x[c.i], dy = s.y[c.j] - s.y[c.i], d = std::hypot(dx, dy);
            if (!(d > 0)) continue;
            // Force on i: a compressive normal force pushes i away from j; fs acts along t = (-n_y, n_x).
            const double nx = dx / d, ny = dy / d;
            detail::add_contact_dyad(sum, dx, dy, s.r[c.i], s.r[c.j], -c.fn * nx - c.fs * ny, -c.fn * ny + c.fs * nx,
                                     i_in, j_in);
            ends += std::size_t(i_in) + std::size_t(j_in);
        }
        const double inside = outline.inside_area(circle);
        if (ends == 0 || !(solid > 0) || inside < 0.5 * circle.area()) continue;
        const auto por = circle_porosity(circle, s.x.data(), s.y.data(), s.r.data(), s.size());
        // The stress formula's solid fraction 1 - n must lie in [0, 1] even where discs poke out of the outline.
        const double n = std::clamp(porosity_from_solid(por.solid_area, inside).porosity, 0.0, 1.0);
        f.set_stress(k, detail::finish_stress(sum, solid, n));
    }
}

/// Fields between a reference state and a later one (the discs are the same, in the same order),
/// on `grid`. `bonds_ref`/`bonds_now` are the broken-bond lists of the two states (nullptr: not
/// available); `forces` the later state's contact forces (nullptr: not available).
[[nodiscard]] inline field_set localization_fields(const grid_layout& grid, const disc_state& ref, const disc_state& now,
                                                   const specimen_outline& outline,
                                                   const std::vector<std::array<std::uint32_t, 2>>& pairs,
                                                   const std::vector<broken_bond>* bonds_ref,
                                                   const std::vector<broken_bond>* bonds_now,
                                                   const std::vector<saved_contact_force>* forces, localization_sources& src) {
    if (ref.size() != now.size())
        throw invalid_parameter("states", fmt::format("state {} has {} discs, state {} has {}", ref.state, ref.size(),
                                                      now.state, now.size()));
    field_set f(grid);
    std::vector<double> degree(now.size(), 0.0);
    for (const auto& p : pairs) degree[p[0]] += 1, degree[p[1]] += 1;
    for (std::size_t k = 0; k < grid.size(); ++k) {
        const auto c = grid.circle(k);
        const double inside = outline.inside_area(c);
        std::size_t m = 0;
        double z = 0;
        for (std::size_t q = 0; q < now.size(); ++q)
            if (c.contains(now.x[q], now.y[q])) ++m, z += degree[q];
        f.discs[k] = double(m);
        if (inside < 0.5 * c.area()) continue;
        const auto por = circle_porosity(c, now.x.data(), now.y.data(), now.r.data(), now.size());
        f.void_ratio[k] = porosity_from_solid(por.solid_area, inside).void_ratio;
        f.coordination[k] = m ? z / double(m) : no_data;
    }
    add_velocity(f, ref.x, ref.y, now.x, now.y, 1.0);
    add_interval_rotation(f, ref.x, ref.y, ref.rotation, now.x, now.y, now.rotation, now.r, pairs, 1.0);
    if (bonds_now && bonds_ref) {
        std::vector<std::array<double, 2>> mid;
        for (std::size_t k = std::min(bonds_ref->size(), bonds_now->size()); k < bonds_now->size(); ++k)
            mid.push_back({(*bonds_now)[k].x, (*bonds_now)[k].y});
        src.broken_bonds = mid.size();
        src.breakage = true;
        add_bond_breakage(f, mid);
    }
    if (forces && !forces->empty()) {
        add_contact_force_stress(f, now, outline, *forces, src);
        src.stress = src.contacts_matched > 0;
    }
    // Cells less than half inside the specimen carry no field values (their circle samples too few
    // discs near the membranes).
    for (std::size_t k = 0; k < grid.size(); ++k)
        if (!std::isfinite(f.void_ratio[k])) {
            f.vx[k] = f.vy[k] = f.apr[k] = f.breakage_density[k] = no_data;
            f.sigma_1[k] = f.sigma_3[k] = f.angle_deg[k] = f.sigma_xx[k] = f.sigma_yy[k] = f.sigma_xy[k] = no_data;
        }
    return f;
}

/// The four criteria of spec section 9.
enum class band_criterion { deformation, stress, bond_breakage, apr };
inline constexpr std::array<band_criterion, 4> band_criteria{band_criterion::deformation, band_criterion::stress,
                                                             band_criterion::bond_breakage, band_criterion::apr};

[[nodiscard]] inline const char* criterion_name(band_criterion c) {
    switch (c) {
        case band_criterion::deformation: return "deformation";
        case band_criterion::stress: return "stress";
        case band_criterion::bond_breakage: return "bond_breakage";
        case band_criterion::apr: return "apr";
    }
    return "?";
}

/// The scalar field a criterion reads (empty optional when its data are missing).
[[nodiscard]] inline std::optional<scalar_field> criterion_field(const field_set& f, band_criterion c,
                                                                 const localization_sources& src) {
    switch (c) {
        case band_criterion::deformation: return shear_strain_field(f);
        case band_criterion::stress:
            if (!src.stress) return std::nullopt;
            return stress_direction_deviation(f);
        case band_criterion::bond_breakage:
            if (!src.breakage || src.broken_bonds == 0) return std::nullopt;
            return f.field(f.breakage_density);
        case band_criterion::apr: return absolute(f.field(f.apr));
    }
    return std::nullopt;
}

/// A band averaged over the criteria that found it.
struct averaged_band {
    double angle_deg = 0, inclination_deg = 0, thickness_d50 = 0;
    double inclination_spread = 0, thickness_spread_d50 = 0;  // max - min over the criteria
    int criteria = 0;
    int reaches_bottom = 0, reaches_top = 0;  // criteria whose band reaches the platen
    std::vector<std::string> names{};
};

struct averaged_bands {
    std::vector<averaged_band> bands{};  // the family rising to the right (direction < 90) first
    int type = 0;
};

/// Average of the criteria's bands. Bands are matched by family: direction below 90 degrees
/// (rising to the right) or above (rising to the left), so the two bands of a conjugate pair are
/// averaged separately; a criterion's strongest band of a family stands for it. The type is that
/// most criteria give; on a tie, that of the averaged bands (a band reaching a platen when most
/// of its criteria say so).
[[nodiscard]] inline averaged_bands average_bands(const std::vector<std::pair<std::string, band_analysis>>& found) {
    averaged_bands out;
    for (int family = 0; family < 2; ++family) {
        averaged_band a;
        double lo_i = 1e9, hi_i = -1e9, lo_t = 1e9, hi_t = -1e9;
        double cx = 0, cy = 0;
        for (const auto& [name, an] : found) {
            const band* pick = nullptr;
            for (const auto& b : an.bands)
                if ((b.angle_deg < 90) == (family == 0)) {
                    pick = &b;
                    break;
                }
            if (!pick) continue;
            ++a.criteria;
            a.names.push_back(name);
            cx += std::cos(2 * pick->angle_deg * std::numbers::pi / 180);
            cy += std::sin(2 * pick->angle_deg * std::numbers::pi / 180);
            a.inclination_deg += pick->inclination_deg;
            a.thickness_d50 += pick->thickness_d50;
            lo_i = std::min(lo_i, pick->inclination_deg), hi_i = std::max(hi_i, pick->inclination_deg);
            lo_t = std::min(lo_t, pick->thickness_d50), hi_t = std::max(hi_t, pick->thickness_d50);
            a.reaches_bottom += pick->reaches_bottom;
            a.reaches_top += pick->reaches_top;
        }
        if (a.criteria == 0) continue;
        a.inclination_deg /= a.criteria;
        a.thickness_d50 /= a.criteria;
        a.inclination_spread = hi_i - lo_i;
        a.thickness_spread_d50 = hi_t - lo_t;
        double ang = 0.5 * std::atan2(cy, cx) * 180 / std::numbers::pi;
        if (ang < 0) ang += 180;
        a.angle_deg = ang;
        out.bands.push_back(std::move(a));
    }
    std::vector<band> as_bands;
    for (const auto& a : out.bands) {
        band b;
        b.reaches_bottom = 2 * a.reaches_bottom > a.criteria;
        b.reaches_top = 2 * a.reaches_top > a.criteria;
        as_bands.push_back(b);
    }
    // The type: the one most criteria give (ties: the type of the averaged bands).
    std::array<int, 4> votes{};
    for (const auto& [name, an] : found)
        if (an.type > 0 && an.type < 4) ++votes[std::size_t(an.type)];
    const int from_average = band_type(as_bands);
    int best = 0;
    for (int t = 1; t < 4; ++t)
        if (votes[std::size_t(t)] > votes[std::size_t(best)] ||
            (votes[std::size_t(t)] == votes[std::size_t(best)] && votes[std::size_t(t)] > 0 && t == from_average))
            best = t;
    out.type = votes[std::size_t(best)] > 0 ? best : from_average;
    return out;
}

}  // namespace mhbs::measure
