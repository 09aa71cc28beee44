// Periodic box (boundary/periodic_box.hpp): a disc leaving one side re-enters on the other, and a
// pair across the boundary interacts through the minimum image exactly as the same pair inside.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

#include "mhbs/core/core.hpp"
#include "mhbs/scene/scene.hpp"

namespace {

using periodic_scene = mhbs::simulation<mhbs::scene_config<double, mhbs::contact::rolling_law,
                                                           mhbs::integrate::undamped_leapfrog,
                                                           mhbs::neighbour::linked_cells_with_skin, mhbs::boundary::periodic_box>>;

constexpr double L = 0.1, r = 3e-3;

}  // namespace

TEST_CASE("a disc crossing the periodic boundary re-enters on the other side", "[engine][periodic]") {
    // Free flight: x(t) = x0 + vx t, wrapped into [0, L). Start 1 mm before x = L moving at +1 m/s
    // and 1 mm above y = 0 moving at -0.5 m/s; after 4 mm of travel in x it is 3 mm past x = 0,
    // and 1 mm below y = 0 becomes y = L - 1 mm.
    mhbs::packing p;
    p.add(L - 1e-3, 1e-3, r);
    periodic_scene::settings s;
    s.time_step.mode = mhbs::time_step_mode::fixed;
    s.time_step.dt = 1e-6;
    periodic_scene sim(s, mhbs::boundary::periodic_box(0, 0, L, L), p);
    sim.particles().vx[0] = 1.0;
    sim.particles().vy[0] = -0.5;
    double x_min = 1, x_max = -1;
    for (int k = 0; k < 4000; ++k) {
        sim.step();
        x_min = std::min(x_min, double(sim.particles().x[0]));
        x_max = std::max(x_max, double(sim.particles().x[0]));
    }
    CHECK(x_min >= 0.0);
    CHECK(x_max < L);
    CHECK(sim.particles().x[0] == Approx(3e-3).margin(1e-12));
    CHECK(sim.particles().y[0] == Approx(L - 1e-3).margin(1e-12));
    CHECK(sim.particles().vx[0] == 1.0);
}

TEST_CASE("a pair across the periodic boundary interacts through the minimum image", "[engine][periodic]") {
    // The same relative geometry and motion twice: once straddling x = 0 (and, in the second
    // section, the corner), once in the middle of the box. Forces, moments and the motion must
    // agree to rounding (positions near L and near L/2 round differently).
    auto run_pair = [](double ax, double ay, double bx, double by) {
        mhbs::packing p;
        p.add(ax, ay, r);
        p.add(bx, by, r);
        periodic_scene::settings s;
        s.time_step.mode = mhbs::time_step_mode::fixed;
        s.time_step.dt = 1e-7;
        auto sim = std::make_unique<periodic_scene>(s, mhbs::boundary::periodic_box(0, 0, L, L), p);
        auto& q = sim->particles();
        q.vx[0] = -0.2;  // B is to the left of A: approach, with slip and spin
        q.vy[0] = 0.05;
        q.w[0] = 20.0;
        q.vx[1] = 0.1;
        q.w[1] = -5.0;
        return sim;
    };
    // B is left of A (through the image) and 1 mm up, overlapping by 1 um; they approach at
    // 0.3 m/s, so the contact lasts more than the half period pi sqrt(m / 2 kn) = 2.5e-5 s.
    const double dy = 1e-3, dx = -std::sqrt((2 * r - 1e-6) * (2 * r - 1e-6) - dy * dy);
    SECTION("across x = 0") {
        auto across = run_pair(2e-3, 0.05, 2e-3 + dx + L, 0.05 + dy);
        auto inside = run_pair(0.05, 0.05, 0.05 + dx, 0.05 + dy);
        for (int k = 0; k < 150; ++k) {
            across->step();
            inside->step();
            REQUIRE(across->contacts().size() == 1);
            REQUIRE(inside->contacts().size() == 1);
            const auto& a = across->contacts();
            const auto& b = inside->contacts();
            CHECK(a.fn[0] == Approx(b.fn[0]).epsilon(1e-7));
            CHECK(a.fs[0] == Approx(b.fs[0]).epsilon(1e-7).margin(1e-9));
            CHECK(a.m[0] == Approx(b.m[0]).epsilon(1e-7).margin(1e-12));
            CHECK(across->particles().fx[0] == Approx(inside->particles().fx[0]).epsilon(1e-7));
            CHECK(across->particles().torque[1] == Approx(inside->particles().torque[1]).epsilon(1e-7).margin(1e-12));
        }
        CHECK(across->contacts().fn[0] > 0);
        CHECK(across->particles().vx[1] == Approx(inside->particles().vx[1]).epsilon(1e-7));
        CHECK(across->particles().w[0] == Approx(inside->particles().w[0]).epsilon(1e-7));
    }
    SECTION("across the corner") {
        // A near the top-left corner, B = A + (dx, dy) wrapped into the bottom-right one.
        auto corner = run_pair(2e-3, L - 0.2e-3, 2e-3 + dx + L, dy - 0.2e-3);
        auto inside = run_pair(0.05, 0.05, 0.05 + dx, 0.05 + dy);
        for (int k = 0; k < 150; ++k) {
            corner->step();
            inside->step();
            REQUIRE(corner->contacts().size() == 1);
            CHECK(corner->contacts().fn[0] == Approx(inside->contacts().fn[0]).epsilon(1e-7));
            CHECK(corner->contacts().fs[0] == Approx(inside->contacts().fs[0]).epsilon(1e-7).margin(1e-9));
            CHECK(corner->particles().fy[1] == Approx(inside->particles().fy[1]).epsilon(1e-7).margin(1e-9));
        }
        CHECK(corner->contacts().fn[0] > 0);
    }
}
