// A kinematically driven two-disc rig for the MH bond tests (spec sections 1, 3, 4).
//
// Disc 0 is pinned at (x0, 0); disc 1 starts at (-x0, 0), so the centre distance is 2r + gap and
// the normal n = (1, 0), t = (0, 1). Before every step the test sets both discs' positions,
// velocities and spins exactly; the force evaluation of that step then sees exactly the prescribed
// kinematics (positions for u_n, velocities and spins for du_s and dtheta, Eq. 1), whatever the
// integrator does with the forces afterwards. The time step is fixed, so increments are exact.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include <catch2/catch.hpp>

#include "mhbs/core/core.hpp"
#include "mhbs/scene/scene.hpp"

namespace bond_test {

using hb = mhbs::contact::hydrate_bond;
using bonded_law = mhbs::contact::mh_bonded_law;
using mhbs::contact::bond_failure;
using mhbs::contact::bond_state;

template <class S>
using bonded_sim = mhbs::simulation<mhbs::scene_config<S, bonded_law, mhbs::integrate::undamped_leapfrog,
                                                       mhbs::neighbour::brute_force, mhbs::boundary::rigid_walls>>;

inline constexpr double radius = 3e-3;      // both discs (m); common radius r = 3 mm
inline constexpr double fixed_dt = 1e-7;    // far below dt_crit of a bonded pair (about 1.8e-6 s)
inline constexpr double kn_p = 6.0e8;       // particle part, Table 3
inline constexpr double mu_p = 0.5;

/// Round-number hydrate: E = 300 MPa, sigma_c = 6 MPa, sigma_t = 5 MPa, l_cr = 0.6 mm, l_min = 0.06 mm.
/// The policies default to the first choices (stiff_debris, constant l_min), whose numbers the
/// failure-path tests derive; the tests of the other policies name theirs.
inline hb::parameters round_bond(mhbs::contact::post_failure after = mhbs::contact::post_failure::stiff_debris,
                                 mhbs::contact::bond_thickness thickness = mhbs::contact::bond_thickness::constant) {
    hb::parameters p;
    p.E = 3.0e8;
    p.sigma_c = 6.0e6;
    p.sigma_t = 5.0e6;
    p.after = after;
    p.thickness = thickness;
    p.validate();
    return p;
}

/// t0 of the Eq. 7 bridge at beta_b = 1 for r = 3 mm: r (2 - sqrt(3/4) - 2 asin(1/2)) =
/// 3e-3 * (2 - 0.8660254038 - 1.0471975512) = 3e-3 * 0.0867770450 m.
inline constexpr double bridge_t0_3mm = 3e-3 * 0.0867770450;

/// The spec's numbers for a bond between two discs of radius `radius`, computed independently of
/// the kernel: Eq. 6 stiffnesses, Eq. 9 resistances.
struct bond_numbers {
    double mu_b, B, l_b, kn, ks, km, R_tb, R_cb;
    mhbs::envelope_parameters env;

    [[nodiscard]] double x(double fn) const { return (fn + R_tb) / (R_cb + R_tb); }
    /// Eq. 9c.
    [[nodiscard]] double R_sb(double fn) const {
        const double v = x(fn);
        return mu_b * R_cb * v * (1.0 + env.g_s * std::pow(std::log(1.0 / v), env.f_s));
    }
    /// Eq. 9d, r beta_b = B.
    [[nodiscard]] double R_rb(double fn) const {
        const double v = x(fn);
        return B * R_cb / 6.0 * v * (1.0 + env.g_r * std::pow(std::log(1.0 / v), env.f_r));
    }
};

inline bond_numbers numbers(const hb::parameters& p, double gap, double ri = radius, double rj = radius) {
    bond_numbers n{};
    const double r = 2.0 * ri * rj / (ri + rj);  // common radius (section 1)
    n.mu_b = p.mu_b;
    n.B = p.beta_b * r;                          // bond width (section 3)
    const double g = std::max(gap, 0.0);
    // Thickness policies (section 3); the bridge value is the hand-derived one for r = 3 mm.
    const double t0 = bridge_t0_3mm * r / 3e-3 * (p.beta_b == 1.0 ? 1.0 : NAN);
    switch (p.thickness) {
        case mhbs::contact::bond_thickness::constant: n.l_b = std::max(g, p.l_min); break;
        case mhbs::contact::bond_thickness::bridge: n.l_b = std::max(g, t0); break;
        case mhbs::contact::bond_thickness::gap_plus_bridge: n.l_b = g + t0; break;
    }
    n.kn = n.B * p.E / n.l_b;                    // Eq. 6a
    n.ks = n.kn / 1.5;                           // Eq. 6b
    n.km = n.kn * n.B * n.B / 12.0;              // Eq. 6c
    n.R_tb = n.B * p.sigma_t;                    // Eq. 9a
    n.R_cb = n.B * p.sigma_c;                    // Eq. 9b
    n.env = mhbs::envelope_parameters_from_lcr(p.l_cr);
    return n;
}

template <class S = double>
class pair_rig {
public:
    using sim_type = bonded_sim<S>;

    /// gap > 0: discs apart; gap < 0: overlapping by -gap at formation.
    pair_rig(const hb::parameters& bond, double gap, bool form = true, double dt = fixed_dt)
        : x0_(-(radius + 0.5 * gap)), sim_(make_settings(bond, dt), {}, make_discs(x0_)) {
        if (form) formed_ = sim_.form_bonds();
    }

    sim_type& sim() noexcept { return sim_; }
    const sim_type& sim() const noexcept { return sim_; }
    [[nodiscard]] std::size_t formed() const noexcept { return formed_; }
    [[nodiscard]] double x0() const noexcept { return x0_; }
    /// Centre distance at formation.
    [[nodiscard]] double d0() const noexcept { return -2.0 * x0_; }

    /// Sets disc 1 at distance d from disc 0, polar angle phi, with velocity (vx, vy); spins w0, w1.
    /// Disc 0 stays pinned with zero velocity. Then runs one step. Returns the overlap u_n seen.
    double step_polar(double d, double phi, double vx1, double vy1, double w0 = 0, double w1 = 0) {
        auto& p = sim_.particles();
        p.x[0] = S(x0_);
        p.y[0] = S(0);
        p.vx[0] = p.vy[0] = S(0);
        p.w[0] = S(w0);
        p.x[1] = S(x0_ + d * std::cos(phi));
        p.y[1] = S(d * std::sin(phi));
        p.vx[1] = S(vx1);
        p.vy[1] = S(vy1);
        p.w[1] = S(w1);
        sim_.set_bond_tag(double(sim_.step_count()) * 1e-3 + 0.5);
        sim_.step();
        check_log_invariant();
        return 2.0 * radius - d;
    }

    /// Normal loading: disc 1 on the x axis at distance d, moving at vx (radial).
    double step_normal(double d, double vx1 = 0) { return step_polar(d, 0.0, vx1, 0.0); }

    /// Disc 1 at distance d and angle phi, moving along t = (-sin phi, cos phi) so that the shear
    /// increment of this step is du_s = dus (Eq. 1 with v_i = 0); spins w0, w1.
    double step_orbit(double d, double phi, double dus, double w0 = 0, double w1 = 0) {
        const double v = dus / sim_.dt();
        return step_polar(d, phi, -v * std::sin(phi), v * std::cos(phi), w0, w1);
    }

    [[nodiscard]] bool has_row() const noexcept { return sim_.contacts().size() > 0; }
    [[nodiscard]] double fn() const { return has_row() ? double(sim_.contacts().fn[0]) : 0.0; }
    [[nodiscard]] double fs() const { return has_row() ? double(sim_.contacts().fs[0]) : 0.0; }
    [[nodiscard]] double m() const { return has_row() ? double(sim_.contacts().m[0]) : 0.0; }
    [[nodiscard]] double column(std::size_t c) const {
        return has_row() ? double(sim_.contacts().history[bonded_law::bond_offset + c][0]) : 0.0;
    }
    [[nodiscard]] bond_state state() const { return bond_state(int(column(hb::state))); }
    [[nodiscard]] double fs_b() const { return column(hb::fs); }
    [[nodiscard]] double m_b() const { return column(hb::m); }

    /// Spec section 4 bookkeeping: every formed bond is intact or counted broken, at every step.
    void check_log_invariant() const {
        const auto& log = sim_.bonds();
        REQUIRE(std::int64_t(log.formed) == log.broken_total() + std::int64_t(sim_.intact_bonds()));
        REQUIRE(log.events.size() == std::size_t(log.broken_total()));
    }

private:
    double x0_;
    sim_type sim_;
    std::size_t formed_ = 0;

    static typename sim_type::settings make_settings(const hb::parameters& bond, double dt) {
        typename sim_type::settings s;
        s.contact.bond = bond;
        s.time_step.mode = mhbs::time_step_mode::fixed;
        s.time_step.dt = dt;
        return s;
    }
    static mhbs::packing make_discs(double x0) {
        mhbs::packing d;
        d.add(x0, 0.0, radius);
        d.add(-x0, 0.0, radius);
        return d;
    }
};

}  // namespace bond_test
