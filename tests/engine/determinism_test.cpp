// Determinism: the same inputs give the same bits, whatever the number of OpenMP threads
// (simulation.hpp: per-contact forces into columns, gathered per particle through a CSR index in
// pair order; no atomics, no thread-dependent reduction order).
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>

#include "engine/engine_support.hpp"
#include "mhbs/core/core.hpp"
#include "mhbs/scene/scene.hpp"

namespace {

using spec_scene = mhbs::rolling_scene<double>;  // rolling_law, local damping, Verlet list, walls

std::uint64_t hash_after_run(const mhbs::packing& discs, int threads, int steps, std::int64_t* rebuilds = nullptr) {
    spec_scene::settings s;  // spec stiffnesses, mu 0.5, beta 0.5, alpha 0.7, automatic dt
    s.threads = threads;
    s.parallel_min_items = 0;  // every loop on the team, so two threads really share the work
    s.neighbours.skin = 2e-4;  // small, so the lists are rebuilt (and histories merged) in the run
    s.integration.gravity_y = -9.81;
    const double margin = 5e-3;
    auto walls = mhbs::boundary::rigid_walls::box(-margin, -margin, discs.box_x1 + margin, discs.box_y1 + margin);
    spec_scene sim(s, walls, discs);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> v(-0.05, 0.05);
    auto& p = sim.particles();
    for (std::size_t k = 0; k < p.size(); ++k) {
        p.vx[k] = v(rng);
        p.vy[k] = v(rng);
        p.w[k] = 100 * v(rng);
    }
    sim.run(steps);
    if (rebuilds) *rebuilds = sim.rebuild_count();
    return mhbs::state_hash(p);
}

}  // namespace

TEST_CASE("state hash after 2,000 steps of 5,000 discs is the same for 1 and 2 threads and across runs",
          "[engine][determinism]") {
#ifdef _OPENMP
    const int default_threads = omp_get_max_threads();
#endif
    const auto discs = engine_test::random_packing(5000, 3e-3, 4.45e-3, 424242);
    REQUIRE(discs.size() == 5000);
    std::int64_t rebuilds = 0;
    const auto one = hash_after_run(discs, 1, 2000, &rebuilds);
    CHECK(rebuilds > 2);  // contacts were rebuilt (and merged) during the run
    const auto two = hash_after_run(discs, 2, 2000);
    const auto two_again = hash_after_run(discs, 2, 2000);
    CHECK(one == two);
    CHECK(two == two_again);
    // A different start gives a different hash (the hash does see the state).
    auto moved = discs;
    moved.x[17] += 1e-9;
    CHECK(hash_after_run(moved, 2, 10) != hash_after_run(discs, 2, 10));
#ifdef _OPENMP
    omp_set_num_threads(default_threads);
#endif
}

TEST_CASE("a simulation's thread count applies to its own work and leaves the host's OpenMP setting alone",
          "[engine][threads]") {
#ifdef _OPENMP
    const int host = omp_get_max_threads();
    const int own = host == 2 ? 3 : 2;  // any count other than the host's
    const auto discs = engine_test::random_packing(500, 3e-3, 4.45e-3, 7);
    spec_scene::settings s;
    s.threads = own;
    s.parallel_min_items = 0;
    const double margin = 5e-3;
    spec_scene sim(s, mhbs::boundary::rigid_walls::box(-margin, -margin, discs.box_x1 + margin, discs.box_y1 + margin),
                   discs);
    CHECK(omp_get_max_threads() == host);  // the constructor rebuilt contacts under its own count
    int seen = 0;
    {
        // Inside the scope the simulation's own count is what a parallel region gets.
        const mhbs::thread_scope scope(own);
#pragma omp parallel
#pragma omp single
        seen = omp_get_num_threads();
    }
    CHECK(seen == own);
    sim.run(20);
    sim.rebuild();
    CHECK(omp_get_max_threads() == host);
#else
    WARN("built without OpenMP: the thread-scope test has nothing to check and is skipped");
#endif
}
