// Rolling part of the contact law (Jiang, Yu & Harris 2005; Eq. 4c) and its empty counterpart.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>

#include "mhbs/contact/history_column.hpp"
#include "mhbs/contact/kinematics.hpp"
#include "mhbs/core/error.hpp"

namespace mhbs::contact {

struct rolling_resistance {
    static constexpr bool enabled = true;
    static constexpr std::array<history_column, 1> columns{{{"m_p", column_type::real}}};  // Eq. 4c
    static constexpr std::size_t history_size = columns.size();

    struct parameters {
        double beta = 0.5;  // rolling coefficient beta_p, Table 3 (contact width B_p = beta_p r)
        void validate() const { require_in_open("contact.rolling.beta", beta, 0.0, 2.0); }
    };

    /// Spec choice: km_p = kn_p (beta_p r)^2 / 12, the rotational stiffness of a contact width B_p.
    template <class S>
    static S stiffness(const parameters& p, S kn, S r_common) noexcept {
        const S b = S(p.beta) * r_common;
        return kn * b * b / S(12);
    }

    /// Eq. 4c: M_p <- M_p - km_p dtheta, |M_p| <= Fn_p beta_p r / 6. fn == 0 out of contact drops M_p.
    template <class S>
    static S apply(const parameters& p, const contact_kinematics<S>& k, S kn, S fn, S& m) noexcept {
        return apply(p, k, kn, fn, m, S(p.beta));
    }

    /// The same with the cap's width coefficient given (the stiffness keeps beta_p).
    template <class S>
    static S apply(const parameters& p, const contact_kinematics<S>& k, S kn, S fn, S& m, S cap_beta) noexcept {
        const S cap = fn * cap_beta * k.r_common / S(6);
        const S trial = m - stiffness(p, kn, k.r_common) * k.dtheta;
        const S capped = trial > cap ? cap : (trial < -cap ? -cap : trial);  // value selects vectorise
        m = capped;
        return capped;
    }
};

/// A scene without rolling resistance: no column, no code.
struct no_rolling {
    static constexpr bool enabled = false;
    static constexpr std::array<history_column, 0> columns{};
    static constexpr std::size_t history_size = 0;
    struct parameters {
        void validate() const {}
    };
};

}  // namespace mhbs::contact
