// Fixture umbrella.
#pragma once

#include "mhbs/core/upward.hpp"
