// The MH-bond biaxial test as ONE instantiated type (spec sections 2-8):
// linear + Coulomb + rolling resistance + hydrate bond, damped leapfrog, Verlet list,
// rigid platens with flexible side membranes (and, for comparison, with rigid servo side walls).
#pragma once

#include "mhbs/boundary/flexible_membrane.hpp"
#include "mhbs/boundary/servo_walls.hpp"
#include "mhbs/contact/hydrate_bond.hpp"
#include "mhbs/scene/config.hpp"
#include "mhbs/engine/simulation.hpp"

namespace mhbs {

template <class S = double>
using mh_biaxial_config = scene_config<S, contact::mh_bonded_law, integrate::damped_leapfrog, neighbour::linked_cells_with_skin,
                                       boundary::flexible_membrane>;

template <class S = double>
using mh_biaxial = simulation<mh_biaxial_config<S>>;

/// The same test between rigid side walls held at sigma_3 (the spec's comparison policy).
template <class S = double>
using mh_biaxial_rigid = simulation<scene_config<S, contact::mh_bonded_law, integrate::damped_leapfrog,
                                                 neighbour::linked_cells_with_skin, boundary::servo_walls>>;

}  // namespace mhbs
