// Umbrella of the contact-law slot: the parts (linear Coulomb, rolling, hydrate bond) and their composer.
#pragma once

#include "mhbs/contact/bond_log.hpp"
#include "mhbs/contact/bond_policies.hpp"
#include "mhbs/contact/bond_state.hpp"
#include "mhbs/contact/concepts.hpp"
#include "mhbs/contact/contact_law.hpp"
#include "mhbs/contact/history_column.hpp"
#include "mhbs/contact/hydrate_bond.hpp"
#include "mhbs/contact/kinematics.hpp"
#include "mhbs/contact/linear_coulomb.hpp"
#include "mhbs/contact/no_bond.hpp"
#include "mhbs/contact/result.hpp"
#include "mhbs/contact/rolling_resistance.hpp"
