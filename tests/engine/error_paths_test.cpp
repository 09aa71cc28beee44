// Every input check names the parameter (core/error.hpp): invalid_parameter::name() is the
// parameter and what() contains it, so a user can fix the input without reading the source.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "mhbs/core/core.hpp"
#include "mhbs/scene/scene.hpp"

namespace {

using scene = mhbs::simulation<mhbs::scene_config<double, mhbs::contact::rolling_law>>;
using brute_scene = mhbs::simulation<mhbs::scene_config<double, mhbs::contact::frictional_law,
                                                        mhbs::integrate::damped_leapfrog, mhbs::neighbour::brute_force>>;
using periodic_scene = mhbs::periodic_frictional_scene<double>;

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

mhbs::packing two_discs() {
    mhbs::packing p;
    p.add(0.0, 0.0, 3e-3);
    p.add(7e-3, 0.0, 3e-3);
    return p;
}

/// f() must throw invalid_parameter for `name`, naming it in what().
template <class F>
void check_names(F&& f, const std::string& name) {
    try {
        f();
        FAIL_CHECK("no exception; expected invalid_parameter for " << name);
    } catch (const mhbs::invalid_parameter& e) {
        INFO("what(): " << e.what());
        CHECK(e.name() == name);
        CHECK(std::string(e.what()).find(name) != std::string::npos);
    }
}

template <class Scene = scene>
void check_settings(typename Scene::settings s, const std::string& name) {
    check_names([&] { Scene sim(s, {}, two_discs()); }, name);
}

}  // namespace

TEST_CASE("disc radius, position: zero, negative or NaN", "[engine][errors]") {
    for (double bad : {0.0, -1e-3, not_a_number}) {
        auto p = two_discs();
        p.r[1] = bad;
        check_names([&] { scene sim({}, {}, p); }, "disc[1].r");
    }
    auto p = two_discs();
    p.x[0] = not_a_number;
    check_names([&] { scene sim({}, {}, p); }, "disc[0].x");
    p = two_discs();
    p.y[1] = std::numeric_limits<double>::infinity();
    check_names([&] { scene sim({}, {}, p); }, "disc[1].y");
    p = two_discs();
    p.r.pop_back();
    check_names([&] { scene sim({}, {}, p); }, "packing");
}

TEST_CASE("overlap of more than the smaller radius", "[engine][errors]") {
    // Discs of 3 and 2 mm whose centres are 2.5 mm apart overlap by 2.5 mm > 2 mm.
    mhbs::packing p;
    p.add(0, 0, 3e-3);
    p.add(1.0, 1.0, 1e-3);  // bystander, index 1
    p.add(2.5e-3, 0, 2e-3);
    check_names([&] { scene sim({}, {}, p); }, "overlap of discs 0 and 2");
    // Also through the minimum image of a periodic box.
    mhbs::packing q;
    q.add(0.5e-3, 0.05, 3e-3);
    q.add(0.1 - 0.5e-3, 0.05, 3e-3);  // 1 mm apart across x = 0
    check_names([&] { periodic_scene sim({}, mhbs::boundary::periodic_box(0, 0, 0.1, 0.1), q); },
                "overlap of discs 0 and 1");
    // An overlap well below the radius is accepted.
    q.x[1] = 0.1 - 2.5e-3;
    CHECK_NOTHROW(periodic_scene({}, mhbs::boundary::periodic_box(0, 0, 0.1, 0.1), q));
}

TEST_CASE("density and stiffness: zero or negative", "[engine][errors]") {
    for (double bad : {0.0, -2600.0, not_a_number}) {
        scene::settings s;
        s.density = bad;
        check_settings(s, "density");
    }
    for (double bad : {0.0, -6e8}) {
        scene::settings s;
        s.contact.particle.kn = bad;
        check_settings(s, "contact.kn");
        s = {};
        s.contact.particle.ks = bad;
        check_settings(s, "contact.ks");
        auto walls = mhbs::boundary::rigid_walls::box(-1, -1, 1, 1);
        walls.walls[2].kn = bad;
        check_names([&] { scene sim({}, walls, two_discs()); }, "wall[2].kn");
    }
}

TEST_CASE("friction, rolling and damping coefficients out of range", "[engine][errors]") {
    {
        scene::settings s;
        s.contact.particle.mu = -0.1;
        check_settings(s, "contact.mu");
    }
    for (double bad : {0.0, 2.0, -0.5}) {
        scene::settings s;
        s.contact.rolling.beta = bad;
        check_settings(s, "contact.rolling.beta");
    }
    for (double bad : {1.0, -0.01, 1.5, not_a_number}) {  // alpha must be in [0, 1)
        scene::settings s;
        s.integration.damping.alpha = bad;
        check_settings(s, "integration.damping.alpha");
    }
    {
        scene::settings s;
        s.integration.damping.alpha = 0.0;  // undamped is in range
        CHECK_NOTHROW(scene(s, {}, two_discs()));
        s.integration.gravity_y = not_a_number;
        check_settings(s, "integration.gravity_y");
    }
    {
        scene::settings s;
        s.threads = -1;
        check_settings(s, "threads");
    }
}

TEST_CASE("walls that cross, walls of zero length, non-finite walls", "[engine][errors]") {
    // An X: the two diagonals of the unit square cross in their interiors.
    mhbs::boundary::rigid_walls x_walls({{0, 0, 1, 1}, {0, 1, 1, 0}});
    try {
        scene sim({}, x_walls, two_discs());
        FAIL_CHECK("crossing walls accepted");
    } catch (const mhbs::invalid_parameter& e) {
        CHECK(e.name() == "wall[0]");
        CHECK(std::string(e.what()).find("crosses wall[1]") != std::string::npos);
    }
    // Walls meeting at a corner are fine (the standard box).
    CHECK_NOTHROW(scene({}, mhbs::boundary::rigid_walls::box(-1, -1, 1, 1), two_discs()));
    mhbs::boundary::rigid_walls dot({{0.5, 0.5, 0.5, 0.5}});
    check_names([&] { scene sim({}, dot, two_discs()); }, "wall[0]");
    mhbs::boundary::rigid_walls bad({{0, 0, not_a_number, 1}});
    check_names([&] { scene sim({}, bad, two_discs()); }, "wall[0]");
    check_names([&] { periodic_scene sim({}, mhbs::boundary::periodic_box(0, 0, 0.0, 0.1), two_discs()); },
                "periodic_box.length_x");
    check_names([&] { periodic_scene sim({}, mhbs::boundary::periodic_box(0, 0, 0.1, -1.0), two_discs()); },
                "periodic_box.length_y");
}

TEST_CASE("neighbour skin out of range", "[engine][errors]") {
    for (double bad : {0.0, -1e-3, not_a_number}) {  // a Verlet list needs a positive skin
        scene::settings s;
        s.neighbours.skin = bad;
        check_settings(s, "neighbour.skin");
    }
    brute_scene::settings s;
    s.neighbours.skin = -1e-3;  // brute force and cells accept 0 (rebuild every step), not < 0
    check_settings<brute_scene>(s, "neighbour.skin");
}

TEST_CASE("time step: safety, fixed dt, density scaling", "[engine][errors]") {
    for (double bad : {0.0, -0.5, 1.01, not_a_number}) {  // safety in (0, 1]
        scene::settings s;
        s.time_step.safety = bad;
        check_settings(s, "time_step.safety");
    }
    for (double bad : {0.0, -1e-6}) {
        scene::settings s;
        s.time_step.mode = mhbs::time_step_mode::fixed;
        s.time_step.dt = bad;
        check_settings(s, "time_step.dt");
    }
    {
        // Above the bound: two 3 mm discs, one contact each at most; dt_crit ~ 9e-6 s.
        scene::settings s;
        s.time_step.mode = mhbs::time_step_mode::fixed;
        s.time_step.dt = 1e-4;
        try {
            scene sim(s, {}, two_discs());
            FAIL_CHECK("fixed dt above the bound accepted");
        } catch (const mhbs::invalid_parameter& e) {
            CHECK(e.name() == "time_step.dt");
            CHECK(e.value() == 1e-4);
            // The message names the bound and the particle that sets it.
            CHECK(std::string(e.what()).find("dt_crit") != std::string::npos);
            CHECK(std::string(e.what()).find("particle") != std::string::npos);
        }
    }
    {
        scene::settings s;
        s.time_step.density_scaling = 0.0;
        check_settings(s, "time_step.density_scaling");
    }
}

TEST_CASE("a fixed dt that becomes unstable during the run stops with a simulation_error", "[engine][errors]") {
    // A lone 3 mm disc is bounded by the one-contact floor, in rotation sqrt(I / (ks r^2)) =
    // 9.59e-6 s, so dt = 5e-6 s is accepted. A stiff wall (3e10 N/m) cuts the translational bound
    // to sqrt(m / 3e10) = 1.57e-6 s when the disc reaches it: the guard must refuse to go on.
    mhbs::packing p;
    p.add(0.0, 5e-3, 3e-3);
    brute_scene::settings s;
    s.time_step.mode = mhbs::time_step_mode::fixed;
    s.time_step.dt = 5e-6;
    brute_scene sim(s, mhbs::boundary::rigid_walls({{-1, 0, 1, 0}}), p);
    sim.particles().vy[0] = -1.0;  // 2 mm from the wall: touching after ~400 steps
    try {
        sim.run(2000);
        FAIL_CHECK("the run went on above the bound");
    } catch (const mhbs::simulation_error& e) {
        INFO(e.what());
        CHECK(e.step() > 300);
        CHECK(std::string(e.what()).find("time_step.dt") != std::string::npos);
        CHECK(std::string(e.what()).find("dt_crit") != std::string::npos);
    }
}
