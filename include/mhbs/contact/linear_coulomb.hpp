// Particle part of the contact law: linear normal spring and Coulomb tangential spring (Eq. 4a, 4b).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>

#include "mhbs/contact/history_column.hpp"
#include "mhbs/contact/kinematics.hpp"
#include "mhbs/core/error.hpp"

namespace mhbs::contact {

struct linear_coulomb {
    struct parameters {
        double kn = 6.0e8;  // normal stiffness (N/m), Table 3
        double ks = 4.0e8;  // shear stiffness (N/m), Table 3
        double mu = 0.5;    // friction coefficient, Table 3

        void validate() const {
            require_positive("contact.kn", kn);
            require_positive("contact.ks", ks);
            require_non_negative("contact.mu", mu);
        }
    };

    static constexpr std::array<history_column, 1> columns{{{"fs_p", column_type::real}}};  // Eq. 4b
    static constexpr std::size_t history_size = columns.size();

    template <class S>
    struct result {
        S fn, fs;
    };

    /// Eq. 4a, 4b. Out of contact the cap is zero, which also drops the shear history.
    template <class S>
    static result<S> apply(const parameters& p, const contact_kinematics<S>& k, S& fs) noexcept {
        return apply(p, k, fs, S(p.mu));
    }

    /// The same with the friction coefficient of the cap given (a bond law may roughen a contact).
    template <class S>
    static result<S> apply(const parameters& p, const contact_kinematics<S>& k, S& fs, S mu) noexcept {
        const S fn = k.un >= S(0) ? S(p.kn) * k.un : S(0);
        const S cap = mu * fn;
        const S trial = fs + S(p.ks) * k.dus;
        // Selects on values, not std::clamp on references, so the loop stays vectorisable.
        const S capped = trial > cap ? cap : (trial < -cap ? -cap : trial);
        fs = capped;
        return {fn, capped};
    }
};

}  // namespace mhbs::contact
