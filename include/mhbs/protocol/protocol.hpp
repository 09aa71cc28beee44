// Umbrella of the biaxial test protocol: settings, loading drivers, runner, output folder, pictures,
// rate check, over one specimen and over seeds.
#pragma once

#include "mhbs/protocol/biaxial_output.hpp"
#include "mhbs/protocol/biaxial_pictures.hpp"
#include "mhbs/protocol/biaxial_protocol.hpp"
#include "mhbs/protocol/biaxial_result.hpp"
#include "mhbs/protocol/biaxial_settings.hpp"
#include "mhbs/protocol/checkpoint.hpp"
#include "mhbs/protocol/consolidation.hpp"
#include "mhbs/protocol/initial_yield.hpp"
#include "mhbs/protocol/loading.hpp"
#include "mhbs/protocol/rate_check.hpp"
#include "mhbs/protocol/seed_check.hpp"
#include "mhbs/protocol/specimen_snapshot.hpp"
