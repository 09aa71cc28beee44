// Umbrella of specimen generation: size distribution and layered compaction.
#pragma once

#include "mhbs/specimen/band_area.hpp"
#include "mhbs/specimen/layered_compaction.hpp"
#include "mhbs/specimen/size_distribution.hpp"
