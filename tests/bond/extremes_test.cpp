// Extreme states of the MH bond (spec sections 3, 4, 5, 6): no hydrate (L <= 0), nearly no hydrate
// (L -> 0+), the stiffest bond (l_b = l_min) against the time-step guard, and huge overlaps.
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "bond/bond_rig.hpp"

using namespace bond_test;

namespace {

template <class S>
bool all_finite(const pair_rig<S>& rig) {
    if (!std::isfinite(rig.fn()) || !std::isfinite(rig.fs()) || !std::isfinite(rig.m())) return false;
    for (std::size_t c = 0; c < hb::history_size; ++c)
        if (!std::isfinite(rig.column(c))) return false;
    const auto& p = rig.sim().particles();
    for (std::size_t k = 0; k < 2; ++k)
        if (!std::isfinite(double(p.fx[k]) + double(p.fy[k]) + double(p.torque[k]))) return false;
    return true;
}

/// The state just inside the stable side at 10 MPa: 1e-6 K below the fitted equilibrium.
mhbs::mh_properties nearly_dissociated() {
    return mhbs::hydrate_properties<mhbs::signed_phase>(mhbs::equilibrium_temperature(10e6) - 1e-6, 10e6);
}

/// Runs the bond kernel on one row: formed at u_n = 0, history (fs0, m0) and state st, then one
/// evaluation at overlap un with increments dus, dtheta. Returns false on any non-finite output.
template <class S>
bool kernel_finite(const hb::parameters& p, double un, double fs0, double m0, double dus, double dtheta,
                   bond_state st) {
    S col[hb::history_size][1] = {};
    S* h[hb::history_size];
    for (std::size_t c = 0; c < hb::history_size; ++c) h[c] = col[c];
    const S r = S(radius);
    mhbs::contact::contact_kinematics<S> k{S(1), S(0), S(0), r, S(0), S(0)};
    if (!hb::form(p, k, h, 0)) return false;
    h[hb::fs][0] = S(fs0);
    h[hb::m][0] = S(m0);
    h[hb::state][0] = S(double(st));
    k.un = S(un);
    k.dus = S(dus);
    k.dtheta = S(dtheta);
    const auto f = hb::apply(p, k, h, 0);
    bool ok = std::isfinite(double(f.fn)) && std::isfinite(double(f.fs)) && std::isfinite(double(f.m));
    for (std::size_t c = 0; c < hb::history_size; ++c) ok = ok && std::isfinite(double(h[c][0]));
    return ok;
}

}  // namespace

TEST_CASE("no hydrate (L <= 0) forms no bond", "[bond][extremes]") {
    // 283 K / 10 MPa, signed policy: L = -0.004766 < 0, so E = sigma_c = sigma_t = 0 (Eq. 11).
    const auto props = mhbs::hydrate_properties<mhbs::signed_phase>(283, 10e6);
    REQUIRE(props.L < 0);
    REQUIRE(props.E == 0.0);
    const auto p = hb::parameters::from(props);
    SECTION("touching pair") {
        pair_rig rig(p, 0.0);
        CHECK(rig.formed() == 0);
        CHECK(rig.sim().bonds().formed == 0);
        CHECK(rig.sim().intact_bonds() == 0);
        rig.step_normal(rig.d0() + 1e-6);
        CHECK(rig.fn() == 0.0);  // no tension without a bond
        rig.step_normal(rig.d0() - 1e-6);
        CHECK(rig.fn() == Approx(kn_p * 1e-6).epsilon(1e-8));  // particle part only: 600 N
        CHECK(rig.state() == bond_state::none);
    }
    SECTION("gap pair") {
        pair_rig rig(p, 2e-4);
        CHECK(rig.formed() == 0);
    }
}

TEST_CASE("nearly no hydrate (L -> 0+) gives finite forces everywhere", "[bond][extremes]") {
    // 1e-6 K below T_eq(10 MPa) = 281.84 K: L = 4.1e-9; E = p_a (8620 * 0.9 - 4890) = 290.6 MPa and
    // sigma_c = p_a (186 * 0.9 - 133) = 3.4856 MPa stay finite (Eq. 11 offsets), while the implicit
    // sigma_t = sigma_w - P_eq(T) is only about 1.76 Pa: R_tb = 5.3e-6 N, so x -> 0 at Fn_b = -R_tb and
    // x = 5e-10 at Fn_b = 0, the far end of the envelope.
    const auto props = nearly_dissociated();
    REQUIRE(props.L > 0);
    REQUIRE(props.L < 1e-8);
    CHECK(props.E == Approx(290.6e6).epsilon(1e-3));
    CHECK(props.sigma_c == Approx(3.4856e6).epsilon(1e-3));
    REQUIRE(props.sigma_t > 0);
    CHECK(props.sigma_t < 10.0);
    // The first policies (stiff debris, l_b = l_min), which the numbers in the comments below use.
    const auto p = hb::parameters::from(props, 6e-4, 1.0, -1.0, 0.5, mhbs::contact::post_failure::stiff_debris,
                                        mhbs::contact::bond_thickness::constant);
    const auto N = numbers(p, 0.0);

    SECTION("the envelope and the kernel over the whole Fn_b range, float and double") {
        std::vector<double> fns = {-10 * N.R_cb, -N.R_cb, -2 * N.R_tb, -N.R_tb * (1 + 1e-6), -N.R_tb,
                                   -N.R_tb * (1 - 1e-6), -0.5 * N.R_tb, 0.0, 1e-9, 0.5 * N.R_cb,
                                   N.R_cb, N.R_cb * (1 + 1e-6), 10 * N.R_cb};
        for (int k = -12; k <= 12; ++k) fns.push_back(std::ldexp(N.R_cb, k) * (k % 2 ? 1 : -1));
        for (double fn : fns) {
            CAPTURE(fn);
            for (double fs0 : {0.0, 1e-3, 1e3}) {
                for (double m0 : {0.0, 1e-4}) {
                    for (auto st : {bond_state::intact, bond_state::debris}) {
                        const double un = fn / N.kn;
                        REQUIRE(kernel_finite<double>(p, un, fs0, m0, 1e-9, 1e-7, st));
                        REQUIRE(kernel_finite<float>(p, un, fs0, m0, 1e-9, 1e-7, st));
                    }
                }
            }
            // Eq. 9c, 9d themselves: finite and non-negative in both precisions.
            const double rs = mhbs::bond_shear_resistance<double>(fn, N.R_tb, N.R_cb, p.mu_b, N.env.g_s, N.env.f_s);
            const double rr = mhbs::bond_rolling_resistance<double>(fn, N.R_tb, N.R_cb, N.B, N.env.g_r, N.env.f_r);
            const float rsf = mhbs::bond_shear_resistance<float>(float(fn), float(N.R_tb), float(N.R_cb),
                                                             float(p.mu_b), float(N.env.g_s), float(N.env.f_s));
            REQUIRE(std::isfinite(rs));
            REQUIRE(std::isfinite(rr));
            REQUIRE(std::isfinite(rsf));
            REQUIRE(rs >= 0);
            REQUIRE(rr >= 0);
        }
    }

    SECTION("tension: fails at the first pull, 71 N >> R_tb") {
        pair_rig rig(p, 0.0);
        REQUIRE(rig.formed() == 1);
        rig.step_normal(rig.d0() + 4.9e-9);
        REQUIRE(rig.sim().bonds().events.size() == 1);
        CHECK(rig.sim().bonds().events[0].mode == bond_failure::tension);
        CHECK(all_finite(rig));
        CHECK(rig.fn() == 0.0);
    }
    SECTION("compression: fails at R_cb = B sigma_c = 10457 N, then debris") {
        pair_rig rig(p, 0.0);
        const double du = 4.9e-9;
        int k = 0;
        while (rig.sim().bonds().events.empty() && k < 1000) {
            ++k;
            const double un = rig.step_normal(rig.d0() - k * du, -du / fixed_dt);
            REQUIRE(all_finite(rig));
            if (rig.sim().bonds().events.empty()) REQUIRE(rig.fn() - kn_p * un <= N.R_cb);
        }
        REQUIRE(rig.sim().bonds().events.size() == 1);
        CHECK(rig.sim().bonds().events[0].mode == bond_failure::compression);
        CHECK(N.kn * k * du > N.R_cb);
        CHECK(N.kn * (k - 1) * du <= N.R_cb);
        CHECK(rig.state() == bond_state::debris);
    }
    SECTION("shear and rotation: fail at once, finite") {
        pair_rig rig(p, 0.0);
        // Pre-compression 1e-7 m (Fn_b = 1453 N, x = 0.139): R_sb = 1.2 kN, finite and non-zero.
        for (int k = 1; k <= 10; ++k) rig.step_normal(rig.d0() - 1e-8 * k);
        REQUIRE(rig.state() == bond_state::intact);
        const double d = rig.d0() - 1e-7;
        double phi = 0;
        for (int k = 1; k <= 400 && rig.sim().bonds().events.empty(); ++k) {
            phi += 1e-8 / d;
            rig.step_orbit(d, phi, 1e-8, 100.0, -100.0);
            REQUIRE(all_finite(rig));
        }
        REQUIRE(rig.sim().bonds().events.size() == 1);
        CHECK(rig.sim().bonds().events[0].mode == bond_failure::shear_compression);
        for (int k = 0; k < 10; ++k) {
            phi += 1e-8 / d;
            rig.step_orbit(d, phi, 1e-8, 100.0, -100.0);
            REQUIRE(all_finite(rig));
        }
    }
}

TEST_CASE("the stiffest bond (l_b = l_min) shortens the automatic time step", "[bond][extremes][time_step]") {
    // Two touching discs r = 3 mm: m = 2600 pi r^2 = 0.073513 kg, I = m r^2 / 2 = 3.3081e-7 kg m^2.
    // Particle part: kn_p = 6e8, ks_p = 4e8, km_p = kn_p (0.5 r)^2 / 12 = 112.5 N m.
    // Unbonded: dt_crit = min(sqrt(m / 6e8), sqrt(I / (ks_p r^2 + km_p))) = min(1.107e-5, 9.440e-6).
    // Bond at l_min: kn_b = 1.5e10, ks_b = 1e10, km_b = 11250 (Eq. 6), added to the sums (section 6):
    // dt_crit = min(sqrt(m / (kn_p + kn_b)), sqrt(I / ((ks_p + ks_b) r^2 + km_p + km_b)))
    //         = min(2.171e-6, 1.775e-6) = 1.775e-6 s.
    const double r = radius, m = 2600 * 3.14159265358979323846 * r * r, I = 0.5 * m * r * r;
    const double ks_p = 4e8, km_p = kn_p * (0.5 * r) * (0.5 * r) / 12;
    const auto N = numbers(round_bond(), 0.0);
    const double before = std::min(std::sqrt(m / kn_p), std::sqrt(I / (ks_p * r * r + km_p)));
    const double after = std::min(std::sqrt(m / (kn_p + N.kn)),
                                  std::sqrt(I / ((ks_p + N.ks) * r * r + km_p + N.km)));
    CHECK(before == Approx(9.440e-6).epsilon(1e-3));
    CHECK(after == Approx(1.775e-6).epsilon(1e-3));

    mhbs::packing d;
    d.add(-r, 0.0, r);
    d.add(r, 0.0, r);
    bonded_sim<double>::settings s;
    s.contact.bond = round_bond();

    SECTION("automatic dt = 0.8 dt_crit, recomputed by form_bonds") {
        bonded_sim<double> sim(s, {}, d);
        CHECK(sim.critical().dt == Approx(before).epsilon(1e-9));
        CHECK(sim.dt() == Approx(0.8 * before).epsilon(1e-9));
        REQUIRE(sim.form_bonds() == 1);
        CHECK(sim.critical().dt == Approx(after).epsilon(1e-9));
        CHECK(sim.critical().rotational);
        CHECK(sim.dt() == Approx(0.8 * after).epsilon(1e-9));
        CHECK(sim.dt() < 0.2 * before);
        sim.run(10);  // stays at the bonded step
        CHECK(sim.dt() == Approx(0.8 * after).epsilon(1e-9));
    }
    SECTION("a bond across a gap alone also counts: l_b = 0.3 mm") {
        // kn_b = 3e9, ks_b = 2e9, km_b = 2250; no particle part (u_n < 0), but each disc's floor
        // stiffness is one particle contact: dt_crit = min(sqrt(m / 3e9), sqrt(I / (2e9 r^2 + 2250)))
        // = min(4.950e-6, 4.042e-6).
        mhbs::packing g;
        g.add(-r - 1.5e-4, 0.0, r);
        g.add(r + 1.5e-4, 0.0, r);
        bonded_sim<double> sim(s, {}, g);
        CHECK(sim.critical().dt == Approx(before).epsilon(1e-9));
        REQUIRE(sim.form_bonds() == 1);
        const double gap_bound = std::min(std::sqrt(m / 3e9), std::sqrt(I / (2e9 * r * r + 2250)));
        CHECK(gap_bound == Approx(4.042e-6).epsilon(1e-3));
        CHECK(sim.critical().dt == Approx(gap_bound).epsilon(1e-9));
    }
    SECTION("a fixed dt that was fine unbonded is refused once bonded") {
        s.time_step.mode = mhbs::time_step_mode::fixed;
        s.time_step.dt = 5e-6;  // < 9.44e-6: accepted by the constructor
        bonded_sim<double> sim(s, {}, d);
        const auto refusal = [&sim](auto&& action) {
            std::string message;
            try {
                action();
            } catch (const mhbs::simulation_error& e) {
                message = e.what();
            }
            return message;
        };
        SECTION("bonded after some steps: form_bonds itself refuses") {
            sim.run(5);
            CHECK_THAT(refusal([&] { sim.form_bonds(); }), Catch::Matchers::Contains("above the stability bound"));
        }
        SECTION("bonded before the first step: form_bonds refuses at once") {
            CHECK_THAT(refusal([&] { sim.form_bonds(); }), Catch::Matchers::Contains("above the stability bound"));
            CHECK(sim.critical().dt == Approx(after).epsilon(1e-9));
            CHECK(sim.critical().dt < sim.dt());
        }
    }
}

TEMPLATE_TEST_CASE("a huge overlap of a bonded pair stays finite", "[bond][extremes]", float, double) {
    using mhbs::contact::post_failure;
    for (auto after : {post_failure::eq5a, post_failure::residual_caps, post_failure::stiff_debris}) {
        CAPTURE(mhbs::contact::to_string(after));
        const auto p = hb::parameters::from(mhbs::hydrate_properties<mhbs::signed_phase>(274, 10e6), 6e-4, 1.0, -1.0,
                                            0.5, after);
        pair_rig<TestType> rig(p, 0.0);
        REQUIRE(rig.formed() == 1);
        // Centre distance 0.2 r (overlap 1.8 r) and then coincident centres: Fn_b = kn_b u_n up to
        // 3.6e9 * 6e-3 = 2.2e7 N (bridge thickness), far beyond R_cb: compression failure.
        for (double d : {0.2 * radius, 0.0, 1e-9, 0.0, 0.5 * radius}) {
            CAPTURE(d);
            rig.step_polar(d, 0.3, 0.0, 0.0);
            REQUIRE(all_finite(rig));
            REQUIRE(rig.fn() > 0);
        }
        REQUIRE(rig.sim().bonds().events.size() == 1);
        CHECK(rig.sim().bonds().events[0].mode == bond_failure::compression);
        // The discs still overlap, so what is left depends on the post-failure policy.
        const bond_state left = after == post_failure::stiff_debris    ? bond_state::debris
                                : after == post_failure::residual_caps ? bond_state::roughened
                                                                       : bond_state::none;
        CHECK(rig.state() == left);
    }
}
