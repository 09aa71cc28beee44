// Compile-time checks of the policy slots: the shipped policies satisfy their concepts, wrong
// types do not, and the composer lays out exactly the history each law declares (a law without
// rolling has no moment column). The negative case through simulation<> itself, with its
// readable static_assert, is in tests/compile_fail.
#include <catch2/catch.hpp>

#include "mhbs/core/core.hpp"
#include "mhbs/core/version.hpp"
#include "mhbs/scene/scene.hpp"

namespace {

namespace c = mhbs::contact;
namespace ig = mhbs::integrate;
namespace nb = mhbs::neighbour;
namespace bd = mhbs::boundary;

// Slots of the contact law.
static_assert(c::ParticlePart<c::linear_coulomb>);
static_assert(c::RollingPart<c::rolling_resistance>);
static_assert(c::RollingPart<c::no_rolling>);
static_assert(c::BondPart<c::no_bond>);
static_assert(c::BondPart<c::hydrate_bond>);
static_assert(!c::ParticlePart<c::rolling_resistance>);
static_assert(!c::RollingPart<c::linear_coulomb>);

// Composed laws.
static_assert(c::ContactLaw<c::frictional_law>);
static_assert(c::ContactLaw<c::rolling_law>);
static_assert(c::ContactLaw<c::mh_bonded_law>);
static_assert(!c::ContactLaw<c::linear_coulomb>);  // a part is not a law
static_assert(!c::ContactLaw<int>);

// History layout: Fs_p only; Fs_p then M_p; no bond columns without a bond part.
static_assert(c::frictional_law::history_size == 1);
static_assert(!c::frictional_law::has_rolling && !c::frictional_law::has_bond);
static_assert(c::rolling_law::history_size == 2);
static_assert(c::rolling_law::has_rolling && !c::rolling_law::has_bond);
static_assert(c::rolling_law::rolling_offset == 1);
static_assert(c::mh_bonded_law::has_rolling && c::mh_bonded_law::has_bond);
static_assert(c::mh_bonded_law::history_size == 2 + c::hydrate_bond::history_size);
static_assert(mhbs::frictional_scene<double>::contacts_type::history_size == 1);
static_assert(mhbs::rolling_scene<float>::contacts_type::history_size == 2);
// Empty parts cost no storage in the parameters.
static_assert(sizeof(c::frictional_law::parameters) == sizeof(c::linear_coulomb::parameters));

// Integrators, neighbour searches, boundaries.
static_assert(ig::Integrator<ig::damped_leapfrog>);
static_assert(ig::Integrator<ig::undamped_leapfrog>);
static_assert(!ig::Integrator<c::frictional_law>);
static_assert(nb::NeighbourSearch<nb::brute_force>);
static_assert(nb::NeighbourSearch<nb::linked_cells>);
static_assert(nb::NeighbourSearch<nb::linked_cells_with_skin>);
static_assert(!nb::NeighbourSearch<ig::damped_leapfrog>);
static_assert(bd::Boundary<bd::rigid_walls>);
static_assert(bd::Boundary<bd::periodic_box>);
static_assert(!bd::Boundary<nb::linked_cells_with_skin>);
static_assert(!bd::rigid_walls::periodic_x && bd::periodic_box::periodic_x && bd::periodic_box::periodic_y);

// The named scenes are the composition they claim.
static_assert(std::is_same_v<mhbs::rolling_scene<double>::contact_law, c::rolling_law>);
static_assert(std::is_same_v<mhbs::periodic_frictional_scene<double>::boundary_type, bd::periodic_box>);
static_assert(std::is_same_v<mhbs::scene_config<>::neighbour, nb::linked_cells_with_skin>);

}  // namespace

TEST_CASE("policy concepts and history layout (compile time)", "[engine][concepts]") {
    // The static_asserts above are the test; this checks at run time that the layout is used.
    mhbs::packing p;
    p.add(0, 0, 3e-3);
    p.add(5.99e-3, 0, 3e-3);
    mhbs::frictional_scene<double> f({}, {}, p);
    mhbs::rolling_scene<double> r({}, {}, p);
    CHECK(f.contacts().history.size() == 1);
    CHECK(r.contacts().history.size() == 2);
    CHECK(f.contacts().size() == 1);
    CHECK(r.contacts().size() == 1);
}

TEST_CASE("the library version is the CMake project's", "[engine][version]") {
    // Checkpoints record and check it (protocol/checkpoint.hpp).
    CHECK(mhbs::library_version == std::string_view(MHBS_PROJECT_VERSION));
}
