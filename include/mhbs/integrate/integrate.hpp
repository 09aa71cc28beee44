// Umbrella of the integrator slot: damped leapfrog and its local damping law.
#pragma once

#include "mhbs/integrate/concepts.hpp"
#include "mhbs/integrate/damping.hpp"
#include "mhbs/integrate/leapfrog.hpp"
