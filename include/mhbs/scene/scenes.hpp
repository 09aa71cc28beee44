// The named scenes of mhbs. Each is one instantiated simulation type; add a name here for a new
// combination that matters rather than instantiating every product of policies.
#pragma once

#include "mhbs/boundary/periodic_box.hpp"
#include "mhbs/contact/hydrate_bond.hpp"
#include "mhbs/scene/config.hpp"
#include "mhbs/engine/simulation.hpp"

namespace mhbs {

/// Frictional discs between rigid walls (spec section 2 without rolling resistance).
template <class S = double>
using frictional_scene = simulation<scene_config<S, contact::frictional_law>>;

/// Frictional discs with rolling resistance (Jiang, Yu & Harris 2005).
template <class S = double>
using rolling_scene = simulation<scene_config<S, contact::rolling_law>>;

/// Frictional discs in a doubly periodic box.
template <class S = double>
using periodic_frictional_scene =
    simulation<scene_config<S, contact::frictional_law, integrate::damped_leapfrog, neighbour::linked_cells_with_skin,
                            boundary::periodic_box>>;

/// Every touching pair and every pair across a gap below l_cr bonded by hydrate, between walls.
template <class S = double>
using mh_bonded_scene = simulation<scene_config<S, contact::mh_bonded_law>>;

}  // namespace mhbs
