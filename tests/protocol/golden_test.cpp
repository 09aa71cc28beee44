// Golden determinism: whole seeded runs pinned by a recorded hash, so a change that shifts every
// result by a little fails here even when each part's own test still passes.
//
// The hashes hold for the project's own build flags (CMakeLists.txt: -O3 -march=native
// -fno-math-errno -fno-trapping-math, GCC's default -ffp-contract=fast for gnu++20) on an x86-64
// with FMA, as on the development and CI machines. Another ISA or other flags (the sanitizer and
// Debug builds) round differently: the test then says so and checks only that 1, 2 and 4 threads
// agree. When the physics changes on purpose, the
// hash is updated in the same commit, with the reason in its message.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "engine/engine_support.hpp"
#include "mhbs/core/state_hash.hpp"
#include "mhbs/protocol/biaxial_protocol.hpp"
#include "mhbs/scene/scenes.hpp"

namespace {

struct fnv {
    std::uint64_t h = 1469598103934665603ull;
    template <class T>
    void add(const T& v) {
        unsigned char bytes[sizeof(T)];
        std::memcpy(bytes, &v, sizeof(T));
        for (unsigned char b : bytes) {
            h ^= b;
            h *= 1099511628211ull;
        }
    }
};

#if defined(MHBS_RELEASE_FLAGS) && defined(__x86_64__) && defined(__FMA__)
constexpr bool golden_build = true;
#else
constexpr bool golden_build = false;
#endif

/// A 200-disc specimen generated with seed 3, bonded at 274 K / 10 MPa, consolidated to 1 MPa and
/// sheared to 0.4 % at 2 1/s: every history row's numbers, the named states and the step count.
std::uint64_t biaxial_run_hash(int threads) {
    mhbs::protocol::biaxial_settings s;
    s.specimen = mhbs::specimen::generation_settings::for_particles(200);
    s.specimen.seed = 3;
    s.specimen.threads = threads;
    s.strain_rate = 2.0;
    s.max_strain = 0.004;
    s.sample_strain = 2e-4;
    s.threads = threads;
    const auto res = mhbs::protocol::biaxial_test(s).run();
    fnv h;
    for (const auto& row : res.history) {
        h.add(row.step);
        for (double v : {row.eps_a, row.sigma_1, row.sigma_3, row.q, row.eps_v, row.unbalanced_ratio, row.kinetic_energy})
            h.add(v);
        h.add(row.bonds_intact);
        for (auto b : row.broken) h.add(b);
    }
    for (const auto& st : res.states) {
        h.add(st.name);
        h.add(st.eps_a);
    }
    h.add(res.steps);
    h.add(res.bonds_initial);
    return h.h;
}

/// 3,000 bonded discs, every loop on the whole team (parallel_min_items 0), 1,500 steps with
/// random velocities: the particle state and the failure counts.
std::uint64_t bonded_scene_hash(int threads, std::vector<mhbs::contact::bond_event>* events = nullptr) {
    using scene = mhbs::mh_bonded_scene<double>;
    const auto discs = engine_test::random_packing(3000, 3e-3, 4.45e-3, 99);
    scene::settings s;
    s.threads = threads;
    s.parallel_min_items = 0;
    s.neighbours.skin = 2e-4;
    s.contact.bond = mhbs::contact::hydrate_bond::parameters::from(mhbs::hydrate_properties<mhbs::paper_phase>(274, 10e6));
    const double margin = 5e-3;
    scene sim(s, mhbs::boundary::rigid_walls::box(-margin, -margin, discs.box_x1 + margin, discs.box_y1 + margin), discs);
    sim.form_bonds();
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> v(-0.2, 0.2);
    auto& p = sim.particles();
    for (std::size_t k = 0; k < p.size(); ++k) {
        p.vx[k] = v(rng);
        p.vy[k] = v(rng);
    }
    sim.run(1500);
    fnv h;
    h.add(mhbs::state_hash(p));
    for (auto b : sim.bonds().broken) h.add(b);
    h.add(sim.intact_bonds());
    if (events) *events = sim.bonds().events;
    return h.h;
}

}  // namespace

TEST_CASE("golden: a seeded bonded biaxial run has its recorded hash with 1, 2 and 4 threads", "[protocol][golden]") {
    const auto one = biaxial_run_hash(1);
    CHECK(biaxial_run_hash(2) == one);
    CHECK(biaxial_run_hash(4) == one);
    if (golden_build) CHECK(one == 0x4b918c14cb42fee8ull);
    else WARN("not the project's Release flags on x86-64 with FMA: the recorded hash does not apply; only the thread counts are compared");
}

TEST_CASE("golden: a bonded scene with every loop threaded has its recorded hash with 1, 2 and 4 threads",
          "[protocol][golden]") {
#ifndef _OPENMP
    WARN("built without OpenMP: 2 and 4 threads run as 1; only the recorded hash is checked");
#endif
    const auto one = bonded_scene_hash(1);
    CHECK(bonded_scene_hash(2) == one);
    CHECK(bonded_scene_hash(4) == one);
    if (golden_build) CHECK(one == 0xb1f1393b30c3d1b8ull);
    else WARN("not the project's Release flags on x86-64 with FMA: the recorded hash does not apply; only the thread counts are compared");
}

TEST_CASE("the bond log lists the same failures in the same order with 1, 2 and 4 threads", "[protocol][golden]") {
    // Each force block counts its failures and only blocks with one are scanned, in block order,
    // so the log must equal the 1-thread log event by event (pair, mode, step).
    std::vector<mhbs::contact::bond_event> one, two, four;
    bonded_scene_hash(1, &one);
    bonded_scene_hash(2, &two);
    bonded_scene_hash(4, &four);
    REQUIRE(one.size() > 10);  // the scene breaks bonds (its hash covers their counts)
    for (const auto* other : {&two, &four}) {
        REQUIRE(other->size() == one.size());
        for (std::size_t k = 0; k < one.size(); ++k) {
            CHECK((*other)[k].i == one[k].i);
            CHECK((*other)[k].j == one[k].j);
            CHECK((*other)[k].mode == one[k].mode);
            CHECK((*other)[k].step == one[k].step);
        }
    }
}
