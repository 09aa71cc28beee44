// Hydrate bond physics: phase distance (Eq. 12), bond properties (Eq. 11), strength envelope
// (Eq. 9, 10) and hydrate saturation (Eq. 7). Each header can also be included alone.
#pragma once

#include "mhbs/hydrate/envelope.hpp"
#include "mhbs/hydrate/phase_distance.hpp"
#include "mhbs/hydrate/properties.hpp"
#include "mhbs/hydrate/saturation.hpp"
