// Automatic shear-band metrics from a scalar field on a grid (spec section 9): inclination in
// degrees from the horizontal, thickness (in D50), the band's extent, and the band type.
//
// Why this method (docs/analysis.md has the equations): a band is a straight strip where the
// field stands out. A Hough-like scan over line angles and offsets finds the strip whose mean is
// highest; a straight-line fit of the band's centre line then fixes angle and offset to a fraction
// of a cell, because a scan alone cannot resolve the angle of a strip much wider than its scan
// window. Thickness is the full width at half maximum (FWHM) of the field's profile across the
// line, averaged along the band's extent; FWHM needs no model of the profile (top-hat, Gaussian
// or measured). Two crossing (conjugate) bands: detect the strongest, blank its strip, detect
// again, keep the second only if its contrast is a fair fraction of the first's.
//
// Everything here is plain non-template code on `scalar_field`; NaN cells are ignored.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <vector>

#include "mhbs/measure/scalar_field.hpp"

namespace mhbs::measure {

struct band_options {
    int max_bands = 2;
    double coarse_step_deg = 1.0;      // scan step over [0, 180)
    double fine_step_deg = 0.1;        // second scan, +- fine_window_deg around the coarse best
    double fine_window_deg = 1.5;
    int refine_iterations = 4;         // centre-line fits
    double min_relative_contrast = 0.35;  // a second band needs this fraction of the first's contrast
    double min_length_fraction = 0.25;    // band extent >= this x min(width, height) of the grid
    double d50 = 1.0;                  // unit of thickness_d50 (m)
    double platen_tolerance = 0;       // a band end this close to a platen reaches it; 0: max(2 h, FWHM)
    int max_gap_cells = 2;             // gaps along a band up to this many cells do not end it
};

struct band {
    double angle_deg = 0;        // direction of the centre line from +x, [0, 180)
    double inclination_deg = 0;  // acute angle to the horizontal, [0, 90]
    double thickness = 0;        // FWHM of the cross profile (m)
    double thickness_d50 = 0;
    double contrast = 0;         // profile peak above the field's median
    double cx = 0, cy = 0;       // middle of the band's extent, on the centre line
    double start_x = 0, start_y = 0, end_x = 0, end_y = 0;  // ends of the extent (start lower)
    double length = 0;
    bool reaches_bottom = false, reaches_top = false;
    std::vector<double> profile_offset{}, profile_value{};  // cross profile (offset m, field - median)
};

struct band_analysis {
    std::vector<band> bands{};
    int type = 0;          // spec section 9: 1, 2 or 3; 0 when no band was found
    double background = 0; // median of the field
};

/// Spec section 9: (1) two bands, both reaching the lower platen; (2) a band reaching a platen;
/// (3) a band at mid-height that reaches neither platen. 0 when there is no band.
[[nodiscard]] inline int band_type(const std::vector<band>& bands) noexcept {
    if (bands.empty()) return 0;
    int bottom = 0;
    bool any_platen = false;
    for (const band& b : bands) {
        bottom += b.reaches_bottom;
        any_platen = any_platen || b.reaches_bottom || b.reaches_top;
    }
    if (bands.size() >= 2 && bottom >= 2) return 1;
    return any_platen ? 2 : 3;
}

namespace detail {

struct band_cell {
    double x, y, g;  // position relative to the grid centre, field minus median
    bool blanked;
};

struct line_fit {
    double theta = 0, rho = 0, score = -std::numeric_limits<double>::infinity();
};

inline double deg(double rad) { return rad * 180.0 / std::numbers::pi; }
inline double rad(double d) { return d * std::numbers::pi / 180.0; }

/// Best offset at angle theta: the mean of g over a strip 1.5 h wide (3 bins of h/2).
inline line_fit scan_angle(const std::vector<band_cell>& cells, double theta, double h, double reach,
                           double min_count) {
    const double nx = -std::sin(theta), ny = std::cos(theta);
    const double bw = 0.5 * h;
    const int nb = int(std::ceil(2 * reach / bw)) + 1;
    std::vector<double> sum(std::size_t(nb), 0.0), cnt(std::size_t(nb), 0.0);
    for (const auto& c : cells) {
        if (c.blanked) continue;
        const int b = std::clamp(int(std::floor((c.x * nx + c.y * ny + reach) / bw)), 0, nb - 1);
        sum[std::size_t(b)] += c.g;
        cnt[std::size_t(b)] += 1;
    }
    line_fit best;
    best.theta = theta;
    for (int b = 1; b + 1 < nb; ++b) {
        const double n = cnt[std::size_t(b - 1)] + cnt[std::size_t(b)] + cnt[std::size_t(b + 1)];
        if (n < min_count) continue;
        const double m = (sum[std::size_t(b - 1)] + sum[std::size_t(b)] + sum[std::size_t(b + 1)]) / n;
        if (m > best.score) {
            best.score = m;
            best.rho = (b + 0.5) * bw - reach;
        }
    }
    return best;
}

struct profile_result {
    std::vector<double> offset, value;
    double peak = 0, left = 0, right = 0;  // half-maximum crossings (offsets)
    bool ok = false;
};

/// Cross profile of g within |delta| < span over cells whose along-line coordinate is in [t0, t1].
inline profile_result cross_profile(const std::vector<band_cell>& cells, double theta, double rho, double t0,
                                    double t1, double span, double h, double centre_window) {
    const double ux = std::cos(theta), uy = std::sin(theta), nx = -uy, ny = ux;
    const double bw = 0.25 * h;
    const int nb = 2 * int(std::ceil(span / bw));
    std::vector<double> sum(std::size_t(nb), 0.0), cnt(std::size_t(nb), 0.0);
    for (const auto& c : cells) {
        if (c.blanked) continue;
        const double t = c.x * ux + c.y * uy;
        if (t < t0 || t > t1) continue;
        const double d = c.x * nx + c.y * ny - rho;
        if (std::abs(d) >= span) continue;
        const int b = std::clamp(int(std::floor((d + span) / bw)), 0, nb - 1);
        sum[std::size_t(b)] += c.g;
        cnt[std::size_t(b)] += 1;
    }
    profile_result p;
    for (int b = 0; b < nb; ++b)
        if (cnt[std::size_t(b)] > 0) {
            p.offset.push_back((b + 0.5) * bw - span);
            p.value.push_back(sum[std::size_t(b)] / cnt[std::size_t(b)]);
        }
    const std::size_t n = p.value.size();
    if (n < 3) return p;
    // Light smoothing (3 neighbouring non-empty bins) before looking for the peak and crossings.
    std::vector<double> s(n);
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t a = k > 0 ? k - 1 : k, b = std::min(n - 1, k + 1);
        double acc = 0;
        for (std::size_t q = a; q <= b; ++q) acc += p.value[q];
        s[k] = acc / double(b - a + 1);
    }
    std::size_t top = n;
    for (std::size_t k = 0; k < n; ++k)
        if (std::abs(p.offset[k]) <= centre_window && (top == n || s[k] > s[top])) top = k;
    if (top == n || !(s[top] > 0)) return p;
    // The peak is the mean of the unsmoothed bins above 90 % of the smoothed maximum near the top
    // (a plateau for a top-hat band, the crest for a peaked one).
    double pk = 0;
    int np = 0;
    for (std::size_t k = 0; k < n; ++k)
        if (std::abs(p.offset[k] - p.offset[top]) <= centre_window && s[k] >= 0.9 * s[top]) {
            pk += p.value[k];
            ++np;
        }
    p.peak = np ? pk / np : s[top];
    const double half = 0.5 * p.peak;
    std::size_t k = top;
    while (k > 0 && p.value[k - 1] >= half) --k;
    if (k == 0) return p;
    p.left = p.offset[k - 1] + (half - p.value[k - 1]) * (p.offset[k] - p.offset[k - 1]) / (p.value[k] - p.value[k - 1]);
    k = top;
    while (k + 1 < n && p.value[k + 1] >= half) ++k;
    if (k + 1 >= n) return p;
    p.right = p.offset[k] + (p.value[k] - half) * (p.offset[k + 1] - p.offset[k]) / (p.value[k] - p.value[k + 1]);
    p.ok = p.right > p.left;
    return p;
}

struct extent_result {
    double t0 = 0, t1 = 0;
    bool ok = false;
};

/// Longest run along the line where the strip |delta| < half_width has a mean g above `level`.
inline extent_result band_extent(const std::vector<band_cell>& cells, double theta, double rho, double half_width,
                                 double level, double h, double reach, int max_gap) {
    const double ux = std::cos(theta), uy = std::sin(theta), nx = -uy, ny = ux;
    const int nb = int(std::ceil(2 * reach / h)) + 1;
    std::vector<double> sum(std::size_t(nb), 0.0), cnt(std::size_t(nb), 0.0);
    for (const auto& c : cells) {  // blanked cells count: a band goes on across the one it crosses
        const double d = c.x * nx + c.y * ny - rho;
        if (std::abs(d) > half_width) continue;
        const int b = std::clamp(int(std::floor((c.x * ux + c.y * uy + reach) / h)), 0, nb - 1);
        sum[std::size_t(b)] += c.g;
        cnt[std::size_t(b)] += 1;
    }
    extent_result best;
    int run_start = -1, last_on = -1;
    double best_len = -1;
    auto close_run = [&] {
        if (run_start < 0) return;
        const double len = double(last_on - run_start + 1);
        if (len > best_len) {
            best_len = len;
            best.t0 = run_start * h - reach;
            best.t1 = (last_on + 1) * h - reach;
            best.ok = true;
        }
    };
    for (int b = 0; b < nb; ++b) {
        const bool has = cnt[std::size_t(b)] > 0;
        const bool on = has && sum[std::size_t(b)] / cnt[std::size_t(b)] >= level;
        if (on) {
            if (run_start < 0 || b - last_on - 1 > max_gap) {
                close_run();
                run_start = b;
            }
            last_on = b;
        }
    }
    close_run();
    return best;
}

/// Straight-line fit of the band centre: per along-line bin of width h, the g-weighted mean offset
/// of cells within |delta| < half_width (g clipped at 0); bins cut by the grid edge are skipped.
/// Returns the corrected (theta, rho).
inline void refine_centre_line(const std::vector<band_cell>& cells, double& theta, double& rho, double half_width,
                               double t0, double t1, double h) {
    const double ux = std::cos(theta), uy = std::sin(theta), nx = -uy, ny = ux;
    const int nb = std::max(1, int(std::ceil((t1 - t0) / h)));
    std::vector<double> w(std::size_t(nb), 0.0), wd(std::size_t(nb), 0.0), cnt(std::size_t(nb), 0.0);
    for (const auto& c : cells) {
        if (c.blanked) continue;
        const double t = c.x * ux + c.y * uy;
        if (t < t0 || t >= t1) continue;
        const double d = c.x * nx + c.y * ny - rho;
        if (std::abs(d) > half_width) continue;
        const int b = std::clamp(int((t - t0) / h), 0, nb - 1);
        const double g = std::max(0.0, c.g);
        w[std::size_t(b)] += g;
        wd[std::size_t(b)] += g * d;
        cnt[std::size_t(b)] += 1;
    }
    const double full = 2 * half_width / h;  // cells of a bin fully inside the grid, about
    double S = 0, St = 0, Sd = 0, Stt = 0, Std = 0;
    for (int b = 0; b < nb; ++b) {
        if (w[std::size_t(b)] <= 0 || cnt[std::size_t(b)] < 0.8 * full) continue;
        const double t = t0 + (b + 0.5) * h, d = wd[std::size_t(b)] / w[std::size_t(b)];
        const double q = w[std::size_t(b)];
        S += q;
        St += q * t;
        Sd += q * d;
        Stt += q * t * t;
        Std += q * t * d;
    }
    const double den = S * Stt - St * St;
    if (!(S > 0) || !(den > 1e-12 * S * S * h * h)) return;
    const double slope = (S * Std - St * Sd) / den, icept = (Sd - slope * St) / S;
    // Centre line: delta = icept + slope t, i.e. points t u + (rho + icept + slope t) n.
    const double dtheta = std::atan(slope);
    const double px = (rho + icept) * nx, py = (rho + icept) * ny;  // the line's point at t = 0
    theta += dtheta;
    rho = px * (-std::sin(theta)) + py * std::cos(theta);
}

inline double median_of(std::vector<double> v) {
    if (v.empty()) return 0;
    const std::size_t m = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(m), v.end());
    return v[m];
}

}  // namespace detail

/// Detects up to `o.max_bands` straight bands where the field is high (take |APR| or a
/// deviation first for signed quantities). See the file comment and docs/analysis.md.
[[nodiscard]] inline band_analysis detect_bands(const scalar_field& f, const band_options& o = {}) {
    using namespace detail;
    band_analysis res;
    const grid_layout& g = f.grid;
    const double h = g.spacing;
    const double xc = 0.5 * (g.x0 + g.x1()), yc = 0.5 * (g.y0 + g.y1());
    std::vector<double> valid;
    for (double v : f.value)
        if (std::isfinite(v)) valid.push_back(v);
    if (valid.size() < 9) return res;
    res.background = median_of(valid);
    std::vector<band_cell> cells;
    cells.reserve(valid.size());
    for (std::size_t k = 0; k < g.size(); ++k)
        if (std::isfinite(f.value[k]))
            cells.push_back({g.cx(g.ix(k)) - xc, g.cy(g.iy(k)) - yc, f.value[k] - res.background, false});
    const double W = g.x1() - g.x0, H = g.y1() - g.y0;
    const double reach = 0.5 * std::hypot(W, H) + h;
    const double min_len = o.min_length_fraction * std::min(W, H);
    const double min_count = 1.5 * min_len / h;

    for (int nb = 0; nb < o.max_bands; ++nb) {
        // 1. coarse and fine scans.
        line_fit best;
        for (double a = 0; a < 180; a += o.coarse_step_deg) {
            const auto l = scan_angle(cells, rad(a), h, reach, min_count);
            if (l.score > best.score) best = l;
        }
        if (!std::isfinite(best.score) || !(best.score > 0)) break;
        const double a0 = deg(best.theta);
        for (double a = a0 - o.fine_window_deg; a <= a0 + o.fine_window_deg + 1e-9; a += o.fine_step_deg) {
            const auto l = scan_angle(cells, rad(a), h, reach, min_count);
            if (l.score > best.score) best = l;
        }
        double theta = best.theta, rho = best.rho;

        // 2. first profile over the whole line, extent, then centre-line fits.
        auto prof = cross_profile(cells, theta, rho, -reach, reach, std::max(0.25 * std::min(W, H), 6 * h), h, 2 * h);
        if (!prof.ok) break;
        double width = prof.right - prof.left;
        rho += 0.5 * (prof.left + prof.right);
        extent_result ext;
        for (int it = 0; it < o.refine_iterations; ++it) {
            ext = band_extent(cells, theta, rho, std::max(0.5 * width, 0.75 * h), 0.5 * prof.peak, h, reach, o.max_gap_cells);
            if (!ext.ok) break;
            refine_centre_line(cells, theta, rho, std::max(width, 2 * h), ext.t0, ext.t1, h);
            prof = cross_profile(cells, theta, rho, ext.t0, ext.t1, std::max(3 * width, 6 * h), h, std::max(0.5 * width, 2 * h));
            if (!prof.ok) break;
            width = prof.right - prof.left;
            rho += 0.5 * (prof.left + prof.right);
        }
        if (!ext.ok || !prof.ok) break;
        ext = band_extent(cells, theta, rho, std::max(0.5 * width, 0.75 * h), 0.5 * prof.peak, h, reach, o.max_gap_cells);
        if (!ext.ok || ext.t1 - ext.t0 < min_len) break;
        prof = cross_profile(cells, theta, rho, ext.t0, ext.t1, std::max(3 * width, 6 * h), h, std::max(0.5 * width, 2 * h));
        if (!prof.ok) break;
        width = prof.right - prof.left;
        rho += 0.5 * (prof.left + prof.right);
        if (!res.bands.empty() && prof.peak < o.min_relative_contrast * res.bands.front().contrast) break;

        // 3. record the band.
        band b;
        double a = std::fmod(deg(theta), 180.0);
        if (a < 0) a += 180;
        // Turning the direction by 180 degrees flips the normal, hence rho and the along coordinate.
        if (std::lround((deg(theta) - a) / 180.0) % 2 != 0) rho = -rho;
        theta = rad(a);
        const double ux = std::cos(theta), uy = std::sin(theta), nx = -uy, ny = ux;
        ext = band_extent(cells, theta, rho, std::max(0.5 * width, 0.75 * h), 0.5 * prof.peak, h, reach, o.max_gap_cells);
        b.angle_deg = a;
        b.inclination_deg = a <= 90 ? a : 180 - a;
        b.thickness = width;
        b.thickness_d50 = width / o.d50;
        b.contrast = prof.peak;
        double sx = xc + ext.t0 * ux + rho * nx, sy = yc + ext.t0 * uy + rho * ny;
        double ex = xc + ext.t1 * ux + rho * nx, ey = yc + ext.t1 * uy + rho * ny;
        if (sy > ey) {
            std::swap(sx, ex);
            std::swap(sy, ey);
        }
        b.start_x = sx, b.start_y = sy, b.end_x = ex, b.end_y = ey;
        b.cx = 0.5 * (sx + ex), b.cy = 0.5 * (sy + ey);
        b.length = ext.t1 - ext.t0;
        const double tol = o.platen_tolerance > 0 ? o.platen_tolerance : std::max(2 * h, width);
        b.reaches_bottom = sy <= g.y0 + tol;
        b.reaches_top = ey >= g.y1() - tol;
        b.profile_offset = prof.offset;
        b.profile_value = prof.value;
        res.bands.push_back(std::move(b));

        // 4. blank the band's strip (its extent, +- one FWHM) before looking for the next one.
        for (auto& c : cells) {
            const double t = c.x * ux + c.y * uy, d = c.x * nx + c.y * ny - rho;
            if (std::abs(d) < std::max(width, 2 * h) && t > ext.t0 - width && t < ext.t1 + width) c.blanked = true;
        }
    }
    res.type = band_type(res.bands);
    return res;
}

}  // namespace mhbs::measure
