// Umbrella of the boundary slot: rigid walls, servo walls, flexible membranes, periodic box.
#pragma once

#include "mhbs/boundary/concepts.hpp"
#include "mhbs/boundary/damped_servo.hpp"
#include "mhbs/boundary/domain.hpp"
#include "mhbs/boundary/flexible_membrane.hpp"
#include "mhbs/boundary/non_periodic.hpp"
#include "mhbs/boundary/periodic_box.hpp"
#include "mhbs/boundary/rigid_walls.hpp"
#include "mhbs/boundary/servo_walls.hpp"
