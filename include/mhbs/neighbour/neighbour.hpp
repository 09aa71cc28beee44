// Umbrella of the neighbour-search slot: linked cells (with and without a skin) and brute force.
#pragma once

#include "mhbs/neighbour/brute_force.hpp"
#include "mhbs/neighbour/concepts.hpp"
#include "mhbs/neighbour/linked_cells.hpp"
