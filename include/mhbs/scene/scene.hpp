// Umbrella of the named scenes: each one instantiated simulation type.
#pragma once

#include "mhbs/scene/config.hpp"
#include "mhbs/scene/mh_biaxial.hpp"
#include "mhbs/scene/scenes.hpp"
