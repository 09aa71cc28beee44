// A contact law written outside mhbs, member by member, so a test can leave one member out.
// Defining MHBS_LEAVE_OUT_STIFFNESS removes stiffness(), which the time-step guard calls.
#pragma once

#include <cstddef>

#include "mhbs/core/core.hpp"
#include "mhbs/scene/scene.hpp"

struct wrapped_law {
    using base = mhbs::contact::frictional_law;
    using parameters = base::parameters;
    using failure_log = base::failure_log;
    static constexpr std::size_t history_size = base::history_size;
    static constexpr bool has_rolling = false, has_bond = false, has_deferred_bond = false;

    template <class S>
    static auto evaluate(const parameters& p, const mhbs::contact::contact_kinematics<S>& k, S* const* h,
                         std::size_t c) noexcept {
        return base::evaluate(p, k, h, c);
    }
#ifndef MHBS_LEAVE_OUT_STIFFNESS
    template <class S>
    static mhbs::contact::contact_stiffness stiffness(const parameters& p, const mhbs::contact::contact_kinematics<S>& k,
                                                      const S* const* h, std::size_t c) noexcept {
        return base::stiffness(p, k, h, c);
    }
#endif
    static mhbs::contact::contact_stiffness single_contact_stiffness(const parameters& p, double r) noexcept {
        return base::single_contact_stiffness(p, r);
    }
    template <class S>
    static bool keeps_alive(const S* const*, std::size_t) noexcept {
        return false;
    }
    static double reach(const parameters&) noexcept { return 0.0; }
};
