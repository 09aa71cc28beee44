// The boundary slot: what the simulation asks of walls, a periodic box or a membrane.
#pragma once

#include <concepts>
#include <vector>

#include "mhbs/boundary/domain.hpp"
#include "mhbs/core/particle_store.hpp"

namespace mhbs::boundary {

template <class B>
concept Boundary = requires(B b, const B& cb, particle_store<double>& p, const particle_store<double>& cp,
                            double& dx, std::vector<double>& k) {
    { B::periodic_x } -> std::convertible_to<bool>;
    { B::periodic_y } -> std::convertible_to<bool>;
    { cb.validate() };
    { cb.minimum_image(dx, dx) };
    { cb.search_domain(cp) } -> std::same_as<domain>;
    { b.rebuild(cp, 0.0) };
    { b.apply(p) };
    { cb.add_stiffness(cp, k, k, k) };
    { b.advance(p, 0.0) };
    { cb.displacement_since_rebuild() } -> std::convertible_to<double>;
};

}  // namespace mhbs::boundary
