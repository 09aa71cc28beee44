// Fixture: a core header that reaches up into the protocol layer, which the layering check must refuse.
#pragma once

#include "mhbs/protocol/biaxial_protocol.hpp"
