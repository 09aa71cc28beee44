// How the fields change across a detected shear band: the cells of a field set binned by their
// signed distance to the band's centre line (the middle 80 % of its extent, so the ends and the
// boundaries do not mix in), with the mean void ratio, shear strain, APR and bond breakage per bin
// and the mean stress tensor turned into the band's frame. Traction continuity across a band
// keeps sigma_nn and sigma_nt the same on both sides; only sigma_tt and the principal direction can
// jump, which is what the stress criterion would have to see.
// Cold path: plain data, non-template inline functions.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "mhbs/io/svg_canvas.hpp"  // io::write_file_atomically
#include "mhbs/measure/field_grid.hpp"
#include "mhbs/measure/scalar_field.hpp"
#include "mhbs/measure/shear_band.hpp"

namespace mhbs::measure {

struct band_profile_bin {
    double offset = 0;       // centre of the bin: signed distance to the centre line (m), + to the left of start -> end
    std::size_t cells = 0;   // cells with a stress value in the bin
    double void_ratio = 0, shear_strain = 0, apr = 0, breakage_density = 0;
    double sigma_nn = 0, sigma_tt = 0, sigma_nt = 0;  // mean tensor in the band frame (Pa, compression > 0)
    double sigma_1_angle_deg = 0;  // principal direction of the mean tensor, from +x, (-90, 90]
};

/// Bins of width `bin` (m) out to `half_width` (m) on both sides of `b`. `shear` is the deformation
/// criterion's field on the same grid (nullptr: not reported).
[[nodiscard]] inline std::vector<band_profile_bin> band_profile(const field_set& f, const scalar_field* shear,
                                                                const band& b, double bin, double half_width) {
    const double a = b.angle_deg * std::numbers::pi / 180.0;
    const double tx = std::cos(a), ty = std::sin(a), nx = -ty, ny = tx;
    const int bins = int(std::ceil(half_width / bin - 1e-9));
    std::vector<band_profile_bin> out(std::size_t(2 * bins));
    std::vector<double> sxx(out.size()), syy(out.size()), sxy(out.size());
    std::vector<std::size_t> n_void(out.size()), n_shear(out.size()), n_apr(out.size()), n_break(out.size());
    const auto& g = f.grid;
    for (std::size_t k = 0; k < g.size(); ++k) {
        const double dx = g.cx(g.ix(k)) - b.cx, dy = g.cy(g.iy(k)) - b.cy;
        const double along = dx * tx + dy * ty, across = dx * nx + dy * ny;
        if (std::abs(along) > 0.4 * b.length || std::abs(across) >= bins * bin) continue;
        const double slot = std::floor(across / bin) + bins;
        if (slot < 0 || slot >= double(out.size())) continue;  // rounding at the outer edge
        const std::size_t q = std::size_t(slot);
        auto& o = out[q];
        if (std::isfinite(f.void_ratio[k])) o.void_ratio += f.void_ratio[k], ++n_void[q];
        if (shear && std::isfinite(shear->value[k])) o.shear_strain += shear->value[k], ++n_shear[q];
        if (std::isfinite(f.apr[k])) o.apr += f.apr[k], ++n_apr[q];
        if (std::isfinite(f.breakage_density[k])) o.breakage_density += f.breakage_density[k], ++n_break[q];
        if (std::isfinite(f.sigma_xx[k])) sxx[q] += f.sigma_xx[k], syy[q] += f.sigma_yy[k], sxy[q] += f.sigma_xy[k], ++o.cells;
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    auto mean = [&](double s, std::size_t n) { return n ? s / double(n) : nan; };
    for (std::size_t q = 0; q < out.size(); ++q) {
        auto& o = out[q];
        o.offset = (double(q) - bins + 0.5) * bin;
        o.void_ratio = mean(o.void_ratio, n_void[q]);
        o.shear_strain = mean(o.shear_strain, n_shear[q]);
        o.apr = mean(o.apr, n_apr[q]);
        o.breakage_density = mean(o.breakage_density, n_break[q]);
        const double xx = mean(sxx[q], o.cells), yy = mean(syy[q], o.cells), xy = mean(sxy[q], o.cells);
        o.sigma_nn = xx * nx * nx + yy * ny * ny + 2 * xy * nx * ny;
        o.sigma_tt = xx * tx * tx + yy * ty * ty + 2 * xy * tx * ty;
        o.sigma_nt = xx * nx * tx + yy * ny * ty + xy * (nx * ty + ny * tx);
        o.sigma_1_angle_deg = o.cells ? 0.5 * std::atan2(2 * xy, xx - yy) * 180.0 / std::numbers::pi : nan;
    }
    return out;
}

/// One row per bin: offset in m and in D50, then the means.
inline void write_band_profile_csv(const std::vector<band_profile_bin>& p, double d50, const std::string& path) {
    std::string text = "offset_m,offset_d50,cells,void_ratio,shear_strain,apr,breakage_density,sigma_nn,sigma_tt,sigma_nt,"
                       "sigma_1_angle_deg\n";
    for (const auto& o : p)
        text += fmt::format("{:.6g},{:.4g},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.4g}\n", o.offset,
                            o.offset / d50, o.cells, o.void_ratio, o.shear_strain, o.apr, o.breakage_density, o.sigma_nn,
                            o.sigma_tt, o.sigma_nt, o.sigma_1_angle_deg);
    io::write_file_atomically(path, text);
}

}  // namespace mhbs::measure
