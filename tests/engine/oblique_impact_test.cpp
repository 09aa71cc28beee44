// Oblique impact of two equal discs: tangential impulse and spin in the sliding and the sticking
// regime of the Coulomb spring (spec sections 1, 2, Eq. 4a, 4b).
//
// Geometry: disc 0 (i) at rest at the origin, disc 1 (j) touching it at (2r, 0) (u_n = 0 exactly)
// and moving with (-vn, +vt). So n = (1, 0), t = (0, 1), du_s = (vt - (w0 + w1) r) dt > 0 and both
// discs are spun counter-clockwise by torque Fs r (spec sign convention).
//
// Impulse-momentum for two equal discs, m each, I = m r^2 / 2 (so r^2 / I = 2 / m):
//   relative normal velocity changes by  2 Jn / m,
//   relative tangential slip changes by  Jt (1/m + 1/m) + Jt r (r/I + r/I) = 6 Jt / m.
// An elastic normal impact (no damping) has Jn = m vn.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/engine_support.hpp"
#include "mhbs/core/core.hpp"
#include "mhbs/scene/scene.hpp"

namespace {

using impact_scene = mhbs::simulation<mhbs::scene_config<double, mhbs::contact::frictional_law,
                                                         mhbs::integrate::undamped_leapfrog,
                                                         mhbs::neighbour::brute_force, mhbs::boundary::rigid_walls>>;

constexpr double r = 3e-3;

struct impact {
    double jn = 0, jt = 0;         // sums of fn dt, fs dt over the contact (impulse on disc 0)
    int steps_in_contact = 0;
    double worst_slide_error = 0;  // max | |fs| - mu fn | / (mu fn) over contact steps
    double max_stick_ratio = 0;    // max |fs| / (mu fn)
    double min_fs_over_fn = 1e300, max_fs_over_fn = 0;
    double slip_min = 1e300;       // smallest slip velocity (v1 - v0).t - (w0 + w1) r seen in contact
};

impact run_impact(impact_scene::settings s, double vn, double vt, double& w0, double& w1, double& vy0) {
    mhbs::packing discs;
    discs.add(0.0, 0.0, r);
    discs.add(2 * r, 0.0, r);
    s.neighbours.skin = 1e-4;  // the touching pair is a row from the first step
    // Step: 1/2000 of the contact time pi sqrt(m_eff / kn) (a fine resolution; far below dt_crit).
    const double m = engine_test::disc_mass(r);
    s.time_step.mode = mhbs::time_step_mode::fixed;
    s.time_step.dt = std::numbers::pi * std::sqrt(0.5 * m / s.contact.particle.kn) / 2000;
    impact_scene sim(s, {}, discs);
    auto& p = sim.particles();
    p.vx[1] = -vn;
    p.vy[1] = vt;
    const double mu = s.contact.particle.mu;
    impact out;
    bool was_touching = false;
    for (int k = 0; k < 100000; ++k) {
        sim.step();
        const auto& c = sim.contacts();
        REQUIRE(c.size() == 1);
        const double fn = c.fn[0], fs = c.fs[0];
        if (fn > 0) {
            was_touching = true;
            ++out.steps_in_contact;
            out.jn += fn * sim.dt();
            out.jt += fs * sim.dt();
            out.worst_slide_error = std::max(out.worst_slide_error, std::abs(std::abs(fs) - mu * fn) / (mu * fn));
            out.max_stick_ratio = std::max(out.max_stick_ratio, std::abs(fs) / (mu * fn));
            // Fs / Fn over the bulk of the contact (Fn above 10 % of the peak vn sqrt(kn m / 2)):
            // in the last few steps the small geometric opening (vt t)^2 / 4r is comparable to u_n.
            if (fn > 0.1 * vn * std::sqrt(0.5 * s.contact.particle.kn * m)) {
                out.min_fs_over_fn = std::min(out.min_fs_over_fn, fs / fn);
                out.max_fs_over_fn = std::max(out.max_fs_over_fn, fs / fn);
            }
            out.slip_min = std::min(out.slip_min, (p.vy[1] - p.vy[0]) - (p.w[0] + p.w[1]) * r);
        } else if (was_touching) {
            break;
        }
    }
    w0 = p.w[0];
    w1 = p.w[1];
    vy0 = p.vy[0];
    return out;
}

}  // namespace

TEST_CASE("oblique impact, sliding regime: |Fs| = mu Fn throughout, Jt = mu Jn", "[engine][impact]") {
    // Gross sliding needs the slip to survive the whole contact: 6 mu Jn / m = 6 mu vn < vt.
    // With mu = 0.2, vn = 0.1, vt = 0.3: slip goes 0.3 -> 0.3 - 0.12 = 0.18 m/s, never reverses.
    // Sliding also from the first step: ks du_s = ks vt dt > mu kn vn dt (1.2e8 dt > 1.2e7 dt).
    // Then Jt = mu Jn = mu m vn, and spin w = r Jt / I = 2 mu vn / r = 13.33 rad/s for both discs.
    // Speeds are kept low because the tangential travel moves j around i and opens the contact
    // by (vt t)^2 / 4r, a geometric effect not in the hand solution (here 0.15 % of the peak u_n;
    // at vt = 5 m/s it cut Jn by 10 %).
    const double vn = 0.1, vt = 0.3, mu = 0.2;
    impact_scene::settings s;  // kn 6e8, ks 4e8
    s.contact.particle.mu = mu;
    double w0 = 0, w1 = 0, vy0 = 0;
    const auto out = run_impact(s, vn, vt, w0, w1, vy0);
    const double m = engine_test::disc_mass(r), I = engine_test::disc_inertia(r);
    REQUIRE(out.steps_in_contact > 1500);
    CHECK(out.worst_slide_error < 1e-12);  // at every contact step
    CHECK(out.min_fs_over_fn > 0);         // dragged along +t, never reversed
    CHECK(out.slip_min > 0);
    CHECK(out.jt == Approx(mu * out.jn).epsilon(1e-12));
    CHECK(out.jn == Approx(m * vn).epsilon(3e-3));
    // Spin from the tangential impulse, I dw = r Jt (exact: w accumulates torque dt / I).
    CHECK(w0 == Approx(r * out.jt / I).epsilon(1e-10));
    CHECK(w1 == Approx(r * out.jt / I).epsilon(1e-10));
    CHECK(w0 == Approx(2 * mu * vn / r).epsilon(3e-3));
    // Disc 0 receives +Jt along t ~ +y (t turns by ~1e-3 rad during the contact, and Jn leaks in).
    CHECK(vy0 == Approx(out.jt / m).epsilon(1e-2));
}

TEST_CASE("oblique impact, sticking regime: |Fs| < mu Fn throughout, tangential velocity reverses",
          "[engine][impact]") {
    // With ks = kn / 3 the tangential oscillator (stiffness ks, effective mass m / 6) has the same
    // frequency as the normal one (kn, m / 2): sqrt(6 ks / m) = sqrt(2 kn / m). Starting from
    // u_n = u_s = 0 with rates vn, vt, the two springs stay proportional while sticking:
    //   Fs / Fn = ks vt / (kn vn) = (1/3)(0.05 / 0.1) = 1/6 < mu = 0.5  (sticks throughout),
    // and the contact lasts exactly the tangential half period, so the slip reverses (-vt at exit),
    // Jt = m (2 vt) / 6 = m vt / 3 and each disc spins at w = r Jt / I = 2 vt / (3 r) = 11.11 rad/s.
    const double vn = 0.1, vt = 0.05;
    impact_scene::settings s;
    s.contact.particle.ks = s.contact.particle.kn / 3;
    double w0 = 0, w1 = 0, vy0 = 0;
    const auto out = run_impact(s, vn, vt, w0, w1, vy0);
    const double m = engine_test::disc_mass(r), I = engine_test::disc_inertia(r);
    REQUIRE(out.steps_in_contact > 1500);
    CHECK(out.max_stick_ratio < 0.4);  // (1/6) / mu = 1/3 in the bulk, never at the cap, at every step
    CHECK(out.min_fs_over_fn == Approx(1.0 / 6).epsilon(2e-3));
    CHECK(out.max_fs_over_fn == Approx(1.0 / 6).epsilon(2e-3));
    CHECK(out.jt == Approx(m * vt / 3).epsilon(2e-3));
    CHECK(out.jn == Approx(m * vn).epsilon(1e-3));
    CHECK(w0 == Approx(r * out.jt / I).epsilon(1e-10));
    CHECK(w1 == Approx(r * out.jt / I).epsilon(1e-10));
    CHECK(w0 == Approx(2 * vt / (3 * r)).epsilon(2e-3));
    CHECK(vy0 == Approx(out.jt / m).epsilon(1e-2));
}
