// The equilibrium loading driver (protocol/loading.hpp): its move profile, a bonded chain pulled by
// increments, and the biaxial test under it (tolerance reached, step cap reported, resume).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "mhbs/core/core.hpp"
#include "mhbs/core/warning.hpp"
#include "mhbs/protocol/biaxial_protocol.hpp"
#include "mhbs/protocol/checkpoint.hpp"
#include "mhbs/protocol/loading.hpp"
#include "mhbs/scene/scene.hpp"

namespace p = mhbs::protocol;
namespace fs = std::filesystem;

TEST_CASE("a smooth move starts and ends at rest and covers its distance", "[protocol][equilibrium]") {
    // 2 sin^2(pi tau): zero at tau = 0 and 1, peak 2 at tau = 1/2, and
    // integral_0^1 2 sin^2(pi tau) dtau = integral_0^1 (1 - cos(2 pi tau)) dtau = 1.
    CHECK(p::smooth_move_speed(0.0) == 0.0);
    CHECK(p::smooth_move_speed(1.0) == 0.0);
    CHECK(p::smooth_move_speed(0.5) == Approx(2.0));
    CHECK(p::smooth_move_speed(0.25) == Approx(1.0));  // 2 sin^2(pi/4) = 2 * 1/2
    CHECK(p::smooth_move_speed(-0.1) == 0.0);
    // Driven step by step, the increment lands on its target to rounding, in a whole number of
    // steps: duration = distance / mean speed = 3e-6 / 1e-3 = 3e-3 s = 3,000 steps of 1e-6 s
    // (the last step lands, so 2,999 or 3,000 steps depending on rounding of the time).
    p::equilibrium_increment inc;
    const double dt = 1e-6;
    double x = 1e-6, t = 0;
    inc.start(x, 4e-6, t, 1e-3);
    int steps = 0;
    double fastest = 0;
    while (inc.moving) {
        const double v = inc.velocity(t, dt, x);
        fastest = std::max(fastest, v);
        x += v * dt;
        t += dt;
        ++steps;
    }
    CHECK(x == Approx(4e-6).epsilon(1e-12));
    CHECK(steps >= 2999);
    CHECK(steps <= 3001);
    CHECK(fastest == Approx(2e-3).epsilon(1e-3));  // twice the mean speed, at mid-move
    CHECK(inc.velocity(t, dt, x) == 0.0);          // held once the move is over
}

namespace {

// A straight chain of discs of radius 3 mm along x, each bonded to the next across a gap. Disc 0 is
// held, the last disc is moved by the equilibrium driver along x (a pull), the discs between are
// free under local damping. Round-number hydrate: E = 300 MPa, sigma_c = 6 MPa, sigma_t = 5 MPa,
// constant thickness: l_b = gap = 0.3 mm > l_min, so
//   B = beta_b r = 3 mm, kn_b = B E / l_b = 3e-3 * 3e8 / 3e-4 = 3e9 N/m (Eq. 6a),
//   R_tb = B sigma_t = 3e-3 * 5e6 = 1.5e4 N (Eq. 9a).
// In equilibrium every bond carries the same tension F = kn_b u / n for a pull u over n bonds, so
// the first bond fails (Eq. 8a, Fn_b < -R_tb) at the static pull u* = n R_tb / kn_b = n * 5e-6 m.
using law = mhbs::contact::mh_bonded_law;
using chain_sim = mhbs::simulation<mhbs::scene_config<double, law, mhbs::integrate::damped_leapfrog,
                                                      mhbs::neighbour::brute_force, mhbs::boundary::rigid_walls>>;
constexpr double radius = 3e-3, gap = 3e-4, kn_b = 3e9, R_tb = 1.5e4;

struct pull_result {
    double u_before = 0, u_after = 0;  // the pull at the start and at the end of the failing increment
    double force_before = 0;          // bond tension at the last equilibrium before the failure
    int capped = 0;
};

pull_result pull_chain(int bonds, double increment) {
    mhbs::contact::hydrate_bond::parameters b;
    b.E = 3.0e8;
    b.sigma_c = 6.0e6;
    b.sigma_t = 5.0e6;
    b.thickness = mhbs::contact::bond_thickness::constant;
    b.validate();
    chain_sim::settings s;
    s.contact.bond = b;
    s.time_step.mode = mhbs::time_step_mode::fixed;
    s.time_step.dt = 2e-7;
    mhbs::packing discs;
    const double pitch = 2 * radius + gap;
    for (int k = 0; k <= bonds; ++k) discs.add(k * pitch, 0.0, radius);
    chain_sim sim(s, {}, discs);
    REQUIRE(sim.form_bonds() == std::size_t(bonds));
    const std::size_t last = std::size_t(bonds);
    auto& pt = sim.particles();
    // Force balance of the free discs relative to the bond force: the chain's unbalanced ratio.
    auto error = [&] {
        p::equilibrium_error e;
        double worst = 0, carried = 0;
        for (std::size_t k = 1; k < last; ++k) worst = std::max(worst, std::hypot(double(pt.fx[k]), double(pt.fy[k])));
        for (std::size_t c = 0; c < sim.contacts().size(); ++c) carried = std::max(carried, std::abs(double(sim.contacts().fn[c])));
        e.unbalanced = carried > 0 ? worst / carried : 0.0;
        e.sides = 0;
        return e;
    };
    p::equilibrium_settings es;
    es.tolerance = 1e-6;
    es.max_relax_steps = 100000;
    es.check_every = 1;
    p::equilibrium_increment inc;
    pull_result r;
    double u = 0, tension = 0;
    const std::int64_t intact = std::int64_t(bonds);
    for (int k = 1; k < 10000 && sim.intact_bonds() == std::size_t(intact); ++k) {
        r.u_before = u;
        r.force_before = tension;
        // 2 mm/s mean: the finest move (0.48 um in 1,210 steps of 0.2 us, T = 242 us) has the speed
        // (d / T)(1 - cos 2 pi t / T), so its acceleration peaks at 2 pi d / T^2 = 52 m/s^2: 3.8 N of
        // inertia on a 0.0735 kg disc against R_tb = 15 kN. A move far faster than the chain's period would
        // break a bond early whatever the hold after it.
        inc.start(u, k * increment, sim.time(), 2e-3);
        while (!inc.done) {
            const double v = inc.moving ? inc.velocity(sim.time(), sim.dt(), u) : 0.0;
            // The pulled disc is driven: position and velocity set before each step.
            pt.x[last] = last * pitch + u;
            pt.y[last] = 0;
            pt.vx[last] = v;
            pt.vy[last] = 0;
            pt.w[last] = 0;
            pt.x[0] = pt.y[0] = pt.vx[0] = pt.vy[0] = pt.w[0] = 0;
            sim.step();
            u += v * sim.dt();
            if (sim.intact_bonds() != std::size_t(intact)) break;
            if (inc.moving) continue;
            p::equilibrium_error e;
            bool capped = false;
            if (inc.hold_step(es, error, e, capped)) r.capped += capped;
        }
        tension = -double(sim.contacts().fn[0]);
        r.u_after = k * increment;
    }
    return r;
}

}  // namespace

TEST_CASE("a bonded chain pulled by increments breaks at the static load of Eq. 8a, whatever the increment",
          "[protocol][equilibrium][bond]") {
    for (int bonds : {1, 4}) {
        const double u_static = bonds * R_tb / kn_b;  // 5e-6 m per bond
        // Increments that do not divide u* evenly, from coarse (a failure within 1/3 of u*) to fine.
        for (double fraction : {1.0 / 3.3, 1.0 / 11.7, 1.0 / 41.3}) {
            const double increment = fraction * u_static;
            INFO(bonds << " bonds, increment " << increment << " m, static pull " << u_static << " m");
            const auto r = pull_chain(bonds, increment);
            CHECK(r.capped == 0);
            // The failing increment is the one whose range holds u*: no bond failed before it,
            // though every earlier increment ended in equilibrium.
            CHECK(r.u_before < u_static);
            CHECK(r.u_after >= u_static * (1 - 1e-9));
            // At the last equilibrium before it, each bond carried kn_b u / n, below R_tb (to the
            // tolerance 1e-6 of the force balance and the chain's rotation-free geometry).
            CHECK(r.force_before == Approx(kn_b * r.u_before / bonds).epsilon(1e-5));
            CHECK(r.force_before < R_tb);
        }
    }
}

namespace {

fs::path work_dir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("mhbs_equilibrium_test_" + std::to_string(::getpid())) / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

p::biaxial_settings small_test(bool bonds, double max_strain) {
    p::biaxial_settings s;
    s.specimen = mhbs::specimen::generation_settings::for_particles(150);
    s.specimen.seed = 3;
    s.bonds = bonds;
    s.strain_rate = 0.5;  // sets the consolidation rate (1 1/s) only
    s.loading = p::loading_choice::equilibrium;
    s.equilibrium.platen_rate = 0.5;
    s.max_strain = max_strain;
    s.sample_strain = 1e-4;
    s.equilibrium.increment = 1e-4;
    s.threads = 1;
    return s;
}

}  // namespace

TEST_CASE("under the equilibrium driver every row is taken on a specimen within tolerance", "[protocol][equilibrium]") {
    auto s = small_test(false, 0.002);
    const auto r = p::biaxial_test(s).run();
    REQUIRE(r.increments.size() == 20);  // 0.002 / 1e-4
    CHECK(r.capped_increments() == 0);
    for (const auto& inc : r.increments) {
        CHECK(inc.error.unbalanced < s.equilibrium.tolerance);
        CHECK(inc.error.sides < s.equilibrium.side_tolerance);
        CHECK(inc.move_steps > 0);
    }
    // One row per increment, on the increment's strain, with the equilibrium it ended in.
    REQUIRE(r.history.size() == 21);
    for (std::size_t k = 1; k < r.history.size(); ++k) {
        CHECK(r.history[k].eps_a == Approx(1e-4 * double(k)).epsilon(1e-9));
        CHECK(r.history[k].unbalanced_ratio < s.equilibrium.tolerance);
        CHECK(std::abs(r.history[k].sigma_3 - s.confining) < 0.02 * s.confining);  // the membranes hold sigma_3
    }
    CHECK(r.relax_steps() > 0);
    CHECK_FALSE(r.peak_in_ramp);  // no ramp under this driver
}

TEST_CASE("halving the tolerance moves the secant modulus of an elastic bonded packing within its bound",
          "[protocol][equilibrium]") {
    // Bound: the held specimen's discs carry a total unbalanced force N r Fc (r: the ratio, Fc: the
    // mean contact force). Were all of it vertical on the platen, q would be off by N r Fc / W. In a
    // packing of coordination Z (>= 3 for frictional discs in 2D, the isostatic count) the mean
    // stress is p = Z N Fc d / (4 A) (sigma = (1/A) sum_c l F over Z N / 2 contacts of branch
    // length d), so N Fc = 4 A p / (Z d) and dq <= 4 r p H / (Z d). The two runs differ by at most
    // dq(r) + dq(r/2) = 1.5 dq(r); relative to q that bounds the secant modulus q / eps too.
    auto s = small_test(true, 3e-4);  // before the first bond breaks (checked below)
    const auto coarse = p::biaxial_test(s).run();
    s.equilibrium.tolerance *= 0.5;
    s.equilibrium.side_tolerance *= 0.5;
    const auto fine = p::biaxial_test(s).run();
    REQUIRE(coarse.bonds_initial > 0);
    const auto& a = coarse.history.back();
    const auto& b = fine.history.back();
    REQUIRE(a.eps_a == Approx(b.eps_a).epsilon(1e-9));
    CHECK(a.broken[0] + a.broken[1] + a.broken[2] + a.broken[3] == 0);
    CHECK(b.broken[0] + b.broken[1] + b.broken[2] + b.broken[3] == 0);
    const double height = s.specimen.height * (1 - a.eps_a), d50 = 2 * 0.5 * (3.0e-3 + 4.45e-3);
    const double mean_stress = 0.5 * (a.sigma_1 + a.sigma_3);
    const double bound = 1.5 * 4 * 1e-4 * mean_stress * height / (3 * d50) / a.q;
    const double change = std::abs(a.q - b.q) / b.q;
    INFO("secant modulus " << a.q / a.eps_a << " against " << b.q / b.eps_a << " Pa, change " << change
                           << ", bound " << bound);
    CHECK(change < bound);
    CHECK(bound < 0.05);  // the bound itself says something at this size
}

TEST_CASE("a relaxation that hits its step cap is counted, listed and warned about", "[protocol][equilibrium]") {
    auto s = small_test(false, 5e-4);
    s.equilibrium.tolerance = 1e-9;  // out of reach within 30 steps
    s.equilibrium.max_relax_steps = 30;
    std::string warned;
    mhbs::reset_warnings();
    mhbs::scoped_warning_sink sink([&](std::string_view m) { warned = std::string(m); });
    const auto r = p::biaxial_test(s).run();
    REQUIRE(r.increments.size() == 5);
    CHECK(r.capped_increments() == 5);
    for (const auto& inc : r.increments) {
        CHECK(inc.capped == 1);
        CHECK(inc.relax_steps == 30);
        CHECK(inc.error.unbalanced >= 1e-9);
    }
    CHECK_THAT(warned, Catch::Contains("5 of 5 increments did not reach equilibrium within 30 steps"));
    // Bad knobs are refused before any work, naming the knob and its range.
    auto bad = s;
    bad.equilibrium.increment = 2e-4;  // above sample_strain
    CHECK_THROWS_WITH(p::biaxial_test(bad), Catch::Contains("equilibrium.increment") && Catch::Contains("sample_strain"));
    bad = s;
    bad.equilibrium.tolerance = 0;
    CHECK_THROWS_WITH(p::biaxial_test(bad), Catch::Contains("equilibrium.tolerance") && Catch::Contains("(0, 0.1)"));
}

TEST_CASE("a run under the equilibrium driver resumes from its checkpoint bit for bit", "[protocol][equilibrium][checkpoint]") {
    const auto dir = work_dir("resume");
    auto s = small_test(true, 0.001);
    p::checkpoint_settings ck;
    ck.directory = (dir / "checkpoints").string();
    ck.every_strain = 4e-4;
    ck.every_steps = 5000;
    const auto full = p::biaxial_test(s).run({}, ck);
    std::vector<std::string> report;
    // The newest kept checkpoint is at 8e-4, taken between two increments.
    const auto f = p::newest_valid_checkpoint(ck.directory, p::biaxial_test::scene_name(), report);
    const auto resumed = p::biaxial_test(s).resume(f, {}, ck);
    REQUIRE(resumed.history.size() == full.history.size());
    for (std::size_t k = 0; k < full.history.size(); ++k) {
        CHECK(resumed.history[k].step == full.history[k].step);
        CHECK(resumed.history[k].q == full.history[k].q);
        CHECK(resumed.history[k].bonds_intact == full.history[k].bonds_intact);
    }
    REQUIRE(resumed.increments.size() == full.increments.size());
    CHECK(resumed.increments.back().relax_steps == full.increments.back().relax_steps);
    CHECK(resumed.relax_steps() == full.relax_steps());
    CHECK(resumed.steps == full.steps);
}

TEST_CASE("adaptive increments double after quiet ones and fall back after a cascade", "[protocol][equilibrium]") {
    p::equilibrium_settings e;
    e.increment = 1e-4;
    CHECK(p::next_increment_size(e, 1e-4, 0, 10000) == 1e-4);  // no max_increment: fixed
    e.max_increment = 4e-4;
    // 10,000 bonds formed, quiet_share 1e-4: quiet means fewer than max(1, 1) = 1 bond broke.
    CHECK(p::next_increment_size(e, 1e-4, 0, 10000) == 2e-4);
    CHECK(p::next_increment_size(e, 2e-4, 0, 10000) == 4e-4);
    CHECK(p::next_increment_size(e, 4e-4, 0, 10000) == 4e-4);  // capped at max_increment
    CHECK(p::next_increment_size(e, 4e-4, 1, 10000) == 1e-4);  // one broke: back to the smallest
    // 54,000 bonds: quiet below 5.4 bonds, so five breaks are still quiet, six are not.
    CHECK(p::next_increment_size(e, 1e-4, 5, 54000) == 2e-4);
    CHECK(p::next_increment_size(e, 2e-4, 6, 54000) == 1e-4);

    // In a test: an unbonded specimen (no bond can break: every increment is quiet) takes
    // increments of 1e-4, 2e-4, then 4e-4, each ending on the next multiple of its size, so on the
    // grid of the smallest: 1, 2, 4, 8, 12, ..., 40 (1e-4); a row at each end.
    auto s = small_test(false, 0.004);
    s.equilibrium.max_increment = 4e-4;  // at most a tenth of max_strain
    const auto r = p::biaxial_test(s).run();
    REQUIRE(r.increments.size() == 12);
    CHECK(r.increments[0].eps_end == Approx(1e-4).epsilon(1e-9));
    CHECK(r.increments[1].eps_end == Approx(2e-4).epsilon(1e-9));  // the next multiple of 2e-4
    CHECK(r.increments[2].eps_end == Approx(4e-4).epsilon(1e-9));
    CHECK(r.increments[3].eps_end == Approx(8e-4).epsilon(1e-9));
    CHECK(r.increments[4].eps_end == Approx(1.2e-3).epsilon(1e-9));
    CHECK(r.increments.back().eps_end == Approx(4e-3).epsilon(1e-9));
    CHECK(r.history.size() == r.increments.size() + 1);
    auto bad = s;
    bad.equilibrium.max_increment = 5e-5;  // below the increment
    CHECK_THROWS_WITH(p::biaxial_test(bad), Catch::Contains("equilibrium.max_increment"));
}

TEST_CASE("an affine move reaches the same equilibrium as a platen move, after shorter holds", "[protocol][equilibrium]") {
    // Elastic stretch of a bonded specimen (no bond breaks before 3e-4 here): the held states
    // differ only within the tolerance's bound of the secant test above (0.47 % at this size), and
    // the affine field spares the hold the stress wave that a platen-only move sends from the top.
    auto s = small_test(true, 3e-4);
    const auto platen = p::biaxial_test(s).run();
    s.equilibrium.move = p::move_choice::affine;
    const auto affine = p::biaxial_test(s).run();
    REQUIRE(platen.increments.size() == 3);
    REQUIRE(affine.increments.size() == 3);
    const auto& a = platen.history.back();
    const auto& b = affine.history.back();
    CHECK(a.broken[0] + a.broken[1] + a.broken[2] + a.broken[3] == 0);
    CHECK(b.broken[0] + b.broken[1] + b.broken[2] + b.broken[3] == 0);
    INFO("q " << a.q << " (platen) against " << b.q << " (affine); holds " << platen.relax_steps() << " against "
              << affine.relax_steps());
    CHECK(std::abs(a.q - b.q) / a.q < 0.0047);
    CHECK(affine.relax_steps() < platen.relax_steps());
}

TEST_CASE("a hold records when its unbalanced ratio first fell below 1e-2, 1e-3 and the tolerance",
          "[protocol][equilibrium]") {
    // Checks every 10 steps (check_every), tolerance 1e-4. Measured ratios at steps 10, 20, 30, 40:
    // 5e-2, 8e-3, 5e-4, 9e-5 -> below 1e-2 first at step 20, below 1e-3 at 30, below 1e-4 at 40,
    // where the hold ends (sides within their bound throughout).
    p::equilibrium_settings s;
    s.tolerance = 1e-4;
    s.check_every = 10;
    p::equilibrium_increment inc;
    inc.start(0.0, 1e-6, 0.0, 1e-3);
    const double ratios[] = {5e-2, 8e-3, 5e-4, 9e-5};
    int check = 0;
    auto measure = [&] {
        p::equilibrium_error e;
        e.unbalanced = ratios[check++];
        e.sides = 0;
        return e;
    };
    p::equilibrium_error e;
    bool capped = false;
    int steps = 0;
    while (!inc.hold_step(s, measure, e, capped)) ++steps;
    CHECK(steps + 1 == 40);
    CHECK(inc.first_below[0] == 20);
    CHECK(inc.first_below[1] == 30);
    CHECK(inc.first_below[2] == 40);
    CHECK_FALSE(capped);
    // A new increment starts its record afresh.
    inc.start(1e-6, 2e-6, 1.0, 1e-3);
    CHECK(inc.first_below[0] == 0);
}
