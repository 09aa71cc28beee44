// Umbrella of the engine: one simulation type composed at compile time from a scene configuration.
#pragma once

#include "mhbs/engine/simulation.hpp"
