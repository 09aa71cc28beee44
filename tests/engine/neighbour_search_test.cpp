// Every neighbour policy against the O(N^2) reference (spec section 6 wants the contact list
// complete; style: "test every neighbour policy against an O(N^2) reference").
//
// 1. Contact set: the touching pairs (u_n > 0) among a policy's contact rows equal the reference's,
//    on seeded random packings of 1,000 and 10,000 discs (overlaps < 5 % of the radius), between
//    walls and in a periodic box.
// 2. Trajectories: with one fixed dt, every policy gives bit-identical states after 1,000 steps.
//    This holds by construction: rows outside contact give exactly zero force and the gather walks
//    each particle's rows in pair order, so extra (gap) rows add +-0 and change no bits.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <vector>

#include "engine/engine_support.hpp"
#include "mhbs/core/core.hpp"
#include "mhbs/scene/scene.hpp"

namespace {

template <class Neighbour, class Boundary>
using nb_scene = mhbs::simulation<mhbs::scene_config<double, mhbs::contact::frictional_law,
                                                     mhbs::integrate::damped_leapfrog, Neighbour, Boundary>>;

using mhbs::neighbour::brute_force;
using mhbs::neighbour::linked_cells;
using mhbs::neighbour::linked_cells_with_skin;

struct initial_motion {
    std::vector<double> vx, vy, w;
};

initial_motion random_motion(std::size_t n, std::uint64_t seed) {
    // Speeds up to 0.05 m/s and spins up to 10 rad/s: pairs open and close, Verlet lists rebuild.
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> v(-0.05, 0.05), w(-10.0, 10.0);
    initial_motion m;
    for (std::size_t k = 0; k < n; ++k) {
        m.vx.push_back(v(rng));
        m.vy.push_back(v(rng));
        m.w.push_back(w(rng));
    }
    return m;
}

struct run_result {
    engine_test::pair_list touching_start, touching_end, reference_end;
    std::uint64_t hash = 0;
    std::int64_t rebuilds = 0;
};

/// Builds the scene, records its touching rows, runs `steps` steps at the fixed dt and records
/// the hash and the touching rows again. skin < 0 keeps the policy's default.
template <class Neighbour, class Boundary>
run_result run(const mhbs::packing& discs, const Boundary& box, double dt, double skin, int steps,
               const initial_motion& motion, bool reference_at_end) {
    using scene = nb_scene<Neighbour, Boundary>;
    typename scene::settings s;
    if (skin >= 0) s.neighbours.skin = skin;
    s.time_step.mode = mhbs::time_step_mode::fixed;
    s.time_step.dt = dt;
    scene sim(s, box, discs);
    run_result out;
    out.touching_start = engine_test::touching_rows(sim);
    auto& p = sim.particles();
    for (std::size_t k = 0; k < p.size(); ++k) {
        p.vx[k] = motion.vx[k];
        p.vy[k] = motion.vy[k];
        p.w[k] = motion.w[k];
    }
    sim.run(steps);
    out.hash = mhbs::state_hash(p);
    out.rebuilds = sim.rebuild_count();
    // Verlet rows must still cover every contact without a rebuild (that is what the skin is for);
    // policies without a skin rebuild at the start of a step, so bring them up to date first.
    if (s.neighbours.skin == 0) sim.rebuild();
    out.touching_end = engine_test::touching_rows(sim);
    if (reference_at_end) out.reference_end = engine_test::reference_touching(p, sim.boundary());
    return out;
}

/// A fixed dt a third of the packing's critical step, so the guard never trips as contacts change.
template <class Boundary>
double safe_dt(const mhbs::packing& discs, const Boundary& box) {
    nb_scene<linked_cells, Boundary> probe({}, box, discs);
    return probe.critical().dt / 3;
}

template <class Boundary>
void check_reference(const mhbs::packing& discs, const Boundary& box, std::size_t expected_n) {
    nb_scene<linked_cells, Boundary> probe({}, box, discs);
    const auto ref = engine_test::reference_touching(probe.particles(), box);
    REQUIRE(discs.size() == expected_n);
    // The packing is what it claims: dense-ish (every non-rattler touches its nearest neighbour,
    // so well over N/2 contacts) and no overlap above 5 % of the smaller radius.
    CHECK(ref.size() > expected_n / 2);
    CHECK(engine_test::max_relative_overlap(probe.particles(), box, ref) < 0.05);
}

}  // namespace

TEST_CASE("neighbour policies find the reference contact set and give identical trajectories (1,000 discs)",
          "[engine][neighbour]") {
    const std::size_t n = 1000;
    const auto discs = engine_test::random_packing(n, 3e-3, 4.45e-3, 20240601);
    const mhbs::boundary::rigid_walls open{};
    check_reference(discs, open, n);
    const double dt = safe_dt(discs, open);
    const auto motion = random_motion(n, 7);
    const int steps = 1000;

    const auto bf = run<brute_force>(discs, open, dt, -1, steps, motion, true);
    const auto lc = run<linked_cells>(discs, open, dt, -1, steps, motion, false);
    const auto vl = run<linked_cells_with_skin>(discs, open, dt, 2e-4, steps, motion, false);
    {
        nb_scene<brute_force, mhbs::boundary::rigid_walls> probe({}, open, discs);
        const auto ref = engine_test::reference_touching(probe.particles(), open);
        CHECK(bf.touching_start == ref);
        CHECK(lc.touching_start == ref);
        CHECK(vl.touching_start == ref);
    }
    CHECK(bf.touching_end == bf.reference_end);
    CHECK(lc.touching_end == bf.reference_end);
    CHECK(vl.touching_end == bf.reference_end);
    CHECK(lc.hash == bf.hash);
    CHECK(vl.hash == bf.hash);
    // The Verlet list did rebuild during the run (not once per step, not never).
    CHECK(vl.rebuilds > 1);
    CHECK(vl.rebuilds < steps / 2);
    CHECK(bf.rebuilds == steps + 1);
}

TEST_CASE("neighbour policies agree in a periodic box (1,000 discs)", "[engine][neighbour][periodic]") {
    const std::size_t n = 1000;
    const auto discs = engine_test::random_packing(n, 3e-3, 4.45e-3, 99, true);
    const mhbs::boundary::periodic_box box(0.0, 0.0, discs.box_x1, discs.box_y1);
    check_reference(discs, box, n);
    const double dt = safe_dt(discs, box);
    const auto motion = random_motion(n, 8);
    const int steps = 1000;
    const auto bf = run<brute_force>(discs, box, dt, -1, steps, motion, true);
    const auto lc = run<linked_cells>(discs, box, dt, -1, steps, motion, false);
    const auto vl = run<linked_cells_with_skin>(discs, box, dt, 2e-4, steps, motion, false);
    nb_scene<brute_force, mhbs::boundary::periodic_box> probe({}, box, discs);
    const auto ref = engine_test::reference_touching(probe.particles(), box);
    // Some contacts really cross the boundary, so the minimum image is exercised.
    std::size_t across = 0;
    for (auto [a, b] : ref) across += std::abs(discs.x[a] - discs.x[b]) > 0.5 * box.length_x() ||
                                      std::abs(discs.y[a] - discs.y[b]) > 0.5 * box.length_y();
    CHECK(across > 10);
    CHECK(bf.touching_start == ref);
    CHECK(lc.touching_start == ref);
    CHECK(vl.touching_start == ref);
    CHECK(bf.touching_end == bf.reference_end);
    CHECK(lc.touching_end == bf.reference_end);
    CHECK(vl.touching_end == bf.reference_end);
    CHECK(lc.hash == bf.hash);
    CHECK(vl.hash == bf.hash);
}

TEST_CASE("neighbour policies on 10,000 discs: contact set (all) and trajectories (cells, Verlet)",
          "[engine][neighbour]") {
    const std::size_t n = 10000;
    const auto discs = engine_test::random_packing(n, 3e-3, 4.45e-3, 31337);
    const mhbs::boundary::rigid_walls open{};
    check_reference(discs, open, n);
    nb_scene<brute_force, mhbs::boundary::rigid_walls> bf({}, open, discs);
    const auto ref = engine_test::reference_touching(bf.particles(), open);
    CHECK(engine_test::touching_rows(bf) == ref);
    // The O(N^2) policy is too slow for 1,000 steps of 10,000 discs; the two fast ones are run
    // and compared with each other, and their final contact sets with the reference.
    const double dt = safe_dt(discs, open);
    const auto motion = random_motion(n, 9);
    const int steps = 1000;
    const auto lc = run<linked_cells>(discs, open, dt, -1, steps, motion, true);
    const auto vl = run<linked_cells_with_skin>(discs, open, dt, 2e-4, steps, motion, false);
    CHECK(lc.touching_start == ref);
    CHECK(vl.touching_start == ref);
    CHECK(lc.touching_end == lc.reference_end);
    CHECK(vl.touching_end == lc.reference_end);
    CHECK(vl.hash == lc.hash);
    CHECK(vl.rebuilds > 1);
}
