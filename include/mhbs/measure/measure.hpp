// Umbrella of the measurement layer (spec section 9; docs/analysis.md).
#pragma once

#include "mhbs/measure/average_stress.hpp"
#include "mhbs/measure/band_profile.hpp"
#include "mhbs/measure/circle_porosity.hpp"
#include "mhbs/measure/concepts.hpp"
#include "mhbs/measure/coordination.hpp"
#include "mhbs/measure/field_grid.hpp"
#include "mhbs/measure/field_pictures.hpp"
#include "mhbs/measure/measurement_circle.hpp"
#include "mhbs/measure/mohr_coulomb.hpp"
#include "mhbs/measure/pure_rotation.hpp"
#include "mhbs/measure/scalar_field.hpp"
#include "mhbs/measure/shear_band.hpp"
