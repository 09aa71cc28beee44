// Umbrella header: everything mhbs offers, one umbrella per folder (docs/architecture.md shows the
// layers). Fine-grained headers can be included alone.
#pragma once

#include "mhbs/core/core.hpp"
#include "mhbs/hydrate/hydrate.hpp"
#include "mhbs/io/io.hpp"
#include "mhbs/boundary/boundary.hpp"
#include "mhbs/integrate/integrate.hpp"
#include "mhbs/contact/contact.hpp"
#include "mhbs/neighbour/neighbour.hpp"
#include "mhbs/measure/measure.hpp"
#include "mhbs/engine/engine.hpp"
#include "mhbs/scene/scene.hpp"
#include "mhbs/specimen/specimen.hpp"
#include "mhbs/protocol/protocol.hpp"
