// Average stress inside a measurement circle (spec section 9), compression positive:
//
//   sigma_ij = -((1 - n) / sum_p A_p) sum_p sum_c (x_c - x_p)_i F_j^(c on p)
//
// over the discs p whose centres lie in the circle, for every contact c of p that carries force.
// A_p = pi r_p^2, n the circle's porosity (exact lens areas, circle_porosity.hpp), so
// (1 - n) / sum A_p is 1 / (the region the discs stand for). The leading minus makes compression
// positive: a compressive contact pushes p away from the contact point, so (x_c - x_p) . F < 0.
// Contact point x_c = x_i + (r_i - u_n/2) n (spec section 1). Wall and membrane forces are not in
// the contact store, so circles should stay a disc diameter or more away from the boundary.
//
// The tensor is symmetrised before the principal values (the antisymmetric part is the sum of
// contact moments, which vanishes in equilibrium); sigma_1 >= sigma_3 with the direction of
// sigma_1 in degrees from the x axis, in (-90, 90].
#pragma once

#include <cmath>
#include <cstddef>
#include <numbers>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "mhbs/core/particle_store.hpp"
#include "mhbs/measure/circle_porosity.hpp"
#include "mhbs/measure/concepts.hpp"
#include "mhbs/measure/measurement_circle.hpp"

namespace mhbs::measure {

/// A 2D stress tensor (Pa), compression positive; xy and yx kept separately as measured.
struct stress_tensor {
    double xx = 0, xy = 0, yx = 0, yy = 0;
};

struct principal_stress {
    double sigma_1 = 0, sigma_3 = 0;  // major, minor (compression positive)
    double angle_deg = 0;             // direction of sigma_1 from the x axis, (-90, 90]
};

/// Principal values and direction of the symmetric part, with Eigen's 2x2 self-adjoint solver.
[[nodiscard]] inline principal_stress principal(const stress_tensor& s) {
    Eigen::Matrix2d m;
    const double off = 0.5 * (s.xy + s.yx);
    m << s.xx, off, off, s.yy;
    // computeDirect: the closed-form 2x2 path (no tridiagonalisation, no iteration).
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig;
    eig.computeDirect(m);
    principal_stress p;
    p.sigma_3 = eig.eigenvalues()(0);  // ascending order
    p.sigma_1 = eig.eigenvalues()(1);
    const Eigen::Vector2d v = eig.eigenvectors().col(1);
    double a = std::atan2(v(1), v(0)) * 180.0 / std::numbers::pi;
    if (a <= -90) a += 180;
    if (a > 90) a -= 180;
    p.angle_deg = a;
    return p;
}

struct average_stress_result {
    stress_tensor sigma{};
    principal_stress principal{};
    std::size_t discs = 0;      // discs with centre in the circle
    std::size_t contacts = 0;   // force-carrying contact ends counted
    double porosity = 0;
};

namespace detail {

/// Sum of (x_c - x_p) (x) F over the ends of one contact that lie in the circle. dx, dy = x_j - x_i
/// (minimum image applied), (fx, fy) = force on i.
inline void add_contact_dyad(double (&sum)[2][2], double dx, double dy, double ri, double rj, double fx, double fy,
                             bool i_in, bool j_in) noexcept {
    const double d = std::hypot(dx, dy);
    if (!(d > 0)) return;
    const double nx = dx / d, ny = dy / d;
    const double un = ri + rj - d;
    const double a = ri - 0.5 * un;  // x_c - x_i = a n;  x_c - x_j = (a - d) n
    if (i_in) {
        sum[0][0] += a * nx * fx;
        sum[0][1] += a * nx * fy;
        sum[1][0] += a * ny * fx;
        sum[1][1] += a * ny * fy;
    }
    if (j_in) {  // j receives -F
        const double b = a - d;
        sum[0][0] -= b * nx * fx;
        sum[0][1] -= b * nx * fy;
        sum[1][0] -= b * ny * fx;
        sum[1][1] -= b * ny * fy;
    }
}

[[nodiscard]] inline average_stress_result finish_stress(const double (&sum)[2][2], double solid_of_centres,
                                                         double porosity) {
    average_stress_result res;
    res.porosity = porosity;
    if (solid_of_centres > 0) {
        const double f = -(1.0 - porosity) / solid_of_centres;
        res.sigma = {f * sum[0][0], f * sum[0][1], f * sum[1][0], f * sum[1][1]};
    }
    res.principal = principal(res.sigma);
    return res;
}

}  // namespace detail

/// Average stress in `circle` from the simulation's discs and contact forces (last step).
template <class S, ContactRecords C, class Space = open_space>
    requires BranchRule<Space, S>
[[nodiscard]] average_stress_result average_stress(const measurement_circle& circle, const particle_store<S>& p,
                                                   const C& contacts, const Space& space = {}) {
    double sum[2][2] = {{0, 0}, {0, 0}};
    std::size_t ends = 0;
    for (std::size_t k = 0; k < contacts.size(); ++k) {
        if (!carries_force(contacts, k)) continue;
        const std::size_t i = std::size_t(contacts.i[k]), j = std::size_t(contacts.j[k]);
        const bool i_in = circle.contains(double(p.x[i]), double(p.y[i]));
        const bool j_in = circle.contains(double(p.x[j]), double(p.y[j]));
        if (!i_in && !j_in) continue;
        S dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
        space.minimum_image(dx, dy);
        detail::add_contact_dyad(sum, double(dx), double(dy), double(p.r[i]), double(p.r[j]), double(contacts.fx[k]),
                                 double(contacts.fy[k]), i_in, j_in);
        ends += std::size_t(i_in) + std::size_t(j_in);
    }
    double solid = 0;
    std::size_t discs = 0;
    for (std::size_t q = 0; q < p.size(); ++q)
        if (circle.contains(double(p.x[q]), double(p.y[q]))) {
            solid += std::numbers::pi * double(p.r[q]) * double(p.r[q]);
            ++discs;
        }
    auto res = detail::finish_stress(sum, solid, circle_porosity(circle, p).porosity);
    res.discs = discs;
    res.contacts = ends;
    return res;
}

}  // namespace mhbs::measure
