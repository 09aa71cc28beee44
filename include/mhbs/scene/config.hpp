// A scene configuration: the five compile-time choices a simulation is composed of.
#pragma once

#include "mhbs/boundary/rigid_walls.hpp"
#include "mhbs/contact/contact_law.hpp"
#include "mhbs/integrate/leapfrog.hpp"
#include "mhbs/neighbour/linked_cells.hpp"

namespace mhbs {

template <class Scalar = double, class ContactLaw = contact::frictional_law,
          class Integrator = integrate::damped_leapfrog, class Neighbour = neighbour::linked_cells_with_skin,
          class Boundary = boundary::rigid_walls>
struct scene_config {
    using scalar = Scalar;
    using contact_law = ContactLaw;
    using integrator = Integrator;
    using neighbour = Neighbour;
    using boundary = Boundary;
};

}  // namespace mhbs
