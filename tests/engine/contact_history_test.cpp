// Contact history across neighbour rebuilds (core/contact_store.hpp): rows are keyed by the pair,
// and a rebuild merges the old rows into the new list, so a sticking shear force and a rolling
// moment survive a rebuild unchanged, even when new rows shift the pair's row index. History is
// dropped when the pair loses contact (spec section 2).
//
// Discs 2 and 3 (r = 3 mm) are held at a fixed overlap u_n = 1e-5 m (Fn = 6000 N) by restoring
// their positions after each step; disc 3 is driven tangentially at v = 0.01 m/s and disc 2 spun
// at w so that, over 100 steps of dt = 1e-7 s,
//   Fs = ks v dt * 100 - ks w r dt * 100   (du_s = (v - w r) dt),  far below mu Fn = 3000 N,
//   M  = -km w dt * 100.
#include <catch2/catch.hpp>

#include <cstddef>
#include <optional>

#include "mhbs/core/core.hpp"
#include "mhbs/scene/scene.hpp"

namespace {

using history_scene = mhbs::simulation<mhbs::scene_config<double, mhbs::contact::rolling_law,
                                                          mhbs::integrate::undamped_leapfrog,
                                                          mhbs::neighbour::linked_cells_with_skin, mhbs::boundary::rigid_walls>>;

constexpr double r = 3e-3, un = 1e-5;

std::optional<std::size_t> row_of(const history_scene& sim, std::uint32_t i, std::uint32_t j) {
    const auto& c = sim.contacts();
    for (std::size_t k = 0; k < c.size(); ++k)
        if (c.i[k] == i && c.j[k] == j) return k;
    return std::nullopt;
}

}  // namespace

TEST_CASE("sticking shear force and rolling moment survive a neighbour rebuild", "[engine][history]") {
    mhbs::packing p;
    p.add(0.0, 0.0, r);      // 0 and 1: far apart at first
    p.add(0.1, 0.0, r);
    p.add(0.05, 0.05, r);    // 2 and 3: the held pair
    p.add(0.05 + 2 * r - un, 0.05, r);
    history_scene::settings s;
    s.time_step.mode = mhbs::time_step_mode::fixed;
    s.time_step.dt = 1e-7;
    history_scene sim(s, {}, p);
    auto& q = sim.particles();
    const double v = 0.01, w = 1.0, dt = 1e-7, ks = 4e8, kn = 6e8, beta = 0.5;
    const double km = kn * (beta * r) * (beta * r) / 12;

    auto hold = [&](double v3, double w2) {
        q.x[2] = 0.05;
        q.y[2] = 0.05;
        q.x[3] = 0.05 + 2 * r - un;
        q.y[3] = 0.05;
        for (int k : {2, 3}) q.vx[k] = q.vy[k] = q.w[k] = 0;
        q.vy[3] = v3;  // tangent t = (0, 1) for the pair (2, 3)
        q.w[2] = w2;
    };
    for (int k = 0; k < 100; ++k) {
        hold(v, w);
        sim.step();
    }
    auto row = row_of(sim, 2, 3);
    REQUIRE(row);
    const double fs = sim.contacts().fs[*row], m = sim.contacts().m[*row];
    CHECK(fs == Approx(100 * ks * (v - w * r) * dt).epsilon(1e-9));
    CHECK(m == Approx(-100 * km * w * dt).epsilon(1e-9));
    CHECK(std::abs(fs) < 0.5 * kn * un);  // sticking

    // Hold still: nothing changes.
    hold(0, 0);
    sim.step();
    CHECK(sim.contacts().fs[*row] == fs);
    CHECK(sim.contacts().m[*row] == m);
    REQUIRE(*row == 0);

    // Bring disc 1 next to disc 0 (a new pair (0, 1) sorts before (2, 3)) and force a rebuild.
    q.x[1] = 2 * r - un;
    q.vx[0] = q.vx[1] = 0;
    sim.invalidate_contacts();
    const auto rebuilds = sim.rebuild_count();
    hold(0, 0);
    sim.step();
    CHECK(sim.rebuild_count() == rebuilds + 1);
    const auto moved = row_of(sim, 2, 3);
    REQUIRE(moved);
    CHECK(*moved == 1);  // the pair's row moved ...
    CHECK(sim.contacts().fs[*moved] == fs);  // ... and its history with it, bit for bit
    CHECK(sim.contacts().m[*moved] == m);
    CHECK(sim.contacts().fs[0] == 0.0);  // the new pair starts without history

    // Separate the pair (within the skin, so the row stays) and bring it back: history dropped.
    q.x[3] = 0.05 + 2 * r + 1e-4;
    for (int k : {2, 3}) q.vx[k] = q.vy[k] = q.w[k] = 0;
    sim.step();
    const auto apart = row_of(sim, 2, 3);
    REQUIRE(apart);
    CHECK(sim.contacts().fn[*apart] == 0.0);
    CHECK(sim.contacts().fs[*apart] == 0.0);
    CHECK(sim.contacts().m[*apart] == 0.0);
    hold(0, 0);
    sim.step();
    const auto back = row_of(sim, 2, 3);
    REQUIRE(back);
    CHECK(sim.contacts().fn[*back] == Approx(kn * un).epsilon(1e-6));
    CHECK(sim.contacts().fs[*back] == 0.0);
    CHECK(sim.contacts().m[*back] == 0.0);
}
