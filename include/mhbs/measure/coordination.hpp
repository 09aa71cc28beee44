// Coordination number inside a measurement circle (spec section 9):
//
//   Z = (sum over discs p with centre in the circle of the number of contacts of p that carry
//        force) / (number of such discs).
//
// A contact counts once for each of its discs that lies in the circle, so a lattice of touching
// discs gives its lattice number (6 hexagonal, 4 square). Rattlers (no force) stay in the
// denominator, as in the usual definition; `mechanical` excludes discs with fewer than 2 contacts.
#pragma once

#include <cstddef>
#include <vector>

#include "mhbs/core/particle_store.hpp"
#include "mhbs/measure/concepts.hpp"
#include "mhbs/measure/measurement_circle.hpp"

namespace mhbs::measure {

struct coordination_result {
    double number = 0;       // Z
    double mechanical = 0;   // Z over discs with at least 2 force-carrying contacts
    std::size_t discs = 0;   // discs with centre in the circle
    std::size_t contact_ends = 0;
};

template <class S, ContactRecords C>
[[nodiscard]] coordination_result coordination_number(const measurement_circle& circle, const particle_store<S>& p,
                                                      const C& contacts) {
    std::vector<unsigned> count(p.size(), 0);
    for (std::size_t k = 0; k < contacts.size(); ++k) {
        if (!carries_force(contacts, k)) continue;
        ++count[std::size_t(contacts.i[k])];
        ++count[std::size_t(contacts.j[k])];
    }
    coordination_result res;
    std::size_t ends_mech = 0, discs_mech = 0;
    for (std::size_t q = 0; q < p.size(); ++q) {
        if (!circle.contains(double(p.x[q]), double(p.y[q]))) continue;
        ++res.discs;
        res.contact_ends += count[q];
        if (count[q] >= 2) {
            ++discs_mech;
            ends_mech += count[q];
        }
    }
    if (res.discs) res.number = double(res.contact_ends) / double(res.discs);
    if (discs_mech) res.mechanical = double(ends_mech) / double(discs_mech);
    return res;
}

}  // namespace mhbs::measure
