// The integrator slot: what the simulation asks of a time integrator. The step works on a block
// [begin, end) of discs, so the engine can run blocks on threads; the report carries the fastest
// disc (squared speed, for the neighbour-list trigger and the blow-up watch) and a NaN probe.
#pragma once

#include <concepts>
#include <cstddef>

#include "mhbs/core/particle_store.hpp"

namespace mhbs::integrate {

template <class I>
concept Integrator = requires(const typename I::parameters& prm, particle_store<double>& p) {
    { prm.validate() };
    { prm.gravity_x } -> std::convertible_to<double>;  // body force per mass, in the unbalanced force
    { prm.gravity_y } -> std::convertible_to<double>;
    { I::step(prm, p, 1.0, std::size_t{}, std::size_t{}).fastest2 } -> std::convertible_to<double>;
    { I::step(prm, p, 1.0, std::size_t{}, std::size_t{}).probe } -> std::convertible_to<double>;
};

}  // namespace mhbs::integrate
