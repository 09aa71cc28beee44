// The integrator slot.
#pragma once

#include <concepts>
#include <cstddef>

#include "mhbs/core/particle_store.hpp"

namespace mhbs::integrate {

template <class I>
concept Integrator = requires(const typename I::parameters& prm, particle_store<double>& p) {
    { prm.validate() };
    { I::step(prm, p, 1.0, std::size_t{}, std::size_t{}).fastest2 } -> std::convertible_to<double>;
    { I::step(prm, p, 1.0, std::size_t{}, std::size_t{}).probe } -> std::convertible_to<double>;
};

}  // namespace mhbs::integrate
