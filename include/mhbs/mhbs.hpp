// Umbrella header: everything mhbs offers. Fine-grained headers can be included alone.
#pragma once

#include "mhbs/boundary/periodic_box.hpp"
#include "mhbs/boundary/rigid_walls.hpp"
#include "mhbs/contact/contact_law.hpp"
#include "mhbs/contact/hydrate_bond.hpp"
#include "mhbs/hydrate/hydrate.hpp"
#include "mhbs/core/error.hpp"
#include "mhbs/core/state_hash.hpp"
#include "mhbs/integrate/leapfrog.hpp"
#include "mhbs/io/packing_file.hpp"
#include "mhbs/measure/measure.hpp"
#include "mhbs/neighbour/brute_force.hpp"
#include "mhbs/neighbour/linked_cells.hpp"
#include "mhbs/neighbour/verlet_list.hpp"
#include "mhbs/scene/scenes.hpp"
#include "mhbs/simulation.hpp"
