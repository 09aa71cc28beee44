// Umbrella of the core layer: storage, errors, time step, threads; every other folder builds on it.
#pragma once

#include "mhbs/core/aligned_vector.hpp"
#include "mhbs/core/archive.hpp"
#include "mhbs/core/cell_search.hpp"
#include "mhbs/core/contact_store.hpp"
#include "mhbs/core/error.hpp"
#include "mhbs/core/local_damping.hpp"
#include "mhbs/core/packing.hpp"
#include "mhbs/core/pair.hpp"
#include "mhbs/core/parallel.hpp"
#include "mhbs/core/particle_store.hpp"
#include "mhbs/core/state_hash.hpp"
#include "mhbs/core/time_step.hpp"
#include "mhbs/core/version.hpp"
#include "mhbs/core/warning.hpp"
